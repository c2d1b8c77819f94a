// repose discrepancy: is the verification residual beyond noise, and can a candidate effect
// that the base model lacks explain it? (docs/discrepancy.md)
#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "json_input.hpp"
#include "repose/analysis/fit_json.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/discrepancy/analysis.hpp"
#include "repose/discrepancy/surface_refit.hpp"
#include "repose/discrepancy/surface_sensitivity.hpp"
#include "repose/error.hpp"
#include "repose/version.hpp"

namespace {

using namespace repose::discrepancy;
using nlohmann::json;

constexpr const char* kUsage =
    R"(Residual (measured mean - verification mean) on every observable both files have, with its
noise; chi^2 against noise; with --sensitivity (common-seed finite differences: rows
'base', 'static_friction', 'rolling_friction' and one parameter per candidate effect) the
residual is projected away from what the calibration parameters can absorb, each candidate is
scored, the identifiable ones refitted, and the decision rule says which effect, if any, to
add. With --fit and --root the verification error of each fitted observable is split into
surrogate error and the rest. --fit-sensitivity D1,D2 (needs --root and a --fit for every
observable of the residual): the sensitivities to the calibration parameters are the fitted
surfaces' gradients at the root times steps D1, D2, and --sensitivity, if given, holds only
the candidates' rows. --calibrated K (without --sensitivity): the root was solved for K
of these observables, so the residual has n - K degrees of freedom (untestable at <= 0).
--fitted K: the verification runs were made at a point already fitted to these measured data
with K parameters (a recalibration round's), so chi^2 as it stands has n - K degrees of freedom.
--base-refit surfaces (needs --fit-sensitivity): the base model's mu_s, mu_r are refitted on the
fitted surfaces themselves, nonlinearly, inside the box a1 <= mu_s <= b1, a2 <= mu_r <= b2
(the design's range), and the attribution is made about that point; the default, linear, is
one linear step about the root. --step-box a1,b1,a2,b2 (needs --root and calibration
sensitivities): each candidate's augmented fit is made again with mu_s, mu_r after its step held
in the box (augmented_in_box), for a recalibration step that stays where the surfaces were
fitted. --strength-range NAME=LO,HI (with --step-box; LO or HI may be left empty, unbounded):
candidate NAME's step in the box also holds its strength theta within [LO, HI], what the engine
accepts and is plausible, rather than leave it to be clamped after mu_s, mu_r were fitted for
it; --strength NAME=THETA: the strength the verification runs were made at (default 0);
--switch NAME (with a --strength-range NAME=LO,HI, both given): NAME is off at LO and on at HI,
nothing between, and its step in the box sets it on (at HI) rather than fit a fraction.
--hold NAME (static_friction or rolling_friction; needs calibration sensitivities): the
bounded calibration holds NAME at a bound of the admissible region, so it is not refitted: the
base refit and every augmented fit have one column fewer, and two calibrated angles keep a
degree of freedom.
--choose in-box (needs --step-box): of the eligible candidates the one whose fit held
in the box is closest is chosen; the default, unbounded, takes the lowest AIC of the unbounded
fits. --null-draws N: the refit's p-values (the gate's and each
candidate's) come from N parametric bootstrap draws of the replicates under "no model-form
error", because weights estimated from 3-5 replicates give chi^2 heavier tails; 0 takes the
chi^2 tails instead. See docs/discrepancy.md.
)";

using repose::app::read_json_file;

Eigen::Vector2d parse_pair(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw repose::InputError("command line", option,
                             "expected two numbers a,b, got '" + text + "'");
  }
  return {repose::app::parse_number(text.substr(0, comma), option),
          repose::app::parse_number(text.substr(comma + 1), option)};
}

FactorBox parse_box(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    v.push_back(repose::app::parse_number(text.substr(start, comma - start), option));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4 || !(v[0] < v[1] && v[2] < v[3]))
    throw repose::InputError("command line", option,
                             "expected a1,b1,a2,b2 with a1 < b1 and a2 < b2, got '" + text + "'");
  return {{v[0], v[2]}, {v[1], v[3]}};
}

// --strength-range NAME=LO,HI, --strength NAME=THETA and --switch NAME, for candidates the
// sensitivities have (scored or not: a round's table may hold one whose probes fell short).
std::vector<StrengthRange> parse_strength_ranges(const repose::app::CommandLine& opts,
                                                 const std::optional<SensitivitySplit>& split) {
  const auto known = [&](const std::string& name) {
    if (!split) return false;
    for (const auto* list : {&split->candidates, &split->unmeasured})
      for (const auto& c : *list)
        if (c.parameter == name) return true;
    return false;
  };
  std::vector<StrengthRange> ranges;
  for (const auto& text : opts.all("strength-range")) {
    const auto [name, bounds] = repose::app::split_assignment(text, "--strength-range");
    const auto comma = bounds.find(',');
    if (comma == std::string::npos || bounds.find(',', comma + 1) != std::string::npos)
      throw repose::InputError("command line", "--strength-range",
                               "expected NAME=LO,HI (LO or HI may be empty), got '" + text + "'");
    StrengthRange r{name};
    const std::string lo = bounds.substr(0, comma), hi = bounds.substr(comma + 1);
    if (!lo.empty()) r.lower = repose::app::parse_number(lo, "--strength-range");
    if (!hi.empty()) r.upper = repose::app::parse_number(hi, "--strength-range");
    if (!(r.lower < r.upper))
      throw repose::InputError("command line", "--strength-range",
                               "'" + text + "': LO must be below HI");
    if (!known(name))
      throw repose::InputError("command line", "--strength-range",
                               "'" + name + "' is not a candidate of the sensitivities");
    for (const auto& other : ranges)
      if (other.parameter == name)
        throw repose::InputError("command line", "--strength-range", "'" + name + "' given twice");
    ranges.push_back(r);
  }
  for (const auto& text : opts.all("strength")) {
    const auto [name, value] = repose::app::split_assignment(text, "--strength");
    auto it = std::find_if(ranges.begin(), ranges.end(),
                           [&](const StrengthRange& r) { return r.parameter == name; });
    if (it == ranges.end())
      throw repose::InputError("command line", "--strength",
                               "'" + name + "' has no --strength-range");
    it->from = repose::app::parse_number(value, "--strength");
    if (!(it->from >= it->lower && it->from <= it->upper))
      throw repose::InputError(
          "command line", "--strength",
          fmt::format("'{}': the runs' strength {} lies outside its range", name, it->from));
  }
  for (const auto& name : opts.all("switch")) {
    auto it = std::find_if(ranges.begin(), ranges.end(),
                           [&](const StrengthRange& r) { return r.parameter == name; });
    if (it == ranges.end())
      throw repose::InputError("command line", "--switch",
                               "'" + name + "' has no --strength-range: its off and on values");
    if (!std::isfinite(it->lower) || !std::isfinite(it->upper))
      throw repose::InputError("command line", "--switch",
                               "'" + name + "': a switch's --strength-range needs both LO and HI");
    if (it->is_switch)
      throw repose::InputError("command line", "--switch", "'" + name + "' given twice");
    if (it->from != it->lower && it->from != it->upper)
      throw repose::InputError(
          "command line", "--switch",
          fmt::format("'{}': the runs' strength {} is neither off ({}) nor on ({})", name, it->from,
                      it->lower, it->upper));
    it->is_switch = true;
  }
  return ranges;
}

// --base-refit surfaces: mu_s, mu_r refitted on the surfaces, inside the box.
Relinearisation refit_base(const ResidualSet& residuals,
                           const std::vector<ObservableSurface>& surfaces,
                           const Eigen::Vector2d& root, const FactorBox& box) {
  std::vector<repose::analysis::QuadraticSurface> ordered;
  for (const auto& r : residuals.rows)
    ordered.push_back(surface_for(r.key, surfaces, "--fit").surface);
  if ((root.array() < box.lower.array()).any() || (root.array() > box.upper.array()).any())
    throw repose::InputError(
        "command line", "--box",
        fmt::format("the root ({}, {}) lies outside the box", root[0], root[1]));
  const auto fit =
      refit_on_surfaces(residuals.residuals(), residuals.weights(), ordered, root, box);
  return {root, fit.point, fit.residual, fit.on_boundary};
}

// The --fit surfaces, keyed by container and the fit's response (its observable).
std::vector<ObservableSurface> read_surfaces(const std::vector<std::string>& fit_args) {
  std::vector<ObservableSurface> surfaces;
  for (const auto& f : fit_args) {
    const auto [container, path] = repose::app::split_assignment(f, "--fit");
    const json doc = read_json_file(path);
    const std::string observable = doc.contains("response") && doc["response"].is_string()
                                       ? doc["response"].get<std::string>()
                                       : "angle";
    surfaces.push_back(
        {{container, observable}, repose::analysis::surface_from_fit_json(doc, path), path});
  }
  return surfaces;
}

std::vector<ErrorSplit> error_splits(const std::vector<ObservableSurface>& surfaces,
                                     const Eigen::Vector2d& root, const ResidualSet& residuals) {
  std::vector<ErrorSplit> splits;
  for (const auto& s : surfaces) {
    const ObservableResidual* match = nullptr;
    for (const auto& r : residuals.rows) match = r.key == s.key ? &r : match;
    if (!match) {
      throw repose::InputError(s.source, "response",
                               fmt::format("container '{}', observable '{}' has no residual (not "
                                           "in both the measured data and the verification)",
                                           s.key.container, s.key.observable));
    }
    splits.push_back(split_error(*match, s.surface, root));
  }
  return splits;
}

// The sensitivities: calibration columns from the runs' static_friction and rolling_friction
// rows, or, with --fit-sensitivity, from the surfaces; candidates from the runs' other rows.
std::optional<SensitivitySplit> sensitivities(const std::optional<std::string>& runs_path,
                                              const std::optional<Eigen::Vector2d>& fit_steps,
                                              const std::vector<ObservableSurface>& surfaces,
                                              const Eigen::Vector2d& root,
                                              const ResidualSet& residuals) {
  std::vector<ObservableKey> keys;
  for (const auto& r : residuals.rows) keys.push_back(r.key);
  std::vector<Sensitivity> from_runs;
  if (runs_path) {
    from_runs = finite_difference_sensitivities(
        sensitivity_runs(repose::analysis::CsvTable::read(*runs_path)), keys);
  }
  if (!fit_steps) {
    if (!runs_path) return std::nullopt;
    return split_calibration(from_runs, kCalibrationParameters, *runs_path);
  }
  SensitivitySplit split;
  split.calibration =
      surface_sensitivities(keys, surfaces, root, *fit_steps, kCalibrationParameters, "--fit");
  for (auto& s : from_runs) {
    for (const auto& name : kCalibrationParameters) {
      if (s.parameter == name) {
        throw repose::InputError(*runs_path, "parameter",
                                 fmt::format("rows for calibration parameter '{}': with "
                                             "--fit-sensitivity its sensitivity comes from the "
                                             "fitted surfaces, not from runs",
                                             name));
      }
    }
    split.add_candidate(std::move(s));
  }
  return split;
}

int run_discrepancy(const std::vector<std::string>& args) {
  repose::app::CommandLine opts("repose discrepancy", kUsage);
  opts.option("measured", "measured.csv", "the variety's measured data", true);
  opts.option("verification", "verify.csv", "the verification runs at the root", true);
  opts.option("out", "discrepancy.json", "where the analysis is written", true);
  opts.option("sensitivity", "sens.csv", "common-seed finite-difference runs");
  opts.repeatable("fit", "CONTAINER=fit.json", "a fitted surface of an observable");
  opts.option("root", "x1,x2", "the calibrated point");
  opts.option("fit-sensitivity", "D1,D2", "calibration sensitivities from the fitted surfaces");
  opts.option("alpha", "A", "level of the tests (default 0.05)");
  opts.option("calibrated", "K", "observables the root was solved for");
  opts.option("fitted", "K", "parameters already fitted to these data");
  opts.option("base-refit", "linear|surfaces", "how mu_s, mu_r are refitted (default linear)");
  opts.option("box", "a1,b1,a2,b2", "the box of --base-refit surfaces");
  opts.option("step-box", "a1,b1,a2,b2", "hold each candidate's step in this box");
  opts.option("choose", "unbounded|in-box", "which fit chooses the candidate");
  opts.repeatable("strength-range", "NAME=LO,HI", "bounds of a candidate's strength");
  opts.repeatable("strength", "NAME=THETA", "the strength the verification ran at");
  opts.repeatable("switch", "NAME", "a candidate that is off or on, nothing between");
  opts.repeatable("hold", "PARAMETER", "static_friction or rolling_friction, held");
  opts.option("null-draws", "N", "bootstrap draws of the null (default 4000; 0: chi^2 tails)");
  if (const auto rc = opts.parse(args)) return *rc;
  const std::string measured_path = opts.required("measured");
  const std::string verification_path = opts.required("verification");
  const std::string out = opts.required("out");
  DecisionOptions options;
  options.alpha = opts.number_or("alpha", options.alpha);
  const double calibrated = opts.number_or("calibrated", 0);
  // Bounded before the cast to int, which would wrap (or be undefined for 1e300).
  if (!(calibrated >= 0 && calibrated <= 1000) || calibrated != std::floor(calibrated))
    throw repose::InputError("command line", "--calibrated", "must be an integer in 0..1000");
  if (calibrated > 0 && (opts.get("sensitivity") || opts.get("fit-sensitivity")))
    throw repose::InputError("command line", "--calibrated",
                             "only without --sensitivity and --fit-sensitivity: with them the "
                             "calibration parameters are refitted");
  options.calibrated_without_sensitivity = static_cast<int>(calibrated);
  const double fitted = opts.number_or("fitted", 0);
  if (!(fitted >= 0 && fitted <= 1000) || fitted != std::floor(fitted))
    throw repose::InputError("command line", "--fitted", "must be an integer in 0..1000");
  options.fitted_parameters = static_cast<int>(fitted);
  if (!(options.alpha > 0 && options.alpha < 1)) {
    throw repose::InputError("command line", "--alpha", "must lie strictly between 0 and 1");
  }
  NullDistributionOptions null_options;
  const double null_draws = opts.number_or("null-draws", null_options.draws);
  if (null_draws < 0 || null_draws > 1e7 || null_draws != std::floor(null_draws))
    throw repose::InputError("command line", "--null-draws", "must be an integer from 0 to 1e7");
  null_options.draws = static_cast<int>(null_draws);

  for (const auto& name : opts.all("hold")) {
    const auto it = std::find(kCalibrationParameters.begin(), kCalibrationParameters.end(), name);
    if (it == kCalibrationParameters.end())
      throw repose::InputError("command line", "--hold",
                               fmt::format("'{}' is not a calibration parameter (static_friction, "
                                           "rolling_friction)",
                                           name));
    options.held[static_cast<std::size_t>(it - kCalibrationParameters.begin())] = true;
  }
  if (options.held[0] && options.held[1])
    throw repose::InputError("command line", "--hold",
                             "holding both calibration parameters refits nothing: use "
                             "--calibrated 0 without sensitivities instead");

  const auto measured = repose::analysis::CsvTable::read(measured_path);
  const auto verification = verification_runs(repose::analysis::CsvTable::read(verification_path));
  ResidualSet residuals = assemble_residuals(measured, verification);

  const auto surfaces = read_surfaces(opts.all("fit"));
  const auto root_text = opts.get("root");
  if (!surfaces.empty() && !root_text)
    throw repose::InputError("command line", "--root", "required with --fit");
  if (surfaces.empty() && root_text)
    throw repose::InputError("command line", "--root", "needs at least one --fit");
  std::optional<Eigen::Vector2d> fit_steps;
  if (const auto text = opts.get("fit-sensitivity")) {
    if (surfaces.empty())
      throw repose::InputError("command line", "--fit-sensitivity", "needs --fit and --root");
    fit_steps = parse_pair(*text, "--fit-sensitivity");
    if (!((*fit_steps)[0] > 0 && (*fit_steps)[1] > 0))
      throw repose::InputError("command line", "--fit-sensitivity", "steps must be > 0");
  }
  const Eigen::Vector2d root =
      root_text ? parse_pair(*root_text, "--root") : Eigen::Vector2d::Zero();
  const std::string base_refit = opts.get("base-refit").value_or("linear");
  if (base_refit != "linear" && base_refit != "surfaces")
    throw repose::InputError("command line", "--base-refit",
                             "expected 'linear' or 'surfaces', got '" + base_refit + "'");
  std::optional<Relinearisation> relinearisation;
  if (base_refit == "surfaces" && (options.held[0] || options.held[1]))
    throw repose::InputError("command line", "--hold",
                             "not with --base-refit surfaces, which refits both parameters");
  if ((options.held[0] || options.held[1]) && !fit_steps && !opts.get("sensitivity"))
    throw repose::InputError("command line", "--hold",
                             "needs the calibration sensitivities (--sensitivity or "
                             "--fit-sensitivity): without them nothing is refitted");
  if (base_refit == "surfaces") {
    if (!fit_steps)
      throw repose::InputError("command line", "--base-refit",
                               "'surfaces' needs --fit-sensitivity (and its --fit, --root)");
    const auto box = opts.get("box");
    if (!box)
      throw repose::InputError("command line", "--box", "required with --base-refit surfaces");
    relinearisation = refit_base(residuals, surfaces, root, parse_box(*box, "--box"));
  } else if (opts.get("box")) {
    throw repose::InputError("command line", "--box", "only with --base-refit surfaces");
  }
  const auto sens_path = opts.get("sensitivity");
  if (const auto choose = opts.get("choose")) {
    if (*choose != "in-box" && *choose != "unbounded")
      throw repose::InputError("command line", "--choose", "must be in-box or unbounded");
    if (*choose == "in-box" && !opts.get("step-box"))
      throw repose::InputError("command line", "--choose", "in-box needs --step-box");
    options.choose_in_box = *choose == "in-box";
  }
  std::optional<StepBox> step_box;
  if (const auto text = opts.get("step-box")) {
    if (!root_text)
      throw repose::InputError("command line", "--step-box", "needs --root (the step's start)");
    if (!fit_steps && !sens_path)
      throw repose::InputError("command line", "--step-box",
                               "needs the calibration sensitivities (--sensitivity or "
                               "--fit-sensitivity): without them nothing steps");
    step_box = StepBox{root, parse_box(*text, "--step-box"), {}};  // strengths: set below
  }
  // The calibration columns are the surfaces' gradients where the attribution is made.
  auto split = sensitivities(sens_path, fit_steps, surfaces,
                             relinearisation ? relinearisation->point : root, residuals);
  if (step_box && (!split || split->calibration.size() != kCalibrationParameters.size()))
    throw repose::InputError(sens_path.value_or("command line"), "parameter",
                             "--step-box needs sensitivities to both static_friction and "
                             "rolling_friction");
  if (!step_box && (!opts.all("strength-range").empty() || !opts.all("strength").empty() ||
                    !opts.all("switch").empty()))
    throw repose::InputError("command line", "--strength-range",
                             "only with --step-box: it bounds the step held in the box");
  if (step_box) step_box->strengths = parse_strength_ranges(opts, split);
  auto splits = error_splits(surfaces, root, residuals);
  DiscrepancyReport report =
      analyse(std::move(residuals), std::move(split), sens_path.value_or("--fit-sensitivity"),
              options, std::move(relinearisation), null_options, std::move(step_box));
  report.error_splits = std::move(splits);

  json doc = to_json(report);
  doc["inputs"] = {
      {"measured", measured_path},
      {"verification", verification_path},
      {"sensitivity", sens_path ? json(*sens_path) : json(nullptr)},
      {"fits", opts.all("fit")},
      {"root", root_text ? json(*root_text) : json(nullptr)},
      {"fit_sensitivity",
       opts.get("fit-sensitivity") ? json(*opts.get("fit-sensitivity")) : json(nullptr)},
      {"alpha", options.alpha},
      {"calibrated", options.calibrated_without_sensitivity},
      {"fitted", options.fitted_parameters},
      {"base_refit", base_refit},
      {"box", opts.get("box") ? json(*opts.get("box")) : json(nullptr)},
      {"step_box", opts.get("step-box") ? json(*opts.get("step-box")) : json(nullptr)},
      {"choose", options.choose_in_box ? "in-box" : "unbounded"},
      {"strength_ranges", opts.all("strength-range")},
      {"strengths", opts.all("strength")},
      {"switches", opts.all("switch")},
      {"held", opts.all("hold")},
      {"null_draws", null_options.draws},
      {"null_seed", null_options.seed}};
  doc["engine_version"] = repose::engine_version();
  repose::write_text_atomically(out, doc.dump(2) + "\n");
  fmt::print("{}\n", report.decision.verdict);
  if (report.sensitivities) {
    for (const auto& s : report.sensitivities->unmeasured)
      fmt::print("candidate '{}' not scored, its probes fell short: {}\n", s.parameter,
                 s.too_few_pairs->what());
  }
  return 0;
}

const repose::app::CommandRegistration reg{
    "discrepancy", "residual against noise and attribution to candidate effects", &run_discrepancy};

}  // namespace
