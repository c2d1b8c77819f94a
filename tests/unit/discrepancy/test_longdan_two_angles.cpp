// Longdan No. 5 as the paper measured it: two angles, two calibration parameters. Nothing is
// left to test the residual with, and no candidate can be told from the calibration; the
// report must say so, with the numbers, rather than pick something.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <fmt/core.h>
#include <gsl/gsl_cdf.h>
#include <nlohmann/json.hpp>

#include "repose/analysis/csv_table.hpp"
#include "repose/analysis/quadratic_surface.hpp"
#include "support/cli_workdir.hpp"

using nlohmann::json;

namespace {

const double kBoxRuns[5] = {22.1, 23.0, 21.8, 22.9, 22.4};
const double kCylRuns[5] = {26.0, 27.3, 25.5, 26.8, 26.9};
const double kEq6[6] = {11.03, 76.63, 78.67, 299.38, -87.17, -601.04};
const double kEq7[6] = {13.55, 85.85, 88.81, -46.64, -96.32, -79.95};
const double kRoot[2] = {0.106, 0.064};

std::string fit_json(const double* b, double variance_scale) {
  json cov = json::array();
  for (int i = 0; i < 6; ++i) {
    json row = json::array();
    for (int j = 0; j < 6; ++j) row.push_back(i == j ? variance_scale * (i + 1) : 0.0);
    cov.push_back(row);
  }
  return json{
      {"response", "angle"},
      {"surface", {{"coefficients", {b[0], b[1], b[2], b[3], b[4], b[5]}}, {"covariance", cov}}}}
      .dump();
}

// Rows shifted by a constant plus jitter * (-2, -1, 0, 1, 2): the paired differences then have
// sd 1.58 jitter and SE 0.71 jitter.
std::string runs(const std::string& prefix, double box_shift, double cyl_shift,
                 double jitter = 0.0) {
  std::string s;
  for (int k = 0; k < 5; ++k) {
    s += fmt::format("{}acrylic_box,{},{},{},\n", prefix, k + 1, 100 + k,
                     kBoxRuns[k] + box_shift + jitter * (k - 2));
  }
  for (int k = 0; k < 5; ++k) {
    const double v = kCylRuns[k] + cyl_shift - jitter * (k - 2);
    s += fmt::format("{}aluminium_cylinder,{},{},{},{}\n", prefix, k + 1, 200 + k, v, v - 0.3);
  }
  return s;
}

double mean(const double* v) {
  return (v[0] + v[1] + v[2] + v[3] + v[4]) / 5.0;
}
double variance(const double* v) {
  const double m = mean(v);
  double ss = 0;
  for (int i = 0; i < 5; ++i) ss += (v[i] - m) * (v[i] - m);
  return ss / 4.0;
}

}  // namespace

TEST_CASE("two angles and two calibration parameters: untestable, nothing identifiable",
          "[discrepancy][cli]") {
  cli::Workdir w("longdan");
  const std::string measured =
      std::string(REPOSE_SOURCE_DIR) + "/data/varieties/longdan5/measured.csv";
  // A cone angle is simulated too, but Longdan No. 5 has no measured one: it is not used.
  w.write("verify.csv", "container,replicate,seed,angle,cone_angle\n" + runs("", 0, 0));
  w.write("sens.csv", "parameter,delta,container,replicate,seed,angle,cone_angle\n" +
                          runs("base,0,", 0, 0) + runs("static_friction,0.05,", 1.6, 2.1, 0.05) +
                          runs("rolling_friction,0.01,", 0.9, 1.3, 0.05) +
                          runs("cohesion,100,", 0.7, -0.2, 0.05) +
                          runs("size_std,0.05,", -0.3, 0.4, 0.05) +
                          runs("stiffness_scale,10,", 0.1, 0.1, 0.5));
  w.write("box.json", fit_json(kEq6, 0.01));
  w.write("cyl.json", fit_json(kEq7, 0.02));
  const auto run =
      w.repose("discrepancy --measured '" + measured + "' --verification " + w.path("verify.csv") +
               " --sensitivity " + w.path("sens.csv") + " --fit acrylic_box=" + w.path("box.json") +
               " --fit aluminium_cylinder=" + w.path("cyl.json") + " --root 0.106,0.064 --out " +
               w.path("d.json"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));

  // Residuals against Table 2 (22.732 deg, s 0.93; 26.556 deg, s 1.47; five each).
  const auto table = repose::analysis::CsvTable::read(measured);
  double meas[2][5];
  int count[2] = {0, 0};
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    const int c = table.text(r, "container") == "acrylic_box" ? 0 : 1;
    meas[c][count[c]++] = table.number(r, "value");
  }
  REQUIRE(count[0] == 5);
  REQUIRE(count[1] == 5);
  const double* sims[2] = {kBoxRuns, kCylRuns};
  REQUIRE(d["residuals"].size() == 2);
  double chi2 = 0;
  for (int c = 0; c < 2; ++c) {
    const double r = mean(meas[c]) - mean(sims[c]);
    const double se = std::sqrt(variance(meas[c]) / 5 + variance(sims[c]) / 5);
    CHECK(d["residuals"][c]["residual"].get<double>() == Approx(r).epsilon(1e-12));
    CHECK(d["residuals"][c]["se"].get<double>() == Approx(se).epsilon(1e-12));
    // chi^2 adds the normal scores of Welch's t (dof from both sides' 5 replicates).
    const double a = variance(meas[c]) / 5, b = variance(sims[c]) / 5;
    const double dof = (a + b) * (a + b) / (a * a / 4 + b * b / 4);
    const double t = r / se;
    const double z = std::copysign(gsl_cdf_ugaussian_Qinv(gsl_cdf_tdist_Q(std::abs(t), dof)), t);
    CHECK(d["residuals"][c]["z"].get<double>() == Approx(z).epsilon(1e-9));
    chi2 += z * z;
  }
  CHECK(d["residuals"][0]["residual"].get<double>() == Approx(22.732 - 22.44).epsilon(1e-12));
  CHECK(d["chi_square"]["at_root"]["value"].get<double>() == Approx(chi2).epsilon(1e-12));
  CHECK(d["chi_square"]["at_root"]["dof"] == 2);
  CHECK(d["chi_square"]["after_refit"]["dof"] == 0);
  CHECK(d["chi_square"]["after_refit"]["p"].is_null());
  CHECK(d["chi_square"]["after_refit"]["value"].get<double>() < 1e-20);

  REQUIRE(d["candidates"].size() == 3);
  for (const auto& c : d["candidates"]) {
    INFO(c["parameter"]);
    CHECK(c["identifiable"] == false);
    CHECK(c["unabsorbed_norm"].get<double>() < 1e-12);
    CHECK(c["cosine_with_calibration"].get<double>() == Approx(1.0).epsilon(1e-12));
    CHECK(c["t"].is_null());
    CHECK(c["augmented"].is_null());
  }
  CHECK(d["candidates"][0]["any_resolved"] == true);
  // The stiffness scale moves both angles by 0.1 deg, SE 0.35: unresolved on both.
  CHECK(d["candidates"][2]["parameter"] == "stiffness_scale");
  CHECK(d["candidates"][2]["any_resolved"] == false);
  CHECK(d["candidates"][2]["unresolved"].size() == 2);
  CHECK(d["candidates"][2]["change_se"][0].get<double>() ==
        Approx(0.5 * std::sqrt(2.5 / 5)).epsilon(1e-9));
  const auto& dec = d["decision"];
  CHECK(dec["outcome"] == "untestable");
  CHECK(dec["chosen"].is_null());
  const std::string verdict = dec["verdict"];
  CHECK(verdict.find("2 observables and 2 calibration parameters leave 0 degrees of freedom") !=
        std::string::npos);
  CHECK(verdict.find("cannot be tested beyond noise") != std::string::npos);
  CHECK(verdict.find("every candidate is not identifiable") != std::string::npos);
  CHECK(verdict.find(fmt::format("chi2 = {:.3g} on 2 observables", chi2)) != std::string::npos);

  // Error split at the root: surrogate error and the rest add up to the residual.
  REQUIRE(d["error_split"].size() == 2);
  const double* eqs[2] = {kEq6, kEq7};
  const double scale[2] = {0.01, 0.02};
  for (int c = 0; c < 2; ++c) {
    const auto& s = d["error_split"][c];
    repose::analysis::QuadraticSurface f;
    for (int i = 0; i < 6; ++i) f.coefficients[i] = eqs[c][i];
    const auto phi = repose::analysis::quadratic_basis(kRoot[0], kRoot[1]);
    double pred_var = 0;
    for (int i = 0; i < 6; ++i) pred_var += scale[c] * (i + 1) * phi[i] * phi[i];
    const double at_root = f.value(kRoot[0], kRoot[1]);
    CHECK(s["surface_at_root"].get<double>() == Approx(at_root).epsilon(1e-12));
    CHECK(s["prediction_se"].get<double>() == Approx(std::sqrt(pred_var)).epsilon(1e-12));
    CHECK(s["surrogate_error"].get<double>() == Approx(at_root - mean(sims[c])).epsilon(1e-12));
    CHECK(s["rest"].get<double>() == Approx(mean(meas[c]) - at_root).epsilon(1e-12));
    CHECK(s["surrogate_error"].get<double>() + s["rest"].get<double>() ==
          Approx(s["residual"].get<double>()).epsilon(1e-12));
    const double sim_se = std::sqrt(variance(sims[c]) / 5);
    CHECK(s["surrogate_error_se"].get<double>() ==
          Approx(std::sqrt(pred_var + sim_se * sim_se)).epsilon(1e-12));
  }
}
