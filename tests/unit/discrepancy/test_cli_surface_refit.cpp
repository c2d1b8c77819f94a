// `repose discrepancy --base-refit surfaces` on data made from known quadratic surfaces: the
// measured means are the surfaces at a truth far from the root, the verification runs the
// surfaces at the root. The linear step about the root leaves a residual beyond noise (the
// curvature); the refit on the surfaces lands on the truth and finds it within noise, with
// the calibration change counted from the root.
#include <catch2/catch.hpp>

#include <array>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "support/cli_workdir.hpp"

using nlohmann::json;

namespace {

struct Obs {
  const char* container;
  const char* observable;
  std::array<double, 6> b;  // 1, x1, x2, x1 x2, x1^2, x2^2
  double sd;                // of the runs and of the measurements alike
};

const std::array<Obs, 4> kObs = {{
    {"acrylic_box", "angle", {10.0, 60.0, 150.0, 200.0, -60.0, -500.0}, 0.005},
    {"acrylic_box", "heap_height", {0.05, 0.04, 0.15, 0.1, -0.03, -0.6}, 0.00001},
    {"aluminium_cylinder", "angle", {12.0, 70.0, 120.0, -80.0, -70.0, -300.0}, 0.005},
    {"aluminium_cylinder", "heap_height", {0.08, -0.03, 0.1, 0.2, 0.02, -0.4}, 0.00001},
}};
constexpr double kRoot[2] = {0.22, 0.075}, kTruth[2] = {0.38, 0.035};
// Eight replicates a side (sd 1, mean 0): enough Welch dof that z is close to t.
constexpr int kReplicates = 8;
constexpr double kPattern[kReplicates] = {-1.5, -1.0, -0.5, 0.0, 0.0, 0.5, 1.0, 1.5};

double value(const Obs& o, const double* x) {
  return o.b[0] + o.b[1] * x[0] + o.b[2] * x[1] + o.b[3] * x[0] * x[1] + o.b[4] * x[0] * x[0] +
         o.b[5] * x[1] * x[1];
}

std::string g(double v) {
  return fmt::format("{:.17g}", v);
}

std::string fit_json(const Obs& o) {
  json cov = json::array();
  for (int i = 0; i < 6; ++i) {
    json row = json::array();
    for (int j = 0; j < 6; ++j) row.push_back(i == j ? 1e-6 : 0.0);
    cov.push_back(row);
  }
  return json{{"response", o.observable}, {"surface", {{"coefficients", o.b}, {"covariance", cov}}}}
      .dump();
}

// Writes the files; returns the command less --base-refit and --box.
std::string write_case(cli::Workdir& w) {
  std::string measured = "container,observable,replicate,value,unit\n";
  for (const auto& o : kObs)
    for (int k = 0; k < kReplicates; ++k)
      measured += fmt::format("{},{},{},{},{}\n", o.container, o.observable, k + 1,
                              g(value(o, kTruth) + o.sd * kPattern[k]),
                              std::string(o.observable) == "angle" ? "deg" : "m");
  w.write("measured.csv", measured);
  std::string verify = "container,replicate,seed,angle,heap_height\n";
  for (int c = 0; c < 2; ++c)
    for (int k = 0; k < kReplicates; ++k)
      verify += fmt::format("{},{},{},{},{}\n", kObs[2 * c].container, k + 1, 10 * c + k,
                            g(value(kObs[2 * c], kRoot) + kObs[2 * c].sd * kPattern[k]),
                            g(value(kObs[2 * c + 1], kRoot) + kObs[2 * c + 1].sd * kPattern[k]));
  w.write("verify.csv", verify);
  std::string cmd = "discrepancy --measured " + w.path("measured.csv") + " --verification " +
                    w.path("verify.csv") + " --root " + g(kRoot[0]) + "," + g(kRoot[1]) +
                    " --fit-sensitivity 0.15,0.03 --out " + w.path("d.json");
  for (std::size_t i = 0; i < kObs.size(); ++i) {
    const std::string name = fmt::format("fit{}.json", i);
    w.write(name, fit_json(kObs[i]));
    cmd += fmt::format(" --fit {}={}", kObs[i].container, w.path(name));
  }
  return cmd;
}

}  // namespace

TEST_CASE("repose discrepancy --base-refit surfaces follows the surfaces' curvature",
          "[discrepancy][cli]") {
  cli::Workdir w("surface_refit");
  const std::string cmd = write_case(w);

  const auto linear = w.repose(cmd);
  REQUIRE(linear.exit_code == 0);
  const json l = json::parse(w.read("d.json"));
  CHECK(l["base_refit"]["method"] == "linear");
  CHECK(l["chi_square"]["after_refit"]["p"].get<double>() < 0.05);

  const auto run = w.repose(cmd + " --base-refit surfaces --box 0.1,0.5,0.01,0.09");
  REQUIRE(run.exit_code == 0);
  const json d = json::parse(w.read("d.json"));
  CHECK(d["base_refit"]["method"] == "surfaces");
  CHECK(d["base_refit"]["point"][0].get<double>() == Approx(kTruth[0]).margin(1e-6));
  CHECK(d["base_refit"]["point"][1].get<double>() == Approx(kTruth[1]).margin(1e-6));
  CHECK_FALSE(d["base_refit"]["point_on_boundary"].get<bool>());
  // Changes from the root, as the recalibration reads them: truth - root.
  CHECK(d["base_refit"]["parameters"][0]["change"].get<double>() ==
        Approx(kTruth[0] - kRoot[0]).margin(1e-6));
  CHECK(d["base_refit"]["parameters"][1]["change"].get<double>() ==
        Approx(kTruth[1] - kRoot[1]).margin(1e-6));
  CHECK(d["chi_square"]["after_refit"]["value"].get<double>() < 1e-6);
  CHECK(d["decision"]["outcome"] == "residual within noise");
  // chi^2 at the root is the root's, with or without the refit.
  CHECK(d["chi_square"]["at_root"]["value"].get<double>() ==
        Approx(l["chi_square"]["at_root"]["value"].get<double>()).epsilon(1e-12));
  CHECK(d["inputs"]["base_refit"] == "surfaces");
  CHECK(d["inputs"]["box"] == "0.1,0.5,0.01,0.09");
}

TEST_CASE("repose discrepancy --base-refit refuses what it cannot do, naming the option",
          "[discrepancy][cli]") {
  cli::Workdir w("surface_refit_bad");
  const std::string cmd = write_case(w);
  const auto refused = [&](const std::string& args, const std::string& option) {
    const auto run = w.repose(args);
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("field '" + option + "'") != std::string::npos);
  };
  refused(cmd + " --base-refit quadratic", "--base-refit");
  refused(cmd + " --base-refit surfaces", "--box");
  refused(cmd + " --base-refit surfaces --box 0.1,0.5,0.01", "--box");
  refused(cmd + " --base-refit surfaces --box 0.5,0.1,0.01,0.09", "--box");
  refused(cmd + " --base-refit surfaces --box 0.3,0.5,0.01,0.09", "--box");  // root outside
  refused(cmd + " --box 0.1,0.5,0.01,0.09", "--box");
  const std::string no_fit_sensitivity =
      cmd.substr(0, cmd.find(" --fit-sensitivity")) + cmd.substr(cmd.find(" --out"));
  refused(no_fit_sensitivity + " --base-refit surfaces --box 0.1,0.5,0.01,0.09", "--base-refit");
}
