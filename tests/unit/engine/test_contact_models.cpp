// The contact-model registry: what the run file's "contact" block selects, each model's own law,
// and the rolling models against rigid-body theory.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "contact/contact_law.hpp"
#include "contact/rolling_epsd.hpp"
#include "contact/rolling_epsd2.hpp"
#include "repose/error.hpp"
#include "repose/io/run_file.hpp"
#include "repose/solver/solver.hpp"
#include "spec_builder.hpp"
#include "support/cli_workdir.hpp"

using namespace repose;
using nlohmann::json;

namespace {

// A contact rolling about y at a constant relative rate w, the normal along z.
contact::ContactInput rolling_contact(double w, double r_star, double m_star, double dt) {
  contact::ContactInput c{};
  c.normal = Vec3(0, 0, 1);
  c.overlap = 1e-5;
  c.r_star = r_star;
  c.m_star = m_star;
  c.v_rel = Vec3::Zero();
  c.omega_i = Vec3(0, w, 0);
  c.omega_j = Vec3::Zero();
  c.spin_dir_i = c.spin_dir_j = c.arm_i = c.arm_j = Vec3::Zero();
  c.dt = dt;
  return c;
}

json minimal_run() {
  return json::parse(R"({
    "materials": {"corn": {"poisson_ratio": 0.4, "shear_modulus": 1e8, "density": 1200}},
    "interactions": [{"pair": ["corn", "corn"], "restitution": 0.4, "static_friction": 0.3,
                      "rolling_friction": 0.05}],
    "templates": [{"name": "ball", "material": "corn", "spheres": [[0, 0, 0, 0.004]]}],
    "particles": [{"template": "ball", "position": [0, 0, 0.01]}],
    "time": {"step_fraction": 0.2, "stiffness_scale": 1},
    "stop": {"max_time": 0.001}
  })");
}

}  // namespace

TEST_CASE("every kind lists its default first, each name once, with its history slots",
          "[engine][contact]") {
  for (const ContactKind kind : kContactKinds) {
    const auto& models = contact_models(kind);
    REQUIRE(!models.empty());
    CHECK(models.front().is_default);
    std::set<std::string> names;
    for (const auto& m : models) {
      CHECK(names.insert(m.name).second);
      CHECK(m.is_default == (&m == &models.front()));
    }
  }
  const auto& rolling = contact_models(ContactKind::kRolling);
  std::vector<std::string> names;
  for (const auto& m : rolling) names.push_back(m.name);
  CHECK(names == std::vector<std::string>{"constant_torque", "cdt", "epsd", "epsd2"});
  CHECK(rolling[2].history_slots == 1);
  CHECK(rolling[0].history_slots == 0);
  // The history holds the tangential spring and the largest rolling model's spring: no more.
  CHECK(contact::kHistorySlots == 2);
}

TEST_CASE("the run file's contact block selects models by name or with their parameters",
          "[engine][contact][input]") {
  SECTION("left out, every kind takes its default") {
    const auto spec = parse_run(minimal_run(), "run.json");
    CHECK(spec.contact.to_json() == json::parse(R"({"normal": "hertz", "damping": "viscoelastic",
        "tangential": "mindlin", "rolling": "constant_torque", "cohesion": "none"})"));
  }
  SECTION("a name, or an object whose parameters default to the declaration's") {
    json j = minimal_run();
    j["contact"] = {{"rolling", "epsd"}};
    auto spec = parse_run(j, "run.json");
    CHECK(spec.contact[ContactKind::kRolling].model == "epsd");
    CHECK(spec.contact[ContactKind::kRolling].parameter("damping_ratio") == 0.3);
    j["contact"]["rolling"] = {{"model", "epsd"}, {"damping_ratio", 0.55}};
    spec = parse_run(j, "run.json");
    CHECK(spec.contact[ContactKind::kRolling].parameter("damping_ratio") == 0.55);
    CHECK(spec.contact.to_json()["rolling"] == j["contact"]["rolling"]);
  }
  SECTION("the old rolling_model key is refused with the block that replaces it") {
    json j = minimal_run();
    j["rolling_model"] = "cdt";
    try {
      parse_run(j, "run.json");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.field() == "rolling_model");
      CHECK(std::string(e.what()).find("\"contact\": {\"rolling\": \"cdt\"}") != std::string::npos);
    }
  }
  SECTION("an energy density that no selected model reads is refused") {
    json j = minimal_run();
    j["interactions"][0]["cohesion_energy_density"] = 500;
    try {
      parse_run(j, "run.json");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.field() == "interactions[0].cohesion_energy_density");
    }
    j["contact"] = {{"cohesion", "linear"}};
    CHECK(parse_run(j, "run.json").contact[ContactKind::kCohesion].model == "linear");
  }
}

TEST_CASE("epsd2 loads at k_t R*^2 per radian with no dashpot, caps at mu_r R* Fn, unloads "
          "elastically",
          "[engine][contact][rolling]") {
  const double r = 0.004, m = 1e-4, dt = 1e-6, w = 2.0, kt = 3e4, mu_r = 0.05, fn = 1.0;
  const double kr = kt * r * r;
  const double cap = mu_r * r * fn;
  const auto c = rolling_contact(w, r, m, dt);
  Vec3 spring = Vec3::Zero();
  contact::ContactOutput out;
  // Elastic: after n steps the torque is -k_r w dt n exactly, with nothing velocity-dependent.
  const int n_elastic = static_cast<int>(0.5 * cap / (kr * w * dt));
  REQUIRE(n_elastic > 10);
  for (int k = 0; k < n_elastic; ++k) {
    out = {};
    contact::RollingEpsd2::evaluate(c, mu_r, fn, kt, spring, out);
  }
  CHECK(out.torque_i.y() == Approx(-kr * w * dt * n_elastic).epsilon(1e-12));
  CHECK(out.torque_j.y() == Approx(kr * w * dt * n_elastic).epsilon(1e-12));
  CHECK(out.torque_i.x() == 0.0);
  CHECK(out.torque_i.z() == 0.0);
  // Mobilised: held at the cap however long the rolling goes on.
  for (int k = 0; k < 4 * n_elastic; ++k) {
    out = {};
    contact::RollingEpsd2::evaluate(c, mu_r, fn, kt, spring, out);
  }
  CHECK(out.torque_i.norm() == Approx(cap).epsilon(1e-12));
  // Reversed rolling unloads along the elastic line: k_r per radian from the cap.
  const auto back = rolling_contact(-w, r, m, dt);
  const int n_back = 7;
  for (int k = 0; k < n_back; ++k) {
    out = {};
    contact::RollingEpsd2::evaluate(back, mu_r, fn, kt, spring, out);
  }
  CHECK(out.torque_i.y() == Approx(-cap + kr * w * dt * n_back).epsilon(1e-12));
  // The spring turns with the pair: a normal tilted about x keeps the spring's length and takes
  // it into the new tangent plane.
  auto tilted = rolling_contact(0.0, r, m, dt);
  tilted.normal = Vec3(0, std::sin(0.1), std::cos(0.1));
  const double before = spring.norm();
  out = {};
  contact::RollingEpsd2::evaluate(tilted, mu_r, fn, kt, spring, out);
  CHECK(spring.norm() == Approx(before).epsilon(1e-12));
  CHECK(std::abs(spring.dot(tilted.normal)) < 1e-12 * before);
}

TEST_CASE("epsd's damping ratio is its dashpot: 2 eta sqrt(I_r k_r) on the rolling rate",
          "[engine][contact][rolling]") {
  const double r = 0.004, m = 1e-4, dt = 1e-6, w = 2.0, kn = 5e4, mu_r = 0.05, fn = 0.01;
  const double kr = 2.25 * kn * mu_r * mu_r * r * r;
  const double ir = 1.4 * m * r * r;
  for (const double eta : {0.0, 0.3, 0.7}) {
    ContactSelection s = default_selection(ContactKind::kRolling, "epsd");
    s.parameters[0].second = eta;
    const contact::RollingEpsd model(s);
    Vec3 spring = Vec3::Zero();
    contact::ContactOutput out;
    model.evaluate(rolling_contact(w, r, m, dt), mu_r, fn, kn, spring, out);
    INFO("eta " << eta);
    CHECK(out.torque_i.y() == Approx(-kr * w * dt - 2 * eta * std::sqrt(ir * kr) * w));
  }
}

TEST_CASE("epsd2 decelerates a rolling sphere at 5/7 mu_r g and stops it", "[engine][contact]") {
  const double r = 0.005, mu_r = 0.05, v0 = 0.5, g = 9.81;
  const auto spec = test::floor_scene(r, 0.5, 0.5, mu_r, g, "epsd2");
  Solver s(spec);
  s.add_clump({0, Vec3(0, 0, test::resting_height(spec, r, g)), Quat::Identity(), Vec3(v0, 0, 0),
               Vec3(0, v0 / r, 0)});
  const double decel = 5.0 / 7.0 * mu_r * g, t_stop = v0 / decel;
  CHECK(test::x_velocity_slope(s, 0.1 * t_stop, 0.8 * t_stop) == Approx(-decel).epsilon(0.02));
  while (s.time() < 1.5 * t_stop) s.step();
  CHECK(std::abs(s.velocity(0).x()) < 1e-3);
}

TEST_CASE("repose contact-models lists every registered model with its parameters",
          "[engine][contact][cli]") {
  const cli::Workdir w("contact_models");
  const auto text = w.repose("contact-models");
  REQUIRE(text.exit_code == 0);
  const auto listed = w.repose("contact-models --json");
  REQUIRE(listed.exit_code == 0);
  const json j = json::parse(listed.out);
  for (const ContactKind kind : kContactKinds) {
    const auto& models = contact_models(kind);
    REQUIRE(j.at(to_string(kind)).size() == models.size());
    for (size_t k = 0; k < models.size(); ++k) {
      const json& m = j[to_string(kind)][k];
      CHECK(m["name"] == models[k].name);
      CHECK(m["default"] == (k == 0));
      CHECK(m["parameters"].size() == models[k].parameters.size());
      CHECK(text.out.find("  " + models[k].name + " ") != std::string::npos);
    }
  }
  CHECK(j["rolling"][2]["parameters"][0]["name"] == "damping_ratio");
  CHECK(j["rolling"][2]["parameters"][0]["default"] == 0.3);
  CHECK(j["cohesion"][1]["pair_properties"] == json::array({"cohesion_energy_density"}));
}
