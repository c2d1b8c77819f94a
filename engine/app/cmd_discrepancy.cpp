// repose discrepancy: is the verification residual beyond noise, and can a candidate effect
// that the base model lacks explain it? (DESIGN.md §7)
#include <cmath>
#include <fstream>
#include <optional>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "json_input.hpp"
#include "options.hpp"
#include "repose/analysis/fit_json.hpp"
#include "repose/atomic_file.hpp"
#include "repose/discrepancy/report.hpp"
#include "repose/error.hpp"
#include "repose/version.hpp"

namespace {

using namespace repose::discrepancy;
using nlohmann::json;

constexpr const char* kUsage =
    R"(usage: repose discrepancy --measured measured.csv --verification verify.csv --out discrepancy.json
                          [--sensitivity sens.csv] [--fit CONTAINER=fit.json]... [--root x1,x2]
                          [--alpha 0.05] [--calibrated K]

Residual (measured mean - verification mean) on every observable both files have, with its
noise; chi^2 against noise; with --sensitivity (common-seed finite differences: rows
'base', 'static_friction', 'rolling_friction' and one parameter per candidate effect) the
residual is projected away from what the calibration parameters can absorb, each candidate is
scored, the identifiable ones refitted, and the decision rule says which effect, if any, to
add. With --fit and --root the verification error of each fitted observable is split into
surrogate error and the rest. --calibrated K (without --sensitivity): the root was solved for K
of these observables, so the residual has n - K degrees of freedom (untestable at <= 0).
See docs/discrepancy.md.
)";

using repose::app::read_json_file;

Eigen::Vector2d parse_root(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw repose::InputError("command line", "--root", "expected x1,x2, got '" + text + "'");
  }
  return {repose::app::parse_number(text.substr(0, comma), "--root"),
          repose::app::parse_number(text.substr(comma + 1), "--root")};
}

std::vector<ErrorSplit> error_splits(const std::vector<std::string>& fit_args,
                                     const std::optional<std::string>& root_text,
                                     const ResidualSet& residuals) {
  std::vector<ErrorSplit> splits;
  if (fit_args.empty()) {
    if (root_text) throw repose::InputError("command line", "--root", "needs at least one --fit");
    return splits;
  }
  if (!root_text) throw repose::InputError("command line", "--root", "required with --fit");
  const Eigen::Vector2d root = parse_root(*root_text);
  for (const auto& f : fit_args) {
    const auto [container, path] = repose::app::split_assignment(f, "--fit");
    const json doc = read_json_file(path);
    const auto surface = repose::analysis::surface_from_fit_json(doc, path);
    const std::string observable = doc.contains("response") && doc["response"].is_string()
                                       ? doc["response"].get<std::string>()
                                       : "angle";
    const ObservableResidual* match = nullptr;
    for (const auto& r : residuals.rows) {
      if (r.key.container == container && r.key.observable == observable) match = &r;
    }
    if (!match) {
      throw repose::InputError(path, "response",
                               fmt::format("container '{}', observable '{}' has no residual (not "
                                           "in both the measured data and the verification)",
                                           container, observable));
    }
    splits.push_back(split_error(*match, surface, root));
  }
  return splits;
}

int run_discrepancy(const std::vector<std::string>& args) {
  const repose::app::Options opts(
      args, {"measured", "verification", "sensitivity", "root", "alpha", "calibrated", "out"},
      {"fit"});
  if (opts.help()) {
    fmt::print("{}", kUsage);
    return 0;
  }
  const std::string measured_path = opts.required("measured");
  const std::string verification_path = opts.required("verification");
  const std::string out = opts.required("out");
  DecisionOptions options;
  options.alpha = opts.number_or("alpha", options.alpha);
  const double calibrated = opts.number_or("calibrated", 0);
  if (calibrated < 0 || calibrated != std::floor(calibrated))
    throw repose::InputError("command line", "--calibrated", "must be an integer >= 0");
  if (calibrated > 0 && opts.get("sensitivity"))
    throw repose::InputError("command line", "--calibrated",
                             "only without --sensitivity: with it the calibration parameters are "
                             "its static_friction and rolling_friction rows");
  options.calibrated_without_sensitivity = static_cast<int>(calibrated);
  if (!(options.alpha > 0 && options.alpha < 1)) {
    throw repose::InputError("command line", "--alpha", "must lie strictly between 0 and 1");
  }

  const auto measured = repose::analysis::CsvTable::read(measured_path);
  const auto verification = verification_runs(repose::analysis::CsvTable::read(verification_path));
  ResidualSet residuals = assemble_residuals(measured, verification);

  std::optional<SensitivitySplit> sensitivities;
  const auto sens_path = opts.get("sensitivity");
  if (sens_path) {
    std::vector<ObservableKey> keys;
    for (const auto& r : residuals.rows) keys.push_back(r.key);
    const auto runs = sensitivity_runs(repose::analysis::CsvTable::read(*sens_path));
    sensitivities = split_calibration(finite_difference_sensitivities(runs, keys),
                                      kCalibrationParameters, *sens_path);
  }
  auto splits = error_splits(opts.all("fit"), opts.get("root"), residuals);
  DiscrepancyReport report =
      analyse(std::move(residuals), std::move(sensitivities), sens_path.value_or(""), options);
  report.error_splits = std::move(splits);

  json doc = to_json(report);
  doc["inputs"] = {{"measured", measured_path},
                   {"verification", verification_path},
                   {"sensitivity", sens_path ? json(*sens_path) : json(nullptr)},
                   {"fits", opts.all("fit")},
                   {"root", opts.get("root") ? json(*opts.get("root")) : json(nullptr)},
                   {"alpha", options.alpha}};
  doc["engine_version"] = repose::engine_version();
  repose::write_text_atomically(out, doc.dump(2) + "\n");
  fmt::print("{}\n", report.decision.verdict);
  return 0;
}

const repose::app::CommandRegistration reg{
    "discrepancy", "residual against noise and attribution to candidate effects", &run_discrepancy};

}  // namespace
