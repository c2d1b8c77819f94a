// `repose prepare --effect NAME=VALUE`: theta = 0 is the base model, each effect changes only its
// own fields, the aspect stretch is the one asked for, bad effects are InputErrors.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <regex>

#include "repose/io/run_file.hpp"
#include "repose/scenario/effects.hpp"
#include "repose/scenario/prepare.hpp"
#include "scenario_cli.hpp"

using namespace scenario_test;
using nlohmann::json;
using repose::scenario::prepare_run;
using repose::scenario::PrepareInputs;

namespace {

PrepareInputs inputs(const fs::path& variety, const fs::path& container) {
  PrepareInputs in;
  in.variety_dir = variety;
  in.container_file = container;
  in.materials_file = kData / "materials.json";
  in.engine_defaults_file = kData / "engine_defaults.json";
  in.static_friction = 0.3;
  in.rolling_friction = 0.05;
  in.seed = 7;
  return in;
}

json prepare_with(PrepareInputs in, const std::string& name, double theta) {
  in.effects = {{name, theta}};
  return prepare_run(in);
}

json without_effects_record(json run) {
  run["source"].erase("effects");
  return run;
}

// The box with an aluminium floor under acrylic walls, so that walls and floor differ.
fs::path box_on_aluminium(const fs::path& dir) {
  json box = load_json(kBox);
  box["geometry"]["floor_material"] = "aluminium";
  const fs::path file = dir / "box_on_aluminium.json";
  std::ofstream(file) << box.dump(1);
  return file;
}

int interaction_index(const json& run, const std::string& a, const std::string& b) {
  for (size_t k = 0; k < run["interactions"].size(); ++k) {
    const json& p = run["interactions"][k]["pair"];
    if ((p[0] == a && p[1] == b) || (p[0] == b && p[1] == a)) return static_cast<int>(k);
  }
  FAIL("no interaction " << a << "-" << b);
  return -1;
}

std::optional<repose::InputError> error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const repose::InputError& e) {
    return e;
  }
  return std::nullopt;
}

std::vector<Eigen::Vector3d> centres(const json& t) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& s : t["spheres"])
    p.emplace_back(s[0].get<double>(), s[1].get<double>(), s[2].get<double>());
  return p;
}

double extent_along(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& x : p) {
    lo = std::min(lo, axis.dot(x));
    hi = std::max(hi, axis.dot(x));
  }
  return hi - lo;
}

}  // namespace

TEST_CASE("effects: theta = 0 is the base model, byte for byte", "[scenario][effects]") {
  const auto d = scratch("effects_zero");
  for (const auto& [variety, container] :
       {std::pair{kTiny, kBox}, std::pair{kTiny, box_on_aluminium(d)},
        std::pair{kLongdan, kCylinder}}) {
    const json base = prepare_run(inputs(variety, container));
    CHECK(base["source"]["effects"] == json::object());
    for (const auto& e : repose::scenario::effects()) {
      INFO(e.name << " on " << variety << " + " << container);
      const json run = prepare_with(inputs(variety, container), e.name, 0.0);
      CHECK(run["source"]["effects"] == json{{e.name, 0.0}});
      CHECK(without_effects_record(run).dump(1) == without_effects_record(base).dump(1));
      // -0 is 0 too, recorded as 0.
      const json negative_zero = prepare_with(inputs(variety, container), e.name, -0.0);
      CHECK(negative_zero.dump(1) == run.dump(1));
    }
  }
}

TEST_CASE("effects: each changes exactly its own fields", "[scenario][effects]") {
  const auto d = scratch("effects_fields");
  const auto in = inputs(kTiny, box_on_aluminium(d));
  const json base = without_effects_record(prepare_run(in));
  const int acrylic = interaction_index(base, "corn", "acrylic");
  const int aluminium = interaction_index(base, "corn", "aluminium");
  const int corn = interaction_index(base, "corn", "corn");

  struct Case {
    std::string name;
    double theta;
    std::function<void(json&)> expect;  // the base file edited by hand
  };
  const std::vector<Case> cases{
      {"size_std", 0.1, [](json& j) { j["insertions"][0]["scale"]["std"] = 0.1 * 1.0; }},
      {"wall_static_friction", 0.2,
       [&](json& j) {
         // Walls (acrylic) and floor (aluminium), never corn-corn.
         for (int k : {acrylic, aluminium})
           j["interactions"][k]["static_friction"] =
               j["interactions"][k]["static_friction"].get<double>() * (1 + 0.2);
       }},
      {"wall_rolling_friction", -0.5,
       [&](json& j) {
         for (int k : {acrylic, aluminium})
           j["interactions"][k]["rolling_friction"] =
               j["interactions"][k]["rolling_friction"].get<double>() * (1 + -0.5);
       }},
      {"cohesion", 250.0,
       [&](json& j) {
         j["interactions"][corn]["cohesion_energy_density"] = 250.0;
         j["contact"]["cohesion"] = "linear";  // the model that reads it
       }},
      // One switch per registered contact model that is not its kind's default.
      {"rolling_model_cdt", 1.0, [](json& j) { j["contact"]["rolling"] = "cdt"; }},
      {"rolling_model_epsd", 1.0,
       [](json& j) { j["contact"]["rolling"] = {{"model", "epsd"}, {"damping_ratio", 0.3}}; }},
      {"rolling_model_epsd2", 1.0, [](json& j) { j["contact"]["rolling"] = "epsd2"; }},
      {"stiffness_scale", -1.0,
       [](json& j) {
         j["time"]["stiffness_scale"] =
             j["time"]["stiffness_scale"].get<double>() * std::pow(10.0, -1.0);
       }},
  };
  for (const auto& c : cases) {
    json want = base;
    c.expect(want);
    const json run = prepare_with(in, c.name, c.theta);
    INFO(c.name << ": " << json::diff(want, without_effects_record(run)).dump());
    CHECK(run["source"]["effects"] == json{{c.name, c.theta}});
    CHECK(want != base);
    CHECK(without_effects_record(run) == want);
  }
  // The corn-corn friction is the calibration's, whatever the wall effects do.
  const json walls = prepare_with(in, "wall_static_friction", 0.2);
  CHECK(walls["interactions"][corn]["static_friction"] == 0.3);
  CHECK(walls["interactions"][acrylic]["static_friction"].get<double>() == Approx(0.459 * 1.2));
  CHECK(walls["interactions"][aluminium]["static_friction"].get<double>() == Approx(0.342 * 1.2));
  CHECK(prepare_with(in, "stiffness_scale", -1.0)["time"]["stiffness_scale"].get<double>() ==
        Approx(0.001));

  // aspect_scale moves sphere centres and says so in the template's source; nothing else.
  const json stretched = without_effects_record(prepare_with(in, "aspect_scale", 0.2));
  const std::regex allowed(R"(/templates/\d+/(spheres/\d+/[012]|source))");
  for (const auto& op : json::diff(base, stretched)) {
    INFO(op.dump());
    CHECK(op["op"] == "replace");
    CHECK(std::regex_match(op["path"].get<std::string>(), allowed));
  }
  for (const auto& t : stretched["templates"])
    CHECK(t["source"].get<std::string>().find("stretched by --effect aspect_scale=0.2") !=
          std::string::npos);
}

TEST_CASE("effects: a variety's own size distribution is replaced by size_std",
          "[scenario][effects]") {
  const auto d = scratch("effects_size");
  json v = load_json(kTiny / "variety.json");
  for (const auto& f : {v["shapes"].get<std::string>(), v["measured"].get<std::string>()})
    fs::copy_file(kTiny / f, d / f);
  v["size_distribution"] = load_json(kLongdan / "variety.json")["size_distribution"];
  v["size_distribution"]["enabled"] = true;  // relative sd 0.05
  std::ofstream(d / "variety.json") << v.dump(1);
  CHECK(prepare_run(inputs(d, kBox))["insertions"][0]["scale"]["std"].get<double>() ==
        Approx(0.05));
  CHECK(prepare_with(inputs(d, kBox), "size_std", 0.1)["insertions"][0]["scale"]["std"] ==
        0.1 * 1.0);
}

TEST_CASE("effects: aspect_scale stretches the centres along the long axis about their centroid",
          "[scenario][effects]") {
  for (const auto& variety : {kTiny, kLongdan}) {
    const json base = prepare_run(inputs(variety, kBox));
    const json run = prepare_with(inputs(variety, kBox), "aspect_scale", 0.2);
    // It still loads as a run (prepare_run validated it already; this is the reader's view).
    CHECK(repose::parse_run(run, "stretched").templates.size() == base["templates"].size());
    for (size_t k = 0; k < base["templates"].size(); ++k) {
      const auto before = centres(base["templates"][k]), after = centres(run["templates"][k]);
      REQUIRE(after.size() == before.size());
      Eigen::Vector3d c = Eigen::Vector3d::Zero(), c2 = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < before.size(); ++i) {
        c += before[i] / static_cast<double>(before.size());
        c2 += after[i] / static_cast<double>(after.size());
      }
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for (const auto& x : before) m += (x - c) * (x - c).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
      const double size = extent_along(before, eig.eigenvectors().col(2));
      INFO(variety << " " << base["templates"][k]["name"]);
      CHECK((c2 - c).norm() < 1e-12 * size);
      CHECK(extent_along(after, eig.eigenvectors().col(2)) ==
            Approx(1.2 * extent_along(before, eig.eigenvectors().col(2))));
      for (int axis : {0, 1})
        CHECK(extent_along(after, eig.eigenvectors().col(axis)) ==
              Approx(extent_along(before, eig.eigenvectors().col(axis)) / std::sqrt(1.2))
                  .margin(1e-12 * size));
      for (size_t i = 0; i < before.size(); ++i)
        CHECK(run["templates"][k]["spheres"][i][3] == base["templates"][k]["spheres"][i][3]);
    }
  }
}

TEST_CASE("effects: unknown names, bad values and repeats are InputErrors naming --effect NAME",
          "[scenario][effects]") {
  using repose::scenario::parse_effect_value;
  const auto unknown = error_of([] { parse_effect_value("colour", "1"); });
  REQUIRE(unknown);
  CHECK(unknown->file() == "command line");
  CHECK(unknown->field() == "--effect colour");
  for (const auto& e : repose::scenario::effects())
    CHECK(std::string(unknown->what()).find(e.name) != std::string::npos);
  const auto unknown_in_prepare = error_of([] { prepare_with(inputs(kTiny, kBox), "colour", 1); });
  REQUIRE(unknown_in_prepare);
  CHECK(unknown_in_prepare->field() == "--effect colour");

  struct Bad {
    std::string name, value, says;
  };
  for (const Bad& b :
       {Bad{"size_std", "0.34", "0 <= theta < 1/3"}, Bad{"size_std", "-0.01", "0 <= theta < 1/3"},
        Bad{"size_std", "wide", "0 <= theta < 1/3"},
        Bad{"wall_static_friction", "-1", "theta > -1"},
        Bad{"wall_rolling_friction", "-2", "theta > -1"}, Bad{"cohesion", "-5", "theta >= 0"},
        Bad{"cohesion", "1e400", "theta >= 0"}, Bad{"rolling_model_epsd", "0.5", "theta = 0 or 1"},
        Bad{"rolling_model_epsd", "2", "theta = 0 or 1"},
        Bad{"aspect_scale", "-0.5", "theta > -0.5"},
        Bad{"stiffness_scale", "1.5", "-3 <= theta <= 1"},
        Bad{"stiffness_scale", "-3.01", "-3 <= theta <= 1"},
        Bad{"stiffness_scale", "", "-3 <= theta <= 1"}}) {
    INFO(b.name << "=" << b.value);
    const auto e = error_of([&] { parse_effect_value(b.name, b.value); });
    REQUIRE(e);
    CHECK(e->field() == "--effect " + b.name);
    CHECK(std::string(e->what()).find(b.says) != std::string::npos);
    // A caller of prepare_run gets the same check without the command line.
    char* end = nullptr;
    const double theta = std::strtod(b.value.c_str(), &end);
    if (!b.value.empty() && *end == '\0') {
      const auto p = error_of([&] { prepare_with(inputs(kTiny, kBox), b.name, theta); });
      REQUIRE(p);
      CHECK(p->field() == "--effect " + b.name);
    }
  }
  CHECK_FALSE(error_of([] { parse_effect_value("size_std", "0.3333"); }));
  CHECK(parse_effect_value("stiffness_scale", "-3") == -3);

  auto twice = inputs(kTiny, kBox);
  twice.effects = {{"cohesion", 10}, {"size_std", 0.05}, {"cohesion", 20}};
  const auto e = error_of([&] { prepare_run(twice); });
  REQUIRE(e);
  CHECK(e->field() == "--effect cohesion");
  CHECK(std::string(e->what()).find("more than once") != std::string::npos);
}

TEST_CASE("prepare --effect on the command line: recorded, before --set, listed in the help",
          "[scenario][effects]") {
  const auto d = scratch("effects_cli");
  const auto out = d / "run.json";
  REQUIRE(repose_cli(prepare_args(kTiny, kBox, out,
                                  "--effect cohesion=100 --effect stiffness_scale=-1 "
                                  "--effect rolling_model_epsd=1 --set contact.rolling.damping_ratio=0.5"),
                     d)
              .exit_code == 0);
  const json j = load_json(out);
  CHECK(j["source"]["effects"] ==
        json{{"cohesion", 100.0}, {"stiffness_scale", -1.0}, {"rolling_model_epsd", 1.0}});
  // --set has the last word
  CHECK(j["contact"]["rolling"] == json{{"model", "epsd"}, {"damping_ratio", 0.5}});
  const auto spec = repose::load_run_file(out);
  CHECK(spec.stiffness_scale == Approx(0.001));
  CHECK(spec.materials.interaction(spec.materials.index_of("corn"), spec.materials.index_of("corn"))
            .cohesion_energy_density == 100);

  struct Bad {
    std::string args, says;
  };
  for (const Bad& b :
       {Bad{"--effect size_std=wide", "'--effect size_std'"},
        Bad{"--effect size_std=0.5", "0 <= theta < 1/3"}, Bad{"--effect colour=1", "aspect_scale"},
        Bad{"--effect size_std", "NAME=VALUE"},
        Bad{"--effect cohesion=1 --effect cohesion=2", "more than once"}}) {
    fs::remove(out);
    const auto r = repose_cli(prepare_args(kTiny, kBox, out, b.args), d);
    INFO(b.args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(b.says) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
  const auto help = repose_cli("prepare", d);  // no arguments: the help on stderr
  CHECK(help.exit_code == 2);
  for (const auto& e : repose::scenario::effects())
    CHECK(help.err.find(e.name) != std::string::npos);
}

TEST_CASE("effects: the bounds of theta, in messages, in contains() and in `repose effects`",
          "[scenario][effects]") {
  using repose::scenario::find_effect;
  const auto& size = find_effect("size_std").bounds;
  CHECK(size.contains(0.0));
  CHECK(size.contains(0.3333));
  CHECK_FALSE(size.contains(1.0 / 3));  // exclusive
  CHECK_FALSE(size.contains(-1e-12));
  const auto& aspect = find_effect("aspect_scale").bounds;
  CHECK_FALSE(aspect.contains(-0.5));
  CHECK(aspect.contains(-0.4999));
  CHECK(aspect.contains(10.0));
  const auto& epsd = find_effect("rolling_model_epsd").bounds;
  CHECK(epsd.contains(0.0));
  CHECK(epsd.contains(1.0));
  CHECK_FALSE(epsd.contains(0.5));
  CHECK(find_effect("stiffness_scale").bounds.contains(1.0));
  CHECK_FALSE(find_effect("stiffness_scale").bounds.contains(1.0001));

  const auto d = scratch("effects_list");
  const auto r = repose_cli("effects", d);
  REQUIRE(r.exit_code == 0);
  const json list = json::parse(r.out);
  REQUIRE(list.size() == repose::scenario::effects().size());
  for (const auto& e : list) {
    const auto& b = find_effect(e["name"].get<std::string>()).bounds;
    INFO(e.dump());
    CHECK(e["range"] == find_effect(e["name"].get<std::string>()).range);
    CHECK(e["switch"] == b.switch_only);
    if (e["lower"].is_null()) {
      CHECK(std::isinf(b.lower));
    } else {
      CHECK(e["lower"].get<double>() == b.lower);
      CHECK(b.contains(b.lower) == e["lower_inclusive"].get<bool>());
    }
    if (e["upper"].is_null()) {
      CHECK(std::isinf(b.upper));
    } else {
      CHECK(b.contains(b.upper) == e["upper_inclusive"].get<bool>());
    }
  }
  const json cohesion = *std::find_if(list.begin(), list.end(),
                                      [](const json& e) { return e["name"] == "cohesion"; });
  CHECK(cohesion["lower"] == 0.0);
  CHECK(cohesion["upper"].is_null());
}
