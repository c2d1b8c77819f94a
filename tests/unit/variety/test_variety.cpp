#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "repose/error.hpp"
#include "repose/variety/variety.hpp"
#include "support/cli_workdir.hpp"
#include "support/scratch_path.hpp"

using namespace repose;
using namespace repose::variety;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kData = fs::path(REPOSE_SOURCE_DIR) / "data";
const fs::path kLongdan = kData / "varieties" / "longdan5";
const fs::path kMaterials = kData / "materials.json";

cli::Run run_cli(const std::string& args, const fs::path& dir) {
  return cli::run_repose(args, dir);
}

json load(const fs::path& p) {
  return json::parse(std::ifstream(p));
}
void save(const fs::path& p, const json& j) {
  std::ofstream(p) << j.dump(1);
}

// A copy of longdan5 in a temp dir, broken by `edit`.
fs::path broken_copy(const std::string& tag, const std::function<void(const fs::path&)>& edit) {
  const fs::path d = support::scratch_path("variety") / tag;
  fs::remove_all(d);
  fs::create_directories(d);
  for (const char* f : {"variety.json", "shapes.json", "measured.csv"})
    fs::copy(kLongdan / f, d / f);
  // The loader is tested on the 20-sphere shapes file; the variety itself names the 10-sphere
  // models that the runs use (docs/scenarios.md), whose loading the first test checks.
  json v = load(d / "variety.json");
  v["shapes"] = "shapes.json";
  save(d / "variety.json", v);
  edit(d);
  return d;
}

}  // namespace

TEST_CASE("longdan5 loads: five templates, mix 13:14:3:2:1, Table 2 means", "[variety]") {
  const Variety v = load_variety(kLongdan, kMaterials);
  CHECK(v.name == "longdan5");
  CHECK(v.material_density == 1180);
  REQUIRE(v.templates.size() == 5);
  REQUIRE(v.mix.size() == 5);
  const double expect[5] = {13, 14, 3, 2, 1};
  for (int n = 0; n < 5; ++n) CHECK_THAT(v.mix[n].share, WithinRel(expect[n] / 33, 1e-12));
  CHECK(v.mix[0].template_name == "horse_tooth");
  CHECK(*v.mix[1].measured_share_percent == 42.7);
  // The rounded mix stays within 0.5 percentage points of the measured shares.
  for (const auto& e : v.mix) CHECK(std::abs(100 * e.share - *e.measured_share_percent) < 0.5);
  CHECK_FALSE(v.size.enabled);
  CHECK(v.size.relative_sd == 0.05);
  for (const auto& t : v.templates) {
    INFO(t.clump.name);
    // The reduced-cost 10-sphere models, with the bulk-density volume adjustment of §2.1.3.
    CHECK(t.clump.spheres.size() == 10);
    CHECK(t.volume_scale > 0.85);
    CHECK(t.volume_scale < 1.1);
    // Kernel masses 0.2-0.3 g: a thousand-kernel weight of 200-300 g, usual for dent corn (the
    // adjusted 10-sphere spherical cone is 0.197 g).
    CHECK(t.mass.mass > 1.9e-4);
    CHECK(t.mass.mass < 3.0e-4);
    CHECK(std::abs(t.clump.provenance["build"]["fit"]["volume_error"].get<double>()) < 0.15);
  }
  const auto s = v.summarise_measured();
  REQUIRE(s.size() == 2);
  CHECK(s[0].container == "acrylic_box");
  CHECK(s[0].n == 5);
  CHECK_THAT(s[0].mean, WithinAbs(22.73, 0.005));
  CHECK_THAT(s[0].sd, WithinAbs(0.93, 0.005));
  CHECK(s[1].container == "aluminium_cylinder");
  CHECK_THAT(s[1].mean, WithinAbs(26.56, 0.005));
  CHECK_THAT(s[1].sd, WithinAbs(1.47, 0.005));
}

TEST_CASE("variety check CLI: longdan5 passes", "[variety][cli]") {
  const fs::path d = broken_copy("ok", [](const fs::path&) {});
  const auto r =
      run_cli("variety check " + kLongdan.string() + " --materials " + kMaterials.string(), d);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
}

TEST_CASE("variety check CLI: each broken variety exits 2 naming file and field",
          "[variety][cli]") {
  struct Broken {
    std::string tag, file, field;
    std::function<void(const fs::path&)> edit;
    std::string says = "";  // what the message must also say, if anything
  };
  auto edit_json = [](const char* file, std::function<void(json&)> f) {
    return [=](const fs::path& d) {
      json j = load(d / file);
      f(j);
      save(d / file, j);
    };
  };
  // A text edit, for what json cannot hold (1e999).
  auto edit_text = [](const char* file, std::string from, std::string to) {
    return [=](const fs::path& d) {
      std::stringstream s;
      s << std::ifstream(d / file).rdbuf();
      std::string t = s.str();
      REQUIRE(t.find(from) != std::string::npos);
      t.replace(t.find(from), from.size(), to);
      std::ofstream(d / file) << t;
    };
  };
  auto append_csv = [](std::string row) {
    return [=](const fs::path& d) { std::ofstream(d / "measured.csv", std::ios::app) << row; };
  };
  auto edit_csv = [](std::string from, std::string to) {
    return [=](const fs::path& d) {
      std::stringstream s;
      s << std::ifstream(d / "measured.csv").rdbuf();
      std::string t = s.str();
      t.replace(t.find(from), from.size(), to);
      std::ofstream(d / "measured.csv") << t;
    };
  };
  const std::vector<Broken> cases = {
      {"missing_measured", "measured.csv", "",
       [](const fs::path& d) { fs::remove(d / "measured.csv"); }},
      {"missing_shapes", "shapes.json", "",
       [](const fs::path& d) { fs::remove(d / "shapes.json"); }},
      {"unknown_class", "variety.json", "mix.entries[3].class",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][3]["class"] = "flint"; })},
      {"absent_template", "variety.json", "mix.entries[1].template",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][1]["template"] = "popcorn"; })},
      {"zero_weight", "variety.json", "mix.entries[2].weight",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][2]["weight"] = 0; })},
      {"negative_weight", "variety.json", "mix.entries[0].weight",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][0]["weight"] = -13; })},
      {"text_weight", "variety.json", "mix.entries[4].weight",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][4]["weight"] = "one"; })},
      {"negative_radius", "shapes.json", "templates[2].spheres[5][3]",
       edit_json("shapes.json", [](json& j) { j["templates"][2]["spheres"][5][3] = -0.001; })},
      {"zero_radius", "shapes.json", "templates[0].spheres[0][3]",
       edit_json("shapes.json", [](json& j) { j["templates"][0]["spheres"][0][3] = 0; })},
      {"zero_volume_scale", "variety.json", "volume_scale.oblate",
       edit_json("variety.json", [](json& j) { j["volume_scale"]["oblate"] = 0; })},
      {"fractional_fill_count", "variety.json", "fill_calibration.count",
       edit_json("variety.json", [](json& j) { j["fill_calibration"]["count"] = 499.5; })},
      {"huge_fill_count", "variety.json", "fill_calibration.count",
       edit_json("variety.json", [](json& j) { j["fill_calibration"]["count"] = 4294967297.0; })},
      {"fill_target_in_mm", "variety.json", "fill_calibration.target_height_m",
       edit_json("variety.json", [](json& j) { j["fill_calibration"]["target_height_m"] = 56.1; })},
      {"negative_fill_target", "variety.json", "fill_calibration.target_height_m",
       edit_json("variety.json",
                 [](json& j) { j["fill_calibration"]["target_height_m"] = -0.0561; })},
      {"misspelt_fill_key", "variety.json", "fill_calibration.cuont",
       edit_json("variety.json", [](json& j) { j["fill_calibration"]["cuont"] = 500; })},
      {"fill_without_container", "variety.json", "fill_calibration.container",
       edit_json("variety.json", [](json& j) { j["fill_calibration"].erase("container"); })},
      {"negative_size_mean", "variety.json", "size_distribution.mean",
       edit_json("variety.json", [](json& j) { j["size_distribution"]["mean"] = -1; })},
      {"unknown_material", "variety.json", "material",
       edit_json("variety.json", [](json& j) { j["material"] = "wheat"; })},
      {"angle_in_rad", "measured.csv", "unit", edit_csv("23.29,deg", "0.406,rad")},
      {"height_in_mm", "measured.csv", "unit",
       [](const fs::path& d) {
         std::ofstream(d / "measured.csv", std::ios::app) << "acrylic_box,heap_height,1,42,mm\n";
       }},
      {"text_value", "measured.csv", "value", edit_csv("25.77", "25.77x")},
      {"text_value2", "measured.csv", "value", edit_csv("25.77", "n/a")},
      // Physically impossible or repeated measurements.
      {"negative_angle", "measured.csv", "value", edit_csv("22.64", "-22.64"), "line 2:"},
      {"angle_over_90", "measured.csv", "value", edit_csv("22.64", "122.64")},
      {"zero_angle", "measured.csv", "value", edit_csv("22.64", "0")},
      {"duplicated_row", "measured.csv", "replicate",
       append_csv("acrylic_box,angle,1,22.64,deg\n"), "line 12: duplicated row"},
      {"replicate_twice", "measured.csv", "replicate",
       append_csv("acrylic_box,angle,2,25.1,deg\n"), "given twice"},
      {"measured_is_dir", "measured_dir", "",
       [&](const fs::path& d) {
         fs::create_directories(d / "measured_dir");
         edit_json("variety.json", [](json& j) { j["measured"] = "measured_dir"; })(d);
       },
       "is a directory"},
      // variety.json: unknown keys, a template twice, shares that do not make 100 %.
      {"misspelt_size_distribution", "variety.json", "size_distributon",
       edit_json("variety.json",
                 [](json& j) {
                   j["size_distributon"] = j["size_distribution"];
                   j.erase("size_distribution");
                 })},
      {"unknown_size_key", "variety.json", "size_distribution.enable",
       edit_json("variety.json", [](json& j) { j["size_distribution"]["enable"] = true; })},
      {"unknown_mix_key", "variety.json", "mix.bases",
       edit_json("variety.json", [](json& j) { j["mix"]["bases"] = "number"; })},
      {"unknown_entry_key", "variety.json", "mix.entries[2].wieght",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][2]["wieght"] = 3; })},
      {"template_twice", "variety.json", "mix.entries[4].template",
       edit_json("variety.json", [](json& j) { j["mix"]["entries"][4]["template"] = "oblate"; })},
      {"shares_150", "variety.json", "mix.entries",
       edit_json("variety.json",
                 [](json& j) { j["mix"]["entries"][0]["measured_share_percent"] = 89.7; })},
      {"share_missing", "variety.json", "mix.entries[3].measured_share_percent",
       edit_json("variety.json",
                 [](json& j) { j["mix"]["entries"][3].erase("measured_share_percent"); })},
      {"share_negative", "variety.json", "mix.entries[1].measured_share_percent",
       edit_json("variety.json",
                 [](json& j) { j["mix"]["entries"][1]["measured_share_percent"] = -42.7; })},
      {"enabled_text", "variety.json", "size_distribution.enabled",
       edit_json("variety.json", [](json& j) { j["size_distribution"]["enabled"] = "no"; })},
      {"size_mean_1e999", "variety.json", "size_distribution.mean",
       edit_text("variety.json", "\"mean\": 1.0", "\"mean\": 1e999")},
      {"radius_1e999", "shapes.json", "templates[1].spheres[0][3]",
       [&](const fs::path& d) {
         json j = load(d / "shapes.json");
         j["templates"][1]["spheres"][0][3] = 12345.678;
         save(d / "shapes.json", j);
         edit_text("shapes.json", "12345.678", "1e999")(d);
       }},
      // Files outside the variety folder are not the variety's (docs/varieties.md).
      {"shapes_up", "variety.json", "shapes",
       edit_json("variety.json", [](json& j) { j["shapes"] = "../ok/shapes.json"; }), "inside"},
      {"shapes_absolute", "variety.json", "shapes",
       edit_json("variety.json",
                 [](json& j) { j["shapes"] = (kLongdan / "shapes.json").string(); }),
       "absolute"},
      {"measured_symlink_out", "variety.json", "measured",
       [&](const fs::path& d) {
         fs::remove(d / "measured.csv");
         fs::create_symlink(kLongdan / "measured.csv", d / "measured.csv");
       },
       "symbolic link"},
      {"measured_dot", "variety.json", "measured",
       edit_json("variety.json", [](json& j) { j["measured"] = "."; }), "inside"},
      {"shapes_is_dir", "shapes_dir", "",
       [&](const fs::path& d) {
         fs::create_directories(d / "shapes_dir");
         edit_json("variety.json", [](json& j) { j["shapes"] = "shapes_dir"; })(d);
       },
       "is a directory"},
  };
  for (const auto& c : cases) {
    INFO(c.tag);
    const fs::path d = broken_copy(c.tag, c.edit);
    const auto r =
        run_cli("variety check " + d.string() + " --materials " + kMaterials.string(), d);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find((d / c.file).string()) != std::string::npos);
    if (!c.field.empty()) CHECK(r.err.find("field '" + c.field + "'") != std::string::npos);
    if (!c.says.empty()) CHECK(r.err.find(c.says) != std::string::npos);
    // The library raises the same error for the same folder.
    try {
      load_variety(d, kMaterials);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.field() == c.field);
    }
  }
  fs::remove_all(fs::temp_directory_path() / ("repose_variety_" + std::to_string(::getpid())));
}

TEST_CASE("shapes CLI: builds a template file, refuses an open mesh and bad sizes",
          "[shapes][cli]") {
  const fs::path d =
      fs::temp_directory_path() / ("repose_shapes_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  auto r = run_cli(
      "shapes --class spheroid --size 0.009,0.008,0.006 --spheres 6 --volume 2.5e-7 --out " +
          (d / "s.json").string(),
      d);
  REQUIRE(r.exit_code == 0);
  const json t = load(d / "s.json");
  CHECK(t["name"] == "spheroid");
  CHECK(t["material"] == "corn");
  CHECK(t["spheres"].size() == 6);
  CHECK_THAT(t["build"]["model_volume_m3"].get<double>(), WithinRel(2.5e-7, 2e-3));
  CHECK(t["build"]["volume_scale"].get<double>() > 1.0);
  std::ofstream(d / "open.stl")
      << "solid open\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
         "   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid open\n";
  r = run_cli(
      "shapes --stl " + (d / "open.stl").string() + " --spheres 5 --out " + (d / "o.json").string(),
      d);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("not closed") != std::string::npos);
  CHECK_FALSE(fs::exists(d / "o.json"));
  r = run_cli(
      "shapes --class oblate --size 0.01,-0.009,0.004 --spheres 5 --out " + (d / "b.json").string(),
      d);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--size") != std::string::npos);
  r = run_cli(
      "shapes --class dent --size 0.01,0.009,0.004 --spheres 5 --out " + (d / "b.json").string(),
      d);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("unknown shape class") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("shapes CLI: counts that would wrap, a flat or NaN mesh, a directory exit 2",
          "[shapes][cli]") {
  const fs::path d =
      fs::temp_directory_path() / ("repose_shapes_bad_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string cls = "shapes --class spheroid --size 0.009,0.008,0.006 --out " +
                          (d / "s.json").string() + " ";
  // Closed (every edge in two facets) but flat: all four vertices at z = 0.
  std::ofstream flat(d / "flat.stl");
  flat << "solid flat\n";
  const double v[4][3] = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}, {0.01, 0.01, 0}};
  for (const auto& f : {std::array{0, 2, 1}, std::array{0, 1, 3}, std::array{0, 3, 2},
                        std::array{1, 2, 3}}) {
    flat << " facet normal 0 0 1\n  outer loop\n";
    for (int k : f) flat << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
    flat << "  endloop\n endfacet\n";
  }
  flat << "endsolid flat\n";
  flat.close();
  // A binary STL of one facet with a NaN vertex.
  {
    std::ofstream bin(d / "nan.stl", std::ios::binary);
    const std::string header(80, ' ');
    bin.write(header.data(), 80);
    const uint32_t n = 1;
    bin.write(reinterpret_cast<const char*>(&n), 4);
    const float rec[12] = {0, 0, 1, 0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0};
    bin.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const uint16_t attr = 0;
    bin.write(reinterpret_cast<const char*>(&attr), 2);
  }
  fs::create_directories(d / "mesh_dir.stl");
  struct Bad {
    std::string args, says;
  };
  for (const Bad& b : {
           Bad{cls + "--spheres 4294967297", "--spheres"},  // was 1 sphere
           Bad{cls + "--spheres 0", "--spheres"},
           Bad{cls + "--resolution 1e300", "--resolution"},  // undefined cast
           Bad{cls + "--resolution 2", "--resolution"},      // an internal invalid_argument
           Bad{cls + "--resolution 100000", "--resolution"},
           Bad{cls + "--volume inf", "--volume"},
           Bad{"shapes --stl " + (d / "flat.stl").string() + " --out " + (d / "f.json").string(),
               "the mesh is flat"},
           Bad{"shapes --stl " + (d / "nan.stl").string() + " --out " + (d / "n.json").string(),
               "field 'vertex'"},
           Bad{"shapes --stl " + (d / "mesh_dir.stl").string() + " --out " +
                   (d / "m.json").string(),
               "is a directory"},
       }) {
    INFO(b.args);
    const auto r = run_cli(b.args, d);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(b.says) != std::string::npos);
  }
  // A spec file: counts checked as integers in range; 1e999 names its field.
  std::ofstream(d / "spec.json")
      << R"({"fill": {"spheres": 4294967297}, "templates": [{"name": "k", "class": "spheroid",)"
      << R"( "size_m": [0.009, 0.008, 0.006]}]})";
  auto r = run_cli("shapes --spec " + (d / "spec.json").string() + " --out " +
                       (d / "t.json").string(),
                   d);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("field 'fill.spheres'") != std::string::npos);
  std::ofstream(d / "spec.json")
      << R"({"templates": [{"name": "k", "class": "spheroid", "size_m": [0.009, 1e999, 0.006]}]})";
  r = run_cli("shapes --spec " + (d / "spec.json").string() + " --out " + (d / "t.json").string(),
              d);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("field 'templates[0].size_m[1]'") != std::string::npos);
  CHECK_FALSE(fs::exists(d / "t.json"));
  fs::remove_all(d);
}
