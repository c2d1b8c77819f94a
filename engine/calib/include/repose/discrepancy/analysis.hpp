// The whole discrepancy analysis of one verification, and its JSON form (what
// `repose discrepancy` writes; docs/discrepancy.md lists the keys).
#pragma once
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/discrepancy/attribution.hpp"
#include "repose/discrepancy/bounded_least_squares.hpp"
#include "repose/discrepancy/decision.hpp"
#include "repose/discrepancy/error_split.hpp"
#include "repose/discrepancy/null_distribution.hpp"
#include "repose/discrepancy/residual.hpp"
#include "repose/discrepancy/sensitivity.hpp"
#include "repose/discrepancy/surface_refit.hpp"

namespace repose::discrepancy {

inline constexpr const char* kDiscrepancySchema = "repose.discrepancy/2";
inline const std::vector<std::string> kCalibrationParameters = {"static_friction",
                                                                "rolling_friction"};

// The base refit made on the surfaces (surface_refit.hpp), about which the attribution is made.
struct Relinearisation {
  Eigen::Vector2d root;
  Eigen::Vector2d point;
  Eigen::VectorXd residual;  // at the point, in the order of the residuals
  bool on_boundary = false;
};

// Where a step may take a candidate's strength theta: [lower, upper] (either may be infinite),
// `from` the strength the verification runs were made at. Why: a strength beyond what the engine
// accepts, or beyond the candidate's plausible limit, cannot be run; clamping it after the fit
// leaves mu_s, mu_r fitted for a strength the model never gets.
// A switch (`is_switch`, e.g. a rolling model: theta is `lower`, off, or `upper`, on, nothing
// between) has its step hold theta at `upper`: the effect on, wherever the runs were. Why not fit
// theta in [lower, upper] and round it: mu_s, mu_r would be fitted for a model between the two,
// which does not exist.
struct StrengthRange {
  std::string parameter;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double from = 0;
  bool is_switch = false;
};

// Where a recalibration step may take mu_s, mu_r (bounded_least_squares.hpp): `from` is the
// point the fits' changes are counted from (--root), `box` what the point after the step must
// stay in (the design's range, where the surfaces that give the step's Jacobian were fitted).
// A candidate without a strength range has its strength unbounded in the box.
struct StepBox {
  Eigen::Vector2d from;
  FactorBox box;
  std::vector<StrengthRange> strengths;
  const StrengthRange* strength_of(const std::string& parameter) const;
};

struct DiscrepancyReport {
  ResidualSet residuals;
  std::optional<SensitivitySplit> sensitivities;  // none: parameters held at the root
  Attribution attribution;
  Decision decision;
  std::vector<ErrorSplit> error_splits;
  std::optional<Relinearisation> relinearisation;  // none: the linear step about the root
  std::optional<StepBox> step_box;
  // Per candidate, with a step box: its augmented fit with mu_s, mu_r held in the box (and its
  // strength in its range, if it has one); none where the candidate has no augmented fit.
  std::vector<std::optional<BoundedFit>> steps_in_box;
  std::array<bool, 2> held{false, false};  // calibration parameters not refitted (DecisionOptions)
};

// Without sensitivities the attribution has no calibration columns and no candidates. Throws
// InputError naming `sensitivity_source` when the calibration sensitivities are collinear.
// With a relinearisation (its sensitivities' calibration columns taken at its point) the
// attribution is made about the point, chi^2 at the root stays the root's, and every fit's
// calibration changes are counted from the root, as without one.
// chi^2 at the root (and the base model's, when nothing is refitted) adds the normal scores z^2;
// with calibration columns the fits are weighted by 1 / Var r and the gate's and candidates'
// p-values come from `null_options.draws` bootstrap draws. With a step box (and two calibration
// columns) each augmented fit is made again with the point after its step held in the box; the
// decision is the unbounded fits'.
DiscrepancyReport analyse(ResidualSet residuals, std::optional<SensitivitySplit> sensitivities,
                          const std::string& sensitivity_source, const DecisionOptions& options,
                          std::optional<Relinearisation> relinearisation = std::nullopt,
                          const NullDistributionOptions& null_options = {},
                          std::optional<StepBox> step_box = std::nullopt);

nlohmann::json to_json(const DiscrepancyReport& report);

}  // namespace repose::discrepancy
