// repose variety check DIR: load and validate a variety folder, print what it holds.
// repose variety new DIR --from SRC: start a new variety from an existing one, copying what can
// be kept and leaving out what belongs to SRC's own kernels and measurements.
#include <unistd.h>

#include <fstream>
#include <regex>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/io/json_file.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/audit/audit.hpp"
#include "repose/error.hpp"
#include "repose/variety/variety.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using repose::InputError;

constexpr const char* kAbout = R"(Subcommands:
  repose variety check DIR [--materials FILE]   validate a variety folder, print what it holds
  repose variety new DIR --from SRC             start a variety from an existing one
See 'repose variety check --help' and 'repose variety new --help'.
)";

constexpr const char* kCheckAbout =
    R"(DIR is a variety folder (variety.json, its shapes file, measured.csv; docs/varieties.md).
Exits 0 when the variety is valid, 2 with the file and field of the first problem otherwise.
Warns (on stderr, exit 0) when volume_scale does not name the SHA-256 of the shapes file it
sits beside: a volume scale is calibrated for one shapes file's models and is wrong for others.
)";

constexpr const char* kNewAbout =
    R"(Creates the folder DIR (its name is the variety's name: letters, digits, '_' and '-') from the
variety folder SRC: copies SRC's shapes file and shape specs (shape_spec*.json) as a start,
writes variety.json with the name changed, the description and notes replaced by what is left
to do, and no volume_scale; writes measured.csv with its header only. Nothing of SRC's
measurements or fill-height calibration is carried over, so `repose variety check DIR` fails
until measured.csv holds the new variety's data. DIR must not exist; it appears complete or
not at all.
)";

fs::path default_materials(const fs::path& dir) {
  return dir / ".." / ".." / "materials.json";
}

void warn_volume_scale(const repose::variety::Variety& v) {
  if (!v.has_volume_scale) return;
  const std::string actual = repose::audit::sha256_file(v.shapes_file);
  const std::string vf = (v.dir / "variety.json").string();
  if (!v.volume_scale_shapes_sha256) {
    fmt::print(stderr,
               "repose variety: warning: {}: field 'volume_scale.shapes_sha256' missing: nothing "
               "says the scales belong to {}. After its fill-height calibration "
               "(docs/varieties.md) record \"shapes_sha256\": \"{}\".\n",
               vf, v.shapes_file.filename().string(), actual);
  } else if (*v.volume_scale_shapes_sha256 != actual) {
    fmt::print(stderr,
               "repose variety: warning: {}: field 'volume_scale.shapes_sha256': the scales were "
               "calibrated for a shapes file with SHA-256 {}, but {} is {}: redo the fill-height "
               "calibration (docs/varieties.md) and record the new SHA-256.\n",
               vf, *v.volume_scale_shapes_sha256, v.shapes_file.filename().string(), actual);
  }
}

int check(const std::vector<std::string>& args) {
  repose::app::CommandLine cl("repose variety check", kCheckAbout);
  cl.positional("DIR", "the variety folder");
  cl.option("materials", "FILE", "default DIR/../../materials.json (data/materials.json)");
  if (const auto rc = cl.parse(args)) return *rc;
  const fs::path dir = cl.required("DIR");
  const fs::path materials = cl.get_or("materials", default_materials(dir).string());
  const auto v = repose::variety::load_variety(dir, materials);
  fmt::print("variety {} ({}): material {} ({} kg/m^3)\n", v.name, dir.string(), v.material,
             v.material_density);
  fmt::print("templates ({}):\n", v.shapes_file.filename().string());
  for (const auto& t : v.templates)
    fmt::print("  {:<16} {:>3} spheres  volume {:.4e} m^3  mass {:.4e} kg  volume_scale {}\n",
               t.clump.name, t.clump.spheres.size(), t.mass.volume, t.mass.mass, t.volume_scale);
  fmt::print("mix (by number):\n");
  for (const auto& e : v.mix) {
    fmt::print("  {:<16} weight {:>5}  share {:5.1f} %", e.template_name, e.weight, 100 * e.share);
    if (e.measured_share_percent) fmt::print("  (measured {:.1f} %)", *e.measured_share_percent);
    fmt::print("\n");
  }
  fmt::print("size distribution: {} {}, mean {}, relative sd {}, truncated at {} sd\n",
             v.size.enabled ? "enabled" : "disabled", v.size.distribution, v.size.mean,
             v.size.relative_sd, v.size.truncate_at_sd);
  fmt::print("measured:\n");
  for (const auto& s : v.summarise_measured())
    fmt::print("  {:<20} {:<12} {:.2f} ± {:.2f} {} (n = {})\n", s.container, s.observable, s.mean,
               s.sd, s.unit, s.n);
  warn_volume_scale(v);
  return 0;
}

void copy_file_into(const fs::path& from, const fs::path& dir) {
  fs::copy_file(from, dir / from.filename());
}

int create(const std::vector<std::string>& args) {
  repose::app::CommandLine cl("repose variety new", kNewAbout);
  cl.positional("DIR", "the new variety folder, e.g. data/varieties/zhengdan958");
  cl.option("from", "SRC", "the variety folder to start from, e.g. data/varieties/longdan5", true);
  cl.option("materials", "FILE", "SRC's materials (default SRC/../../materials.json)");
  if (const auto rc = cl.parse(args)) return *rc;
  const fs::path dir = fs::path(cl.required("DIR")).lexically_normal();
  const fs::path src = cl.required("from");
  const std::string name = (dir.has_filename() ? dir : dir.parent_path()).filename().string();
  if (!std::regex_match(name, std::regex("[A-Za-z0-9][A-Za-z0-9_-]*")))
    throw InputError("command line", "DIR",
                     fmt::format("'{}' is not a variety name (letters, digits, '_', '-')", name));
  if (fs::exists(dir)) throw InputError("command line", "DIR", dir.string() + " already exists");
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent))
    throw InputError("command line", "DIR", "no folder " + parent.string() + " to create it in");
  const auto source =
      repose::variety::load_variety(src, cl.get_or("materials", default_materials(src).string()));
  json j = repose::io::read_json_file(src / "variety.json", "variety file");

  const std::string shapes = source.shapes_file.filename().string();
  j["name"] = name;
  j["description"] = "TODO: the variety, where it was grown, its moisture content.";
  j["measured"] = "measured.csv";
  j.erase("volume_scale");
  j.erase("source");
  j["notes"] = json::array(
      {fmt::format("Started with `repose variety new` from {} ({}).", source.name, src.string()),
       "TODO measured.csv: this variety's own angles of repose (and fill height, bulk density "
       "if measured), one row per replicate.",
       fmt::format("TODO kernel shapes: {} and shape_spec*.json are {}'s; set the dimensions of "
                   "this variety's kernels (or scanned STL meshes) and rebuild the shapes file "
                   "with `repose shapes --spec ...`.",
                   shapes, source.name),
       "TODO mix: the shares of each shape class, counted on this variety's kernels.",
       "TODO volume_scale: redo the fill-height calibration for these shapes "
       "(docs/varieties.md) and record volume_scale with its shapes_sha256.",
       "TODO material: corn's density and the wall interactions in materials.json are "
       "general; replace them if this variety's were measured."});

  const fs::path tmp = parent / fmt::format(".{}.new.{}", name, ::getpid());
  fs::remove_all(tmp);
  try {
    fs::create_directory(tmp);
    copy_file_into(source.shapes_file, tmp);
    for (const auto& e : fs::directory_iterator(src)) {
      const std::string f = e.path().filename().string();
      if (e.is_regular_file() && f.rfind("shape_spec", 0) == 0 && f.size() > 5 &&
          f.substr(f.size() - 5) == ".json" && f != shapes)
        copy_file_into(e.path(), tmp);
    }
    std::ofstream(tmp / "variety.json") << j.dump(2) << "\n";
    std::ofstream(tmp / "measured.csv") << "container,observable,replicate,value,unit\n";
    fs::rename(tmp, dir);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  fmt::print("variety {} created in {} from {}\n", name, dir.string(), src.string());
  for (const auto& note : j["notes"]) {
    const std::string n = note.get<std::string>();
    if (n.rfind("TODO", 0) == 0) fmt::print("  {}\n", n);
  }
  fmt::print("Then `repose variety check {}` must exit 0.\n", dir.string());
  return 0;
}

int run_variety(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "check") return check({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "new") return create({args.begin() + 1, args.end()});
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    fmt::print("usage: repose variety check|new ...\n\n{}", kAbout);
    return 0;
  }
  fmt::print(stderr,
             "repose variety: error: command line: {}\nusage: repose variety check|new ...\n\n{}",
             args.empty() ? "a subcommand is needed"
                          : fmt::format("field '{}': unknown subcommand (check, new)", args[0]),
             kAbout);
  return 2;
}

const repose::app::CommandRegistration reg{"variety", "check a variety folder, or start one",
                                           &run_variety};

}  // namespace
