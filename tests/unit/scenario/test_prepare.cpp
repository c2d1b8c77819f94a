// `repose prepare`: the assembled run file, --set, and broken containers.
#include <catch2/catch.hpp>

#include <functional>

#include "repose/io/run_file.hpp"
#include "repose/scenario/container.hpp"
#include "scenario_cli.hpp"

using namespace scenario_test;
using nlohmann::json;

namespace {

const repose::Interaction& corn_with(const repose::SimulationSpec& s, const std::string& other) {
  return s.materials.interaction(s.materials.index_of("corn"), s.materials.index_of(other));
}

}  // namespace

TEST_CASE("prepare: the box run file loads with the factors, templates, walls and seed",
          "[scenario][prepare]") {
  const auto d = scratch("box");
  const auto out = d / "run.json";
  const auto r = repose_cli(prepare_args(kLongdan, kBox, out), d);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto spec = repose::load_run_file(out);
  CHECK(spec.seed == 7);
  CHECK(spec.templates.size() == 5);
  REQUIRE(spec.walls.size() == 6);  // floor, back, front, two sides, baffle
  CHECK(spec.walls[5].name == "baffle");
  CHECK(spec.walls[5].motion.velocity.z() == Approx(0.02));
  CHECK(spec.walls[5].motion.start == Approx(0.90));
  CHECK(corn_with(spec, "corn").static_friction == Approx(0.3));
  CHECK(corn_with(spec, "corn").rolling_friction == Approx(0.05));
  CHECK(corn_with(spec, "corn").restitution == Approx(0.37));
  // Table 1: corn against organic glass.
  CHECK(corn_with(spec, "acrylic").static_friction == Approx(0.459));
  CHECK(corn_with(spec, "acrylic").rolling_friction == Approx(0.0931));
  REQUIRE(spec.insertions.size() == 1);
  CHECK(spec.insertions[0].count == 500);
  CHECK(spec.insertions[0].duration == Approx(0.59));
  CHECK(spec.insertions[0].region.hi.x() == Approx(0.05));  // behind the baffle
  // The mix 13:14:3:2:1 of the variety.
  double total = 0, cone = 0;
  for (const auto& [t, w] : spec.insertions[0].mix) {
    total += w;
    if (spec.templates[t].name == "spherical_cone") cone = w;
  }
  CHECK(cone / total == Approx(14.0 / 33));
  CHECK(spec.stop.clear_walls == std::vector<int>{5});
  // The variety's volume_scale reached the templates: same as the loader's.
  const auto j = load_json(out);
  CHECK(j["source"]["variety_name"] == "longdan5");
  CHECK(j["source"]["measure"]["method"] == "slope");
}

TEST_CASE("prepare: the cylinder stands on an aluminium floor and is lifted",
          "[scenario][prepare]") {
  const auto d = scratch("cyl");
  const auto out = d / "run.json";
  const auto r = repose_cli(prepare_args(kLongdan, kCylinder, out, "--seed 3"), d);
  // --seed twice is an error: the interface never silently picks one.
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--seed") != std::string::npos);
  REQUIRE(repose_cli(
              "prepare --variety " + kLongdan.string() + " --container " + kCylinder.string() +
                  " --static-friction 0.1 --rolling-friction 0.09 --seed 3 --out " + out.string(),
              d)
              .exit_code == 0);
  const auto spec = repose::load_run_file(out);
  REQUIRE(spec.walls.size() == 2);
  CHECK(spec.walls[1].type == repose::WallType::kCylinder);
  CHECK(spec.walls[1].radius == Approx(0.027));
  CHECK(spec.materials[spec.walls[0].material].name == "aluminium");
  CHECK(corn_with(spec, "corn").static_friction == Approx(0.1));
  CHECK(corn_with(spec, "corn").rolling_friction == Approx(0.09));
  CHECK(corn_with(spec, "aluminium").static_friction == Approx(0.342));
  CHECK(spec.seed == 3);
}

TEST_CASE("prepare --set replaces one field, unknown paths and wrong kinds are exit 2",
          "[scenario][prepare]") {
  const auto d = scratch("set");
  const auto out = d / "run.json";
  REQUIRE(repose_cli(prepare_args(kLongdan, kBox, out,
                                  "--set time.stiffness_scale=0.001 --set insertions.0.count=120 "
                                  "--set name=trial"),
                     d)
              .exit_code == 0);
  const auto spec = repose::load_run_file(out);
  CHECK(spec.stiffness_scale == Approx(0.001));
  CHECK(spec.insertions[0].count == 120);
  CHECK(spec.name == "trial");
  CHECK(load_json(out)["source"]["overrides"].size() == 3);

  struct Bad {
    std::string set, says;
  };
  for (const Bad& b :
       {Bad{"time.stifness_scale=0.1", "time.stifness_scale"},
        Bad{"insertions.3.count=5", "index out of range"},
        Bad{"insertions.0.count='\"many\"'", "expected a number, got a string"},
        Bad{"stop.max_time=-1", "stop.max_time"}, Bad{"source.variety=x", "provenance"},
        // Exit 1 with nlohmann's or stoul's raw text before.
        Bad{"stop.max_time=1e999", "'--set stop.max_time': '1e999' is out of range of a double"},
        Bad{"insertions.99999999999999999999.count=5", "index out of range"},
        Bad{"insertions.0.count=4294967297", "insertions[0].count"}}) {
    fs::remove(out);
    const auto r = repose_cli(prepare_args(kLongdan, kBox, out, "--set " + b.set), d);
    INFO(b.set << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(b.says) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("prepare: a broken container is exit 2 naming the file and the field",
          "[scenario][prepare]") {
  const auto d = scratch("broken");
  struct Case {
    std::string tag, field;
    std::function<void(json&)> edit;
  };
  const std::vector<Case> cases{
      {"missing_count", "fill.count", [](json& j) { j["fill"].erase("count"); }},
      // Integers that a cast to int wrapped to 1.
      {"wrapping_count", "fill.count", [](json& j) { j["fill"]["count"] = 4294967297LL; }},
      {"wrapping_batches", "fill.batches", [](json& j) { j["fill"]["batches"] = 4294967297LL; }},
      {"more_batches_than_kernels", "fill.batches", [](json& j) { j["fill"]["batches"] = 501; }},
      {"negative_speed", "lift.speed", [](json& j) { j["lift"]["speed"] = -0.02; }},
      {"baffle_outside", "geometry.baffle_x", [](json& j) { j["geometry"]["baffle_x"] = 0.12; }},
      {"early_lift", "lift.start", [](json& j) { j["lift"]["start"] = 0.3; }},
      {"fill_above_box", "fill.z_range",
       [](json& j) {
         j["fill"]["z_range"] = {0.05, 0.2};
       }},
      {"measure_mismatch", "measure.baffle_x", [](json& j) { j["measure"]["baffle_x"] = 0.04; }},
      {"measure_typo", "measure.slice_yy", [](json& j) { j["measure"]["slice_yy"] = 0.03; }},
      {"unknown_material", "geometry.floor_material",
       [](json& j) { j["geometry"]["floor_material"] = "oak"; }},
  };
  for (const auto& c : cases) {
    json j = load_json(kBox);
    c.edit(j);
    const auto file = d / (c.tag + ".json");
    std::ofstream(file) << j.dump(1);
    const auto out = d / "run.json";
    const auto r =
        repose_cli(prepare_args(kLongdan, file, out,
                                "--materials " + (kData / "materials.json").string() +
                                    " --engine " + (kData / "engine_defaults.json").string()),
                   d);
    INFO(c.tag << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(file.string()) != std::string::npos);
    CHECK(r.err.find("'" + c.field + "'") != std::string::npos);
  }
  // A broken variety is reported by the variety loader, naming its file.
  const auto r = repose_cli(prepare_args(d, kBox, d / "run.json"), d);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("variety.json") != std::string::npos);
}
