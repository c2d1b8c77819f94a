// `repose discrepancy` on small CSVs whose answer is known: the measured means are the
// verification means plus J dp plus one candidate's signature at a chosen strength, so the
// augmented refit must give back exactly that strength and calibration shift.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gsl/gsl_cdf.h>
#include <nlohmann/json.hpp>

#include "support/cli_workdir.hpp"

using nlohmann::json;

namespace {

struct Obs {
  const char* container;
  const char* observable;
  double sim_mean, sim_sd, meas_sd;
  double j_static, j_rolling;  // change per step of 0.05 and 0.01
  double s_cohesion, s_size;   // change per step of 100 J/m^3 and 0.05
  double fd_jitter;            // spread of the paired differences
};

// Box: angle, heap_height, fill_height; cylinder: angle, cone_angle, heap_height.
const std::array<Obs, 6> kObs = {{
    {"acrylic_box", "angle", 22.0, 1.0, 0.9, 1.5, 0.8, 0.3, 0.2, 0.05},
    {"acrylic_box", "heap_height", 0.040, 0.002, 0.001, 0.001, 0.0015, 0.004, 0.0, 0.0002},
    {"acrylic_box", "fill_height", 0.080, 0.001, 0.001, 0.0005, -0.0002, -0.003, 0.001, 0.0001},
    {"aluminium_cylinder", "angle", 26.0, 1.5, 1.4, 2.0, 1.2, -0.4, 0.3, 0.05},
    {"aluminium_cylinder", "cone_angle", 27.0, 0.8, 0.7, 1.8, 1.0, 0.2, 0.25, 0.05},
    {"aluminium_cylinder", "heap_height", 0.030, 0.0015, 0.001, 0.0012, 0.002, 0.003, 0.0, 0.0002},
}};
// kTheta: strong enough that the residual is beyond noise even with the heavy tails of t on
// the ~3 Welch degrees of freedom that 3 replicates a side leave.
constexpr double kStepsStatic = 0.4, kStepsRolling = -0.6, kTheta = 3.0;
const std::array<double, 3> kPattern = {-1.0, 0.0, 1.0};  // sd 1, mean 0

double measured_mean(const Obs& o) {
  return o.sim_mean + kStepsStatic * o.j_static + kStepsRolling * o.j_rolling +
         kTheta * o.s_cohesion;
}

std::string g(double v) {
  return fmt::format("{:.17g}", v);
}

std::string measured_csv() {
  std::string s = "container,observable,replicate,value,unit\n";
  for (const auto& o : kObs) {
    for (int k = 0; k < 3; ++k) {
      s += fmt::format("{},{},{},{},{}\n", o.container, o.observable, k + 1,
                       g(measured_mean(o) + o.meas_sd * kPattern[k]),
                       std::string(o.observable).find("angle") != std::string::npos ? "deg" : "m");
    }
  }
  // Measured but never simulated: must be listed, not dropped silently.
  s += "acrylic_box,discharged_fraction,1,0.5,1\nacrylic_box,discharged_fraction,2,0.6,1\n";
  return s;
}

// One row per container and replicate, each observable's value from `value`.
std::string wide_rows(const std::string& prefix, long seed_offset,
                      const std::function<double(const Obs&, int)>& value) {
  std::string s;
  for (const char* container : {"acrylic_box", "aluminium_cylinder"}) {
    const bool box = std::string(container) == "acrylic_box";
    for (int k = 0; k < 3; ++k) {
      std::string cells[4];  // angle, heap_height, fill_height, cone_angle
      const char* names[4] = {"angle", "heap_height", "fill_height", "cone_angle"};
      for (const auto& o : kObs) {
        if (std::string(o.container) != container) continue;
        for (int c = 0; c < 4; ++c) {
          if (std::string(o.observable) == names[c]) cells[c] = g(value(o, k));
        }
      }
      // The cylinder's fill height is simulated but not measured: ignored by the analysis.
      if (!box) cells[2] = "0.07";
      s += fmt::format("{}{},{},{},{},{},{},{}\n", prefix, container, k + 1,
                       (box ? 11 : 21) + k + seed_offset, cells[0], cells[1], cells[2], cells[3]);
    }
  }
  return s;
}

double sim_value(const Obs& o, int k) {
  return o.sim_mean + o.sim_sd * kPattern[k];
}

std::string verify_csv() {
  return "container,replicate,seed,angle,heap_height,fill_height,cone_angle\n" +
         wide_rows("", 0, sim_value);
}

std::string sens_csv(bool with_base = true, long seed_offset = 0) {
  std::string s =
      "parameter,delta,container,replicate,seed,angle,heap_height,fill_height,"
      "cone_angle\n";
  if (with_base) s += wide_rows("base,0,", 0, sim_value);
  const auto step = [](double Obs::*member) {
    return [member](const Obs& o, int k) {
      return sim_value(o, k) + o.*member + o.fd_jitter * kPattern[2 - k];
    };
  };
  s += wide_rows("static_friction,0.05,", seed_offset, step(&Obs::j_static));
  s += wide_rows("rolling_friction,0.01,", 0, step(&Obs::j_rolling));
  s += wide_rows("cohesion,100,", 0, step(&Obs::s_cohesion));
  s += wide_rows("size_std,0.05,", 0, step(&Obs::s_size));
  return s;
}

// Writes the known measured, verification and sensitivity files into w; returns the command
// that analyses them into d.json.
std::string write_known_case(cli::Workdir& w) {
  w.write("measured.csv", measured_csv());
  w.write("verify.csv", verify_csv());
  w.write("sens.csv", sens_csv());
  return "discrepancy --measured " + w.path("measured.csv") + " --verification " +
         w.path("verify.csv") + " --sensitivity " + w.path("sens.csv") + " --out " +
         w.path("d.json");
}

}  // namespace

TEST_CASE("repose discrepancy names the hidden effect and recovers its strength",
          "[discrepancy][cli]") {
  cli::Workdir w("known");
  const auto run = w.repose(write_known_case(w));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  CHECK(d["schema"] == "repose.discrepancy/2");

  const auto& res = d["residuals"];
  REQUIRE(res.size() == kObs.size());
  double chi2_root = 0;
  for (std::size_t i = 0; i < kObs.size(); ++i) {
    const Obs& o = kObs[i];
    INFO(o.container << " " << o.observable);
    CHECK(res[i]["container"] == o.container);
    CHECK(res[i]["observable"] == o.observable);
    const double r = measured_mean(o) - o.sim_mean;
    const double se = std::sqrt((o.meas_sd * o.meas_sd + o.sim_sd * o.sim_sd) / 3.0);
    CHECK(res[i]["measured"]["n"] == 3);
    CHECK(res[i]["measured"]["sd"].get<double>() == Approx(o.meas_sd).epsilon(1e-9));
    CHECK(res[i]["simulated"]["sd"].get<double>() == Approx(o.sim_sd).epsilon(1e-9));
    CHECK(res[i]["residual"].get<double>() == Approx(r).epsilon(1e-9));
    CHECK(res[i]["se"].get<double>() == Approx(se).epsilon(1e-9));
    // Welch: a = s_m^2 / 3, b = s_s^2 / 3, dof = (a + b)^2 / (a^2 / 2 + b^2 / 2); z is the
    // normal score of t's two-sided p, and it is z that chi^2 adds up.
    const double a = o.meas_sd * o.meas_sd / 3, b = o.sim_sd * o.sim_sd / 3;
    const double dof = (a + b) * (a + b) / (a * a / 2 + b * b / 2);
    const double t = r / se;
    const double z = std::copysign(gsl_cdf_ugaussian_Qinv(gsl_cdf_tdist_Q(std::abs(t), dof)), t);
    CHECK(res[i]["dof"].get<double>() == Approx(dof).epsilon(1e-9));
    CHECK(res[i]["t"].get<double>() == Approx(t).epsilon(1e-9));
    CHECK(res[i]["z"].get<double>() == Approx(z).epsilon(1e-9));
    CHECK(std::abs(z) < std::abs(t));  // heavier tails: a t is less surprising than a z
    CHECK(res[i]["noise_se"].get<double>() == Approx(r / z).epsilon(1e-9));
    chi2_root += z * z;
    // Calibration sensitivities: the mean paired difference and its SE.
    CHECK(d["calibration"][0]["change"][i].get<double>() == Approx(o.j_static).epsilon(1e-9));
    CHECK(d["calibration"][0]["change_se"][i].get<double>() ==
          Approx(o.fd_jitter / std::sqrt(3.0)).epsilon(1e-6));
  }
  CHECK(d["not_simulated"] ==
        json::parse(R"([{"container":"acrylic_box","observable":"discharged_fraction"}])"));
  CHECK(d["chi_square"]["at_root"]["value"].get<double>() == Approx(chi2_root).epsilon(1e-9));
  CHECK(d["chi_square"]["at_root"]["dof"] == 6);
  CHECK(d["chi_square"]["after_refit"]["dof"] == 4);
  const auto& gate = d["chi_square"]["after_refit"];
  const double chi2_refit = gate["value"];
  // The chi^2 tail is kept beside the bootstrap's p, which decides: 3 replicates a side give
  // the statistic heavier tails, so p is far larger than the tail (1e-10) and still < alpha.
  CHECK(gate["p_chi_square"].get<double>() ==
        Approx(gsl_cdf_chisq_Q(chi2_refit, 4)).epsilon(1e-12));
  CHECK(gate["p_method"] == "parametric bootstrap");
  CHECK(gate["null_draws"] == 4000);
  CHECK(d["inputs"]["null_draws"] == 4000);
  const double p_gate = gate["p"];
  CHECK(p_gate < 0.05);  // beyond noise
  CHECK(p_gate > gate["p_chi_square"].get<double>());
  CHECK(p_gate * 4001 == Approx(std::round(p_gate * 4001)).margin(1e-6));  // a count of draws
  CHECK(gate["equivalent_chi_square"].get<double>() ==
        Approx(gsl_cdf_chisq_Qinv(p_gate, 4)).epsilon(1e-9));
  CHECK(run.out.find("from 4000 bootstrap draws") != std::string::npos);

  const auto& cand = d["candidates"];
  REQUIRE(cand.size() == 2);
  CHECK(cand[0]["parameter"] == "cohesion");
  CHECK(cand[0]["identifiable"] == true);
  const auto& aug = cand[0]["augmented"];
  CHECK(aug["parameters"][0]["parameter"] == "static_friction");
  CHECK(aug["parameters"][0]["change"].get<double>() == Approx(kStepsStatic * 0.05).epsilon(1e-8));
  CHECK(aug["parameters"][1]["change"].get<double>() == Approx(kStepsRolling * 0.01).epsilon(1e-8));
  CHECK(aug["parameters"][2]["steps"].get<double>() == Approx(kTheta).epsilon(1e-9));
  CHECK(aug["parameters"][2]["change"].get<double>() == Approx(kTheta * 100).epsilon(1e-9));
  CHECK(aug["chi_square"].get<double>() < 1e-12);
  CHECK(aug["dof"] == 3);
  CHECK(aug["aic"].get<double>() == Approx(6.0).margin(1e-9));
  // The candidate's T is all of the base chi^2, since it explains the residual exactly.
  CHECK(cand[0]["t"].get<double>() ==
        Approx(d["chi_square"]["after_refit"]["value"].get<double>()).epsilon(1e-9));
  // size_std does not move the heights: those components are flagged as unresolved.
  CHECK(cand[1]["unresolved"] ==
        json::parse(R"([{"container":"acrylic_box","observable":"heap_height"},
                        {"container":"aluminium_cylinder","observable":"heap_height"}])"));
  CHECK(cand[0]["unresolved"].empty());

  const auto& dec = d["decision"];
  CHECK(dec["outcome"] == "effect chosen");
  CHECK(dec["chosen"] == "cohesion");
  CHECK(dec["strength"].get<double>() == Approx(kTheta * 100).epsilon(1e-9));
  CHECK(dec["candidate_threshold"].get<double>() == Approx(0.025));
  CHECK(run.out.find("candidate 'cohesion' explains it") != std::string::npos);
  for (const auto& c : d["corrected_residuals"]) {
    CHECK(std::abs(c["z_after"].get<double>()) < 1e-6);
  }
  CHECK(d["error_split"].empty());

  // Without sensitivities nothing is refitted: the test is r^T W r on all 6 observables.
  REQUIRE(w.repose("discrepancy --measured " + w.path("measured.csv") + " --verification " +
                   w.path("verify.csv") + " --out " + w.path("plain.json"))
              .exit_code == 0);
  const json plain = json::parse(w.read("plain.json"));
  CHECK(plain["chi_square"]["after_refit"]["value"].get<double>() ==
        Approx(chi2_root).epsilon(1e-9));
  CHECK(plain["chi_square"]["after_refit"]["dof"] == 6);
  CHECK(plain["chi_square"]["after_refit"]["calibration_parameters"] == 0);
  CHECK(plain["chi_square"]["after_refit"]["p_method"] == "chi-square");
  CHECK(plain["chi_square"]["after_refit"]["p"].get<double>() ==
        Approx(gsl_cdf_chisq_Q(chi2_root, 6)).epsilon(1e-12));
  // --null-draws 0 takes the chi^2 tails with sensitivities too.
  const auto known_case_with = [&](const std::string& extra) {
    return w.repose(write_known_case(w) + " " + extra);
  };
  REQUIRE(known_case_with("--null-draws 0").exit_code == 0);
  const json tails = json::parse(w.read("d.json"));
  CHECK(tails["chi_square"]["after_refit"]["p_method"] == "chi-square");
  CHECK(tails["chi_square"]["after_refit"]["p"].get<double>() ==
        Approx(gsl_cdf_chisq_Q(chi2_refit, 4)).epsilon(1e-12));
  CHECK(tails["candidates"][0]["p"] == tails["candidates"][0]["p_chi_square"]);
  for (const char* bad : {"-1", "2.5", "x"}) {
    const auto refused = known_case_with(std::string("--null-draws ") + bad);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.find("--null-draws") != std::string::npos);
  }
  CHECK(plain["candidates"].empty());
  CHECK(plain["decision"]["outcome"] == "unexplained residual");
  CHECK(plain["decision"]["verdict"].get<std::string>().find("held at the root") !=
        std::string::npos);
}

// Flat surfaces written into w, as --fit options: for --root (a step's start) and the error
// split alone.
std::string flat_fits(cli::Workdir& w) {
  std::string fits;
  for (std::size_t i = 0; i < kObs.size(); ++i) {
    json cov = json::array();
    for (int a = 0; a < 6; ++a) cov.push_back(json::array({0, 0, 0, 0, 0, 0}));
    const std::string name = fmt::format("fit{}.json", i);
    w.write(name, json{{"response", kObs[i].observable},
                       {"surface",
                        {{"coefficients", {kObs[i].sim_mean, 0, 0, 0, 0, 0}}, {"covariance", cov}}}}
                      .dump());
    fits += fmt::format(" --fit {}={}", kObs[i].container, w.path(name));
  }
  return fits;
}

TEST_CASE("repose discrepancy --step-box holds the step's mu_s, mu_r inside the box",
          "[discrepancy][cli]") {
  cli::Workdir w("step_box");
  const std::string cmd = write_known_case(w) + flat_fits(w) + " --root 0.3,0.05";
  // The free step goes to mu_s 0.3 + 0.02, mu_r 0.05 - 0.006.
  REQUIRE(w.repose(cmd + " --step-box 0.1,0.5,0.01,0.09").exit_code == 0);
  const json wide = json::parse(w.read("d.json"));
  const auto& free = wide["candidates"][0]["augmented"];
  const auto& same = wide["candidates"][0]["augmented_in_box"];
  for (int k = 0; k < 3; ++k) {
    CHECK(same["parameters"][k]["change"].get<double>() ==
          Approx(free["parameters"][k]["change"].get<double>()).epsilon(1e-9));
    CHECK(same["parameters"][k]["at_bound"].is_null());
  }
  CHECK(wide["inputs"]["step_box"] == "0.1,0.5,0.01,0.09");

  const auto run = w.repose(cmd + " --step-box 0.1,0.31,0.01,0.09");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  const auto& held = d["candidates"][0]["augmented_in_box"];
  CHECK(held["box"] == json::array({0.1, 0.31, 0.01, 0.09}));
  CHECK(held["parameters"][0]["change"].get<double>() == Approx(0.01).epsilon(1e-12));
  CHECK(held["parameters"][0]["at_bound"] == "upper");
  CHECK(held["parameters"][0]["change_se"].get<double>() == 0.0);
  CHECK(held["parameters"][1]["at_bound"].is_null());
  CHECK(held["parameters"][2]["at_bound"].is_null());
  // The exact fit is out of reach, and mu_r and the strength are refitted with mu_s held.
  CHECK(held["chi_square"].get<double>() > 1e-3);
  CHECK(std::abs(held["parameters"][2]["change"].get<double>() -
                 free["parameters"][2]["change"].get<double>()) > 1.0);
  CHECK(held["parameter_count"] == 2);
  // The decision and the unbounded fit are those without a box.
  CHECK(d["decision"] == wide["decision"]);
  CHECK(d["candidates"][0]["augmented"] == free);
  // A step in the box exactly where there is an augmented fit (identifiable candidates).
  for (const auto& c : d["candidates"])
    CHECK(c.contains("augmented_in_box") == !c["augmented"].is_null());

  for (const char* bad : {"0.1,0.5,0.01", "0.5,0.1,0.01,0.09", "a,b,c,d"}) {
    const auto refused = w.repose(cmd + " --step-box " + bad);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.find("field '--step-box'") != std::string::npos);
  }
  const auto no_root = w.repose(write_known_case(w) + " --step-box 0.1,0.5,0.01,0.09");
  CHECK(no_root.exit_code == 2);
  CHECK(no_root.err.find("field '--step-box'") != std::string::npos);
  CHECK(d["inputs"]["choose"] == "unbounded");
  // --choose in-box: in the wide box cohesion still fits exactly, so the same choice, said to be
  // made in the box.
  const auto box_cmd = cmd + " --step-box 0.1,0.5,0.01,0.09";
  REQUIRE(w.repose(box_cmd + " --choose in-box").exit_code == 0);
  const json in_box = json::parse(w.read("d.json"));
  CHECK(in_box["inputs"]["choose"] == "in-box");
  CHECK(in_box["decision"]["chosen"] == d["decision"]["chosen"]);
  CHECK(in_box["decision"]["verdict"].get<std::string>().find("held in the design box") !=
        std::string::npos);
  for (const std::string bad : {cmd + " --choose in-box", box_cmd + " --choose best"}) {
    const auto refused = w.repose(bad);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.find("field '--choose'") != std::string::npos);
  }
}

// mu_s, mu_r in steps that fit d's residual best, weighted 1 / se^2, with the first candidate's
// strength fixed at `strength_steps` steps of its delta: the answer a fit with theta set must give.
namespace {
std::pair<double, double> calibration_steps_at(const json& d, double strength_steps) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (std::size_t i = 0; i < d["residuals"].size(); ++i) {
    const double wi = 1.0 / std::pow(d["residuals"][i]["se"].get<double>(), 2);
    const double j1 = d["calibration"][0]["change"][i], j2 = d["calibration"][1]["change"][i];
    const double r = d["residuals"][i]["residual"].get<double>() -
                     strength_steps * d["candidates"][0]["change"][i].get<double>();
    a11 += wi * j1 * j1, a12 += wi * j1 * j2, a22 += wi * j2 * j2, b1 += wi * j1 * r,
        b2 += wi * j2 * r;
  }
  const double det = a11 * a22 - a12 * a12;
  return {(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det};
}
}  // namespace

TEST_CASE("repose discrepancy --strength-range holds the step's strength and refits mu_s, mu_r",
          "[discrepancy][cli]") {
  cli::Workdir w("strength_range");
  const std::string cmd =
      write_known_case(w) + flat_fits(w) + " --root 0.3,0.05 --step-box " + "0.1,0.5,0.01,0.09";
  // The exact fit needs cohesion 300 J/m^3 (3 steps of 100): held at 200, mu_s and mu_r must be
  // those that fit best with the strength the model will get, weighted least squares on
  // r - 2 s with weights 1 / se^2, solved here from the file's own residuals and sensitivities.
  const auto run = w.repose(cmd + " --strength-range cohesion=0,200");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  const json& c = d["candidates"][0];
  REQUIRE(c["parameter"] == "cohesion");
  const json& held = c["augmented_in_box"];
  CHECK(held["parameters"][2]["change"].get<double>() == Approx(200.0).epsilon(1e-12));
  CHECK(held["parameters"][2]["at_bound"] == "upper");
  CHECK(held["strength_range"] ==
        json{{"lower", 0.0}, {"upper", 200.0}, {"from", 0.0}, {"switch", false}});
  const auto [steps_static, steps_rolling] = calibration_steps_at(d, 2.0);
  CHECK(held["parameters"][0]["steps"].get<double>() == Approx(steps_static).epsilon(1e-9));
  CHECK(held["parameters"][1]["steps"].get<double>() == Approx(steps_rolling).epsilon(1e-9));
  CHECK(held["parameters"][0]["at_bound"].is_null());
  CHECK(held["parameter_count"] == 2);
  // Not what the unbounded fit gives mu_s, which is left as it was.
  CHECK(std::abs(steps_static - kStepsStatic) > 0.05);
  CHECK(c["augmented"]["parameters"][2]["change"].get<double>() == Approx(300.0).epsilon(1e-9));

  // From runs made at cohesion 150, the same range leaves a step of 50.
  REQUIRE(w.repose(cmd + " --strength-range cohesion=0,200 --strength cohesion=150").exit_code ==
          0);
  const json from = json::parse(w.read("d.json"));
  const json& step = from["candidates"][0]["augmented_in_box"];
  CHECK(step["parameters"][2]["change"].get<double>() == Approx(50.0).epsilon(1e-12));
  CHECK(step["parameters"][2]["at_bound"] == "upper");
  CHECK(step["strength_range"]["from"] == 150.0);
  // A range the fit does not reach changes nothing; an open side is unbounded.
  REQUIRE(w.repose(cmd + " --strength-range cohesion=,1000").exit_code == 0);
  const json open = json::parse(w.read("d.json"));
  const json& free = open["candidates"][0]["augmented_in_box"];
  CHECK(free["parameters"][2]["change"].get<double>() == Approx(300.0).epsilon(1e-9));
  CHECK(free["parameters"][2]["at_bound"].is_null());
  CHECK(free["strength_range"]["lower"].is_null());
  CHECK(open["inputs"]["strength_ranges"] == json::array({"cohesion=,1000"}));

  for (const auto& [bad, field] : std::vector<std::pair<std::string, std::string>>{
           {" --strength-range cohesion=200,0", "--strength-range"},
           {" --strength-range cohesion=0", "--strength-range"},
           {" --strength-range nonsense=0,1", "--strength-range"},
           {" --strength-range cohesion=0,1 --strength-range cohesion=0,2", "--strength-range"},
           {" --strength cohesion=10", "--strength"},
           {" --strength-range cohesion=0,200 --strength cohesion=300", "--strength"}}) {
    const auto refused = w.repose(cmd + bad);
    INFO(bad);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.find("field '" + field + "'") != std::string::npos);
  }
  const auto no_box = w.repose(write_known_case(w) + " --strength-range cohesion=0,200");
  CHECK(no_box.exit_code == 2);
  CHECK(no_box.err.find("field '--strength-range'") != std::string::npos);
}

TEST_CASE("repose discrepancy --switch sets the effect on and refits mu_s, mu_r for it",
          "[discrepancy][cli]") {
  cli::Workdir w("switch");
  // A box so wide that mu_s, mu_r meet no bound: the answer is then a plain least squares.
  const std::string cmd =
      write_known_case(w) + flat_fits(w) + " --root 0.3,0.05 --step-box " + "-5,5,-5,5";
  // Cohesion read as a switch, off at 0 and on at 1000 J/m^3 (10 steps): the exact fit wants
  // 300, a fraction 0.3 of the way, which a fit of theta in [0, 1000] would find and rounding
  // would turn off. Set on, the strength is 1000 and mu_s, mu_r are those that fit best with it.
  const auto run = w.repose(cmd + " --strength-range cohesion=0,1000 --switch cohesion");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  const json& on = d["candidates"][0]["augmented_in_box"];
  CHECK(on["parameters"][2]["change"].get<double>() == Approx(1000.0).epsilon(1e-12));
  CHECK(on["parameters"][2]["at_bound"].is_null());
  CHECK(on["strength_range"] ==
        json{{"lower", 0.0}, {"upper", 1000.0}, {"from", 0.0}, {"switch", true}});
  CHECK(on["parameter_count"] == 2);
  CHECK(on["parameters"][0]["at_bound"].is_null());
  CHECK(on["parameters"][1]["at_bound"].is_null());
  const auto [steps_static, steps_rolling] = calibration_steps_at(d, 10.0);
  CHECK(on["parameters"][0]["steps"].get<double>() == Approx(steps_static).epsilon(1e-9));
  CHECK(on["parameters"][1]["steps"].get<double>() == Approx(steps_rolling).epsilon(1e-9));
  CHECK(d["inputs"]["switches"] == json::array({"cohesion"}));
  // The unbounded fit still reports the fraction it would take.
  CHECK(d["candidates"][0]["augmented"]["parameters"][2]["change"].get<double>() ==
        Approx(300.0).epsilon(1e-9));

  // From runs made with the switch on (a later round), it stays on: no change of strength, and
  // mu_s, mu_r refitted on the residual as it is.
  REQUIRE(w.repose(cmd + " --strength-range cohesion=0,1000 --strength cohesion=1000 "
                         "--switch cohesion")
              .exit_code == 0);
  const json later = json::parse(w.read("d.json"));
  const json& stays = later["candidates"][0]["augmented_in_box"];
  CHECK(stays["parameters"][2]["change"].get<double>() == Approx(0.0).margin(1e-12));
  const auto [static_as_is, rolling_as_is] = calibration_steps_at(later, 0.0);
  CHECK(stays["parameters"][0]["steps"].get<double>() == Approx(static_as_is).epsilon(1e-9));
  CHECK(stays["parameters"][1]["steps"].get<double>() == Approx(rolling_as_is).epsilon(1e-9));

  for (const auto& bad : std::vector<std::string>{
           " --switch cohesion", " --strength-range cohesion=0, --switch cohesion",
           " --strength-range cohesion=0,1000 --strength cohesion=300 --switch cohesion",
           " --strength-range cohesion=0,1000 --switch cohesion --switch cohesion"}) {
    const auto refused = w.repose(cmd + bad);
    INFO(bad);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.find("field '--switch'") != std::string::npos);
  }
  const auto no_box = w.repose(write_known_case(w) + " --switch cohesion");
  CHECK(no_box.exit_code == 2);
  CHECK(no_box.err.find("field '--strength-range'") != std::string::npos);
}

// The sensitivity table with the `observable` cell (column `column`) of `parameter`'s rows for
// `container` and the given replicates left blank, as a probe measured with --partial leaves it.
std::string blank_cells(const std::string& table, const std::string& parameter,
                        const std::string& container, std::vector<int> replicates, int column) {
  std::string out, line;
  std::istringstream in(table);
  while (std::getline(in, line)) {
    std::vector<std::string> cells(1);  // split by hand: getline drops a trailing blank cell
    for (const char ch : line) {
      if (ch == ',')
        cells.emplace_back();
      else
        cells.back().push_back(ch);
    }
    if (cells.size() > 3 && cells[0] == parameter && cells[2] == container) {
      for (const int k : replicates)
        if (cells[3] == std::to_string(k)) cells[static_cast<std::size_t>(column)] = "";
    }
    for (std::size_t c = 0; c < cells.size(); ++c) out += (c ? "," : "") + cells[c];
    out += "\n";
  }
  return out;
}

TEST_CASE(
    "repose discrepancy: a candidate whose probes left an observable unmeasured is "
    "reported, not scored, and a calibration parameter's is an error",
    "[discrepancy][cli]") {
  cli::Workdir w("unmeasured");
  const auto command = write_known_case(w);
  // Column 5 is the angle: two of size_std's three cylinder probes could not measure it.
  w.write("sens.csv", blank_cells(sens_csv(), "size_std", "aluminium_cylinder", {1, 2}, 5));
  const auto run = w.repose(command);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  REQUIRE(d["candidates"].size() == 1);
  CHECK(d["candidates"][0]["parameter"] == "cohesion");
  REQUIRE(d["unmeasured_candidates"].size() == 1);
  const auto& u = d["unmeasured_candidates"][0];
  CHECK(u["parameter"] == "size_std");
  CHECK(u["delta"].get<double>() == Approx(0.05));
  CHECK(u["pairs"] == json::parse("[3, 3, 3, 1, 3, 3]"));  // the cylinder's angle is 4th
  const std::string reason = u["reason"];
  CHECK(reason.find("sens.csv") != std::string::npos);
  CHECK(reason.find("field 'angle'") != std::string::npos);
  CHECK(reason.find("1 common-seed pair(s)") != std::string::npos);
  CHECK(run.out.find("candidate 'size_std' not scored") != std::string::npos);
  // The decision is the one candidate's: the same effect and strength, tested against alpha / 1.
  CHECK(d["decision"]["chosen"] == "cohesion");
  CHECK(d["decision"]["strength"].get<double>() == Approx(kTheta * 100).epsilon(1e-9));
  CHECK(d["decision"]["candidate_threshold"].get<double>() == Approx(0.05));
  // One blank of three leaves two pairs: still measured.
  w.write("sens.csv", blank_cells(sens_csv(), "size_std", "aluminium_cylinder", {2}, 5));
  REQUIRE(w.repose(command).exit_code == 0);
  const json two = json::parse(w.read("d.json"));
  CHECK(two["candidates"].size() == 2);
  CHECK(two["unmeasured_candidates"].empty());
  CHECK(two["candidates"][1]["pairs"][3] == 2);

  // Without mu_s's sensitivity there is nothing to refit: an error naming file and field.
  w.write("sens.csv",
          blank_cells(sens_csv(), "static_friction", "acrylic_box", {1, 3}, 6));  // heap_height
  const auto refused = w.repose(command);
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("sens.csv") != std::string::npos);
  CHECK(refused.err.find("field 'heap_height'") != std::string::npos);
  CHECK(refused.err.find("'static_friction'") != std::string::npos);
}

TEST_CASE("repose discrepancy rejects bad input naming the file and the field",
          "[discrepancy][cli]") {
  cli::Workdir w("bad");
  w.write("measured.csv", measured_csv());
  w.write("verify.csv", verify_csv());
  const auto discrepancy = [&](const std::string& verify, const std::string& sens) {
    return w.repose("discrepancy --measured " + w.path("measured.csv") + " --verification " +
                    w.path(verify) + (sens.empty() ? "" : " --sensitivity " + w.path(sens)) +
                    " --out " + w.path("d.json"));
  };
  SECTION("missing column") {
    w.write("noseed.csv", "container,replicate,angle\nacrylic_box,1,22\n");
    const auto run = discrepancy("noseed.csv", "");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(w.path("noseed.csv")) != std::string::npos);
    CHECK(run.err.find("field 'seed'") != std::string::npos);
  }
  SECTION("a parameter without base rows") {
    w.write("sens.csv", sens_csv(false));
    const auto run = discrepancy("verify.csv", "sens.csv");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(w.path("sens.csv")) != std::string::npos);
    CHECK(run.err.find("field 'parameter'") != std::string::npos);
    CHECK(run.err.find("no 'base' rows") != std::string::npos);
  }
  SECTION("seeds differ between base and perturbed rows") {
    w.write("sens.csv", sens_csv(true, 100));
    const auto run = discrepancy("verify.csv", "sens.csv");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(w.path("sens.csv")) != std::string::npos);
    CHECK(run.err.find("field 'seed'") != std::string::npos);
    CHECK(run.err.find("has seed 111, its base row") != std::string::npos);
  }
  SECTION("a calibration parameter without rows") {
    std::string s = sens_csv();
    std::string kept;
    std::size_t pos = 0;
    while (pos < s.size()) {
      const auto end = s.find('\n', pos);
      const std::string line = s.substr(pos, end - pos + 1);
      if (line.rfind("rolling_friction", 0) != 0) kept += line;
      pos = end + 1;
    }
    w.write("sens.csv", kept);
    const auto run = discrepancy("verify.csv", "sens.csv");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("calibration parameter 'rolling_friction'") != std::string::npos);
  }
  SECTION("one simulated replicate leaves the variance unknown") {
    w.write("one.csv",
            "container,replicate,seed,angle\nacrylic_box,1,11,22\nacrylic_box,2,12,23\n"
            "aluminium_cylinder,1,21,26\n");
    const auto run = discrepancy("one.csv", "");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("field 'angle'") != std::string::npos);
    CHECK(run.err.find("only one simulated replicate for container 'aluminium_cylinder'") !=
          std::string::npos);
  }
  SECTION("unknown option") {
    const auto run = w.repose(
        "discrepancy --measured m.csv --verification v.csv --out o.json "
        "--alhpa 0.1");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("--alhpa") != std::string::npos);
  }
}

TEST_CASE("repose discrepancy --calibrated: two angles solved for are untestable, not unexplained",
          "[discrepancy][cli]") {
  cli::Workdir w("calibrated");
  // Only the two calibrated angles, measured 3 sd away from the simulation: beyond noise if the
  // calibration is ignored, untestable once it is counted.
  std::string measured = "container,observable,replicate,value,unit\n";
  std::string verify = "container,replicate,seed,angle\n";
  for (const char* c : {"acrylic_box", "aluminium_cylinder"}) {
    for (int k = 0; k < 3; ++k) {
      measured += fmt::format("{},angle,{},{},deg\n", c, k + 1, 30.0 + kPattern[k]);
      verify += fmt::format("{},{},{},{}\n", c, k + 1, 10 + k, 27.0 + kPattern[k]);
    }
  }
  w.write("measured.csv", measured);
  w.write("verify.csv", verify);
  const auto base = "discrepancy --measured " + w.path("measured.csv") + " --verification " +
                    w.path("verify.csv") + " --out " + w.path("d.json");
  SECTION("without it: the residual is tested on 2 dof and is beyond noise") {
    REQUIRE(w.repose(base).exit_code == 0);
    const json d = json::parse(w.read("d.json"));
    CHECK(d["chi_square"]["after_refit"]["dof"] == 2);
    CHECK(d["decision"]["outcome"] == "unexplained residual");
  }
  SECTION("with --calibrated 2: no degrees of freedom are left") {
    const auto run = w.repose(base + " --calibrated 2");
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    const json d = json::parse(w.read("d.json"));
    CHECK(d["chi_square"]["after_refit"]["dof"] == 0);
    CHECK(d["chi_square"]["after_refit"]["p"].is_null());
    CHECK(d["chi_square"]["after_refit"]["calibration_parameters"] == 2);
    CHECK(d["inputs"]["calibrated"] == 2);
    CHECK(d["decision"]["outcome"] == "untestable");
    // The residual at the root is still reported: 3 deg with se sqrt(1/3 + 1/3).
    CHECK(d["residuals"][0]["residual"].get<double>() == Approx(3.0));
  }
  SECTION("with --sensitivity it is refused: the rows say what was calibrated") {
    w.write("sens.csv", "parameter,delta,container,replicate,seed,angle\n");
    const auto run = w.repose(base + " --calibrated 2 --sensitivity " + w.path("sens.csv"));
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("--calibrated") != std::string::npos);
  }
}

TEST_CASE("repose discrepancy --fitted: runs at a point fitted to these data lose its dof",
          "[discrepancy][cli]") {
  // A recalibration round's runs are made at mu_s, mu_r, theta fitted to the same measured
  // data, so their chi^2 as it stands is on n - 3 dof: the same value, a smaller p.
  cli::Workdir w("fitted");
  const auto base = write_known_case(w);
  REQUIRE(w.repose(base).exit_code == 0);
  const json plain = json::parse(w.read("d.json"));
  const auto run = w.repose(base + " --fitted 3");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  const double chi2 = d["chi_square"]["at_root"]["value"];
  CHECK(chi2 == Approx(plain["chi_square"]["at_root"]["value"].get<double>()).epsilon(1e-12));
  CHECK(plain["chi_square"]["at_root"]["dof"] == 6);
  CHECK(d["chi_square"]["at_root"]["dof"] == 3);
  CHECK(d["inputs"]["fitted"] == 3);
  CHECK(plain["inputs"]["fitted"] == 0);
  CHECK(d["chi_square"]["at_root"]["p"].get<double>() ==
        Approx(gsl_cdf_chisq_Q(chi2, 3)).epsilon(1e-12));
  CHECK(d["chi_square"]["at_root"]["p"].get<double>() <
        plain["chi_square"]["at_root"]["p"].get<double>());
  // The refit and the decision do not change: they already count their own parameters.
  CHECK(d["chi_square"]["after_refit"] == plain["chi_square"]["after_refit"]);
  CHECK(d["decision"] == plain["decision"]);
  SECTION("more fitted parameters than observables is refused") {
    const auto bad = w.repose(base + " --fitted 7");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("--fitted") != std::string::npos);
  }
  SECTION("as many fitted parameters as observables leave nothing to test as it stands") {
    // Two calibrated angles with mu_r held at its bound: a round's mu_s and theta are fitted to
    // both, so its runs' chi^2 has no degree of freedom and no p (the rounds then cannot stop
    // on noise, only run their course).
    REQUIRE(w.repose(base + " --fitted 6").exit_code == 0);
    const json all = json::parse(w.read("d.json"));
    CHECK(all["chi_square"]["at_root"]["dof"] == 0);
    CHECK(all["chi_square"]["at_root"]["p"].is_null());
  }
  SECTION("a count beyond an int is refused, not wrapped") {
    for (const char* big : {"4294967297", "1e300"}) {
      INFO(big);
      const auto bad = w.repose(base + " --fitted " + big);
      CHECK(bad.exit_code == 2);
      CHECK(bad.err.find("--fitted") != std::string::npos);
    }
  }
  SECTION("a fraction is refused") {
    const auto bad = w.repose(base + " --fitted 1.5");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("--fitted") != std::string::npos);
  }
}

TEST_CASE("repose discrepancy --hold: a parameter at its bound is not refitted",
          "[discrepancy][cli]") {
  // The bounded calibration held mu_r at a bound of the admissible region: the gate refits mu_s
  // alone, so the residual keeps one more degree of freedom, and every augmented fit has one
  // column fewer.
  cli::Workdir w("hold");
  const auto base = write_known_case(w) + " --null-draws 0";
  REQUIRE(w.repose(base).exit_code == 0);
  const json both = json::parse(w.read("d.json"));
  const auto run = w.repose(base + " --hold rolling_friction");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json held = json::parse(w.read("d.json"));
  CHECK(both["chi_square"]["after_refit"]["dof"] == 4);
  CHECK(held["chi_square"]["after_refit"]["dof"] == 5);
  CHECK(held["chi_square"]["after_refit"]["calibration_parameters"] == 1);
  // One column fewer can only fit worse.
  CHECK(held["chi_square"]["after_refit"]["value"].get<double>() >
        both["chi_square"]["after_refit"]["value"].get<double>());
  CHECK(held["calibration"][1]["held"] == true);
  CHECK(held["calibration"][0]["held"] == false);
  REQUIRE(held["base_refit"]["parameters"].size() == 1);
  CHECK(held["base_refit"]["parameters"][0]["parameter"] == "static_friction");
  for (const auto& c : held["candidates"]) {
    if (c["augmented"].is_null()) continue;
    REQUIRE(c["augmented"]["parameters"].size() == 2);
    CHECK(c["augmented"]["parameters"][0]["parameter"] == "static_friction");
    CHECK(c["augmented"]["dof"] == 4);
  }
  CHECK(held["inputs"]["held"] == json::array({"rolling_friction"}));
  SECTION("both held, an unknown name, or no sensitivities are refused") {
    for (const std::string extra :
         {" --hold rolling_friction --hold static_friction", " --hold size_std"}) {
      const auto bad = w.repose(base + extra);
      CHECK(bad.exit_code == 2);
      CHECK(bad.err.find("--hold") != std::string::npos);
    }
    const auto bare = w.repose("discrepancy --measured " + w.path("measured.csv") +
                               " --verification " + w.path("verify.csv") + " --out " +
                               w.path("x.json") + " --hold rolling_friction");
    CHECK(bare.exit_code == 2);
    CHECK(bare.err.find("--hold") != std::string::npos);
  }
}
