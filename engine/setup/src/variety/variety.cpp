#include "repose/variety/variety.hpp"

#include <cmath>
#include <fstream>
#include <set>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "repose/io/json_file.hpp"
#include "repose/error.hpp"
#include "repose/input_limits.hpp"

namespace repose::variety {
namespace {

using io::allow_only;

using nlohmann::json;

// Measured shares are rounded to a tenth of a percent, or to whole kernels of a small sample.
constexpr double kShareSumTolerancePercent = 1.0;

json read_json(const std::filesystem::path& path, const std::string& what) {
  return io::read_json_file(path, what);
}

const json& need(const json& j, const std::string& key, const std::string& file,
                 const std::string& field, json::value_t type) {
  if (!j.is_object() || !j.contains(key)) throw InputError(file, field, "missing");
  const json& v = j[key];
  const bool ok = type == json::value_t::number_float ? v.is_number() : v.type() == type;
  if (!ok) throw InputError(file, field, fmt::format("expected a {}", json(type).type_name()));
  return v;
}

std::string need_string(const json& j, const std::string& key, const std::string& file,
                        const std::string& field) {
  const std::string s = need(j, key, file, field, json::value_t::string);
  if (s.empty()) throw InputError(file, field, "empty");
  return s;
}

double need_positive(const json& j, const std::string& key, const std::string& file,
                     const std::string& field) {
  const double v = need(j, key, file, field, json::value_t::number_float);
  if (!(v > 0) || !std::isfinite(v))
    throw InputError(file, field, fmt::format("{} must be a positive number", v));
  return v;
}

// The file that field `key` of variety.json names: relative, and inside the variety folder once
// '..' and symbolic links are resolved (docs/varieties.md), so that the folder alone is the
// variety and the workflow tracks exactly the files read here.
std::filesystem::path file_inside(const std::filesystem::path& dir, const json& j,
                                  const std::string& key, const std::string& vf) {
  namespace fs = std::filesystem;
  const std::string name = need_string(j, key, vf, key);
  const fs::path rel(name);
  if (rel.is_absolute())
    throw InputError(vf, key,
                     fmt::format("'{}' is an absolute path: give a file inside the variety folder "
                                 "{}",
                                 name, dir.string()));
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(dir), ec);
  const fs::path real = fs::weakly_canonical(fs::absolute(dir / rel), ec);
  const fs::path below = real.lexically_relative(root);
  if (ec || below.empty() || below == "." || *below.begin() == "..")
    throw InputError(vf, key,
                     fmt::format("'{}' is not a file inside the variety folder {} (no '..', no "
                                 "symbolic link out of it)",
                                 name, dir.string()));
  return dir / rel;
}

double material_density(const std::filesystem::path& path, const std::string& name,
                        const std::string& variety_file) {
  const json m = read_json(path, "materials file");
  const std::string file = path.string();
  const json& mats = need(m, "materials", file, "materials", json::value_t::object);
  if (!mats.contains(name))
    throw InputError(variety_file, "material",
                     fmt::format("'{}' is not defined in {}", name, file));
  return need_positive(mats[name], "density", file, fmt::format("materials.{}.density", name));
}

}  // namespace

const VarietyTemplate* Variety::find_template(const std::string& n) const {
  for (const auto& t : templates)
    if (t.clump.name == n) return &t;
  return nullptr;
}

Variety load_variety(const std::filesystem::path& dir, const std::filesystem::path& materials) {
  Variety v;
  v.dir = dir;
  const auto vpath = dir / "variety.json";
  const std::string vf = vpath.string();
  const json j = read_json(vpath, "variety file");
  if (!j.is_object()) throw InputError(vf, "", "must be a JSON object");
  allow_only(j,
             {"name", "description", "material", "shapes", "measured", "mix", "size_distribution",
              "volume_scale", "fill_calibration", "notes", "source"},
             vf, "");
  v.name = need_string(j, "name", vf, "name");
  if (j.contains("description"))
    v.description =
        need(j, "description", vf, "description", json::value_t::string).get<std::string>();
  v.material = need_string(j, "material", vf, "material");
  v.material_density = material_density(materials, v.material, vf);

  // Templates, with the volume-scale hook applied.
  const auto spath = file_inside(dir, j, "shapes", vf);
  v.shapes_file = spath;
  const std::string sf = spath.string();
  const json shapes = read_json(spath, "shapes file");
  const json& list = need(shapes, "templates", sf, "templates", json::value_t::array);
  if (list.empty()) throw InputError(sf, "templates", "no templates");
  const json scales = j.contains("volume_scale")
                          ? need(j, "volume_scale", vf, "volume_scale", json::value_t::object)
                          : json::object();
  v.has_volume_scale = j.contains("volume_scale");
  if (scales.contains("shapes_sha256"))
    v.volume_scale_shapes_sha256 =
        need_string(scales, "shapes_sha256", vf, "volume_scale.shapes_sha256");
  std::set<std::string> names;
  for (size_t n = 0; n < list.size(); ++n) {
    VarietyTemplate t;
    t.clump = shapes::template_from_json(list[n], sf, fmt::format("templates[{}]", n));
    if (!names.insert(t.clump.name).second)
      throw InputError(sf, fmt::format("templates[{}].name", n),
                       fmt::format("template '{}' appears twice", t.clump.name));
    if (t.clump.material != v.material)
      throw InputError(sf, fmt::format("templates[{}].material", n),
                       fmt::format("'{}' differs from the variety's material '{}'",
                                   t.clump.material, v.material));
    if (scales.contains(t.clump.name))
      t.volume_scale = need_positive(scales, t.clump.name, vf, "volume_scale." + t.clump.name);
    const double s = std::cbrt(t.volume_scale);
    for (auto& sp : t.clump.spheres) {
      sp.center *= s;
      sp.radius *= s;
    }
    t.mass = union_mass_properties(t.clump.spheres, v.material_density);
    v.templates.push_back(std::move(t));
  }
  for (const auto& [key, val] : scales.items())
    if (key != "source" && key != "shapes_sha256" && !names.count(key))
      throw InputError(vf, "volume_scale." + key, fmt::format("no template '{}' in {}", key, sf));

  // Mix by number.
  const json& mix = need(j, "mix", vf, "mix", json::value_t::object);
  const std::string basis =
      mix.contains("basis") ? need_string(mix, "basis", vf, "mix.basis") : "number";
  if (basis != "number") throw InputError(vf, "mix.basis", "only 'number' is supported");
  allow_only(mix, {"basis", "entries", "source"}, vf, "mix");
  const json& entries = need(mix, "entries", vf, "mix.entries", json::value_t::array);
  if (entries.empty()) throw InputError(vf, "mix.entries", "empty");
  double total = 0;
  size_t with_share = 0;
  double share_total = 0;
  for (size_t n = 0; n < entries.size(); ++n) {
    const std::string at = fmt::format("mix.entries[{}]", n);
    if (!entries[n].is_object()) throw InputError(vf, at, "expected an object");
    allow_only(entries[n], {"template", "class", "weight", "measured_share_percent", "source"}, vf,
               at);
    MixEntry e;
    e.template_name = need_string(entries[n], "template", vf, at + ".template");
    if (!v.find_template(e.template_name))
      throw InputError(vf, at + ".template",
                       fmt::format("no template '{}' in {}", e.template_name, sf));
    for (size_t k = 0; k < v.mix.size(); ++k)
      if (v.mix[k].template_name == e.template_name)
        throw InputError(vf, at + ".template",
                         fmt::format("template '{}' is already in mix.entries[{}]; give each "
                                     "template once",
                                     e.template_name, k));
    const std::string cls = need_string(entries[n], "class", vf, at + ".class");
    const auto parsed = shapes::parse_shape_class(cls);
    if (!parsed) throw InputError(vf, at + ".class", fmt::format("unknown shape class '{}'", cls));
    e.shape_class = *parsed;
    e.weight = need_positive(entries[n], "weight", vf, at + ".weight");
    if (entries[n].contains("measured_share_percent"))
      e.measured_share_percent = need(entries[n], "measured_share_percent", vf,
                                      at + ".measured_share_percent", json::value_t::number_float)
                                     .get<double>();
    if (e.measured_share_percent) {
      const double pc = *e.measured_share_percent;
      if (!(pc >= 0 && pc <= 100))
        throw InputError(vf, at + ".measured_share_percent",
                         fmt::format("{} is not a percentage in [0, 100]", pc));
      ++with_share;
      share_total += pc;
    }
    total += e.weight;
    v.mix.push_back(std::move(e));
  }
  if (!(total > 0)) throw InputError(vf, "mix.entries", "weights do not sum to a positive total");
  // Measured shares, when given, describe the whole sample: given for all entries, summing to
  // 100 % within rounding.
  if (with_share > 0) {
    for (size_t n = 0; n < v.mix.size(); ++n)
      if (!v.mix[n].measured_share_percent)
        throw InputError(vf, fmt::format("mix.entries[{}].measured_share_percent", n),
                         "missing: given for the other entries, it must be given for all");
    if (std::abs(share_total - 100) > kShareSumTolerancePercent)
      throw InputError(vf, "mix.entries",
                       fmt::format("measured_share_percent sums to {:.6g} %, not 100 % (within "
                                   "{} percentage point)",
                                   share_total, kShareSumTolerancePercent));
  }
  for (auto& e : v.mix) e.share = e.weight / total;

  // Size distribution (declared; the engine samples it only when enabled).
  if (j.contains("size_distribution")) {
    const json& d = need(j, "size_distribution", vf, "size_distribution", json::value_t::object);
    allow_only(
        d,
        {"enabled", "distribution", "quantity", "mean", "relative_sd", "truncate_at_sd", "source"},
        vf, "size_distribution");
    if (d.contains("enabled"))
      v.size.enabled =
          need(d, "enabled", vf, "size_distribution.enabled", json::value_t::boolean).get<bool>();
    v.size.distribution = need_string(d, "distribution", vf, "size_distribution.distribution");
    if (v.size.distribution != "normal")
      throw InputError(vf, "size_distribution.distribution", "only 'normal' is supported");
    v.size.mean = need_positive(d, "mean", vf, "size_distribution.mean");
    const double sd =
        need(d, "relative_sd", vf, "size_distribution.relative_sd", json::value_t::number_float);
    if (!(sd >= 0)) throw InputError(vf, "size_distribution.relative_sd", "must be >= 0");
    v.size.relative_sd = sd;
    if (d.contains("truncate_at_sd"))
      v.size.truncate_at_sd =
          need_positive(d, "truncate_at_sd", vf, "size_distribution.truncate_at_sd");
    if (v.size.mean - v.size.truncate_at_sd * v.size.mean * sd <= 0)
      throw InputError(vf, "size_distribution", "the truncated distribution reaches sizes <= 0");
  }

  // The counted fill the volume scales are calibrated against (the workflow's fill_height rule).
  if (j.contains("fill_calibration")) {
    const std::string at = "fill_calibration";
    const json& f = need(j, at, vf, at, json::value_t::object);
    allow_only(f, {"container", "count", "target_height_m", "source"}, vf, at);
    FillCalibration fc;
    fc.container = need_string(f, "container", vf, at + ".container");
    const double count = need_positive(f, "count", vf, at + ".count");
    if (count != std::floor(count) || count > static_cast<double>(kMaxClumpCount))
      throw InputError(
          vf, at + ".count",
          fmt::format("{} is not a whole number of kernels in 1..{}", count, kMaxClumpCount));
    fc.count = static_cast<long>(count);
    fc.target_height = need_positive(f, "target_height_m", vf, at + ".target_height_m");
    if (fc.target_height > 10)
      throw InputError(
          vf, at + ".target_height_m",
          fmt::format("{} m is not a fill height in a laboratory container", fc.target_height));
    v.fill = fc;
  }

  v.measured = read_measured_csv(file_inside(dir, j, "measured", vf));
  return v;
}

}  // namespace repose::variety
