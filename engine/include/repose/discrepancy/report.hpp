// The whole discrepancy analysis of one verification, and its JSON form (what
// `repose discrepancy` writes; docs/discrepancy.md lists the keys).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/discrepancy/attribution.hpp"
#include "repose/discrepancy/decision.hpp"
#include "repose/discrepancy/error_split.hpp"
#include "repose/discrepancy/null_distribution.hpp"
#include "repose/discrepancy/residual.hpp"
#include "repose/discrepancy/sensitivity.hpp"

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

struct DiscrepancyReport {
  ResidualSet residuals;
  std::optional<SensitivitySplit> sensitivities;  // none: parameters held at the root
  Attribution attribution;
  Decision decision;
  std::vector<ErrorSplit> error_splits;
  std::optional<Relinearisation> relinearisation;  // none: the linear step about the root
};

// Without sensitivities the attribution has no calibration columns and no candidates. Throws
// InputError naming `sensitivity_source` when the calibration sensitivities are collinear.
// With a relinearisation (its sensitivities' calibration columns taken at its point) the
// attribution is made about the point, chi^2 at the root stays the root's, and every fit's
// calibration changes are counted from the root, as without one.
// chi^2 at the root (and the base model's, when nothing is refitted) adds the normal scores z^2;
// with calibration columns the fits are weighted by 1 / Var r and the gate's and candidates'
// p-values come from `null_options.draws` bootstrap draws.
DiscrepancyReport analyse(ResidualSet residuals, std::optional<SensitivitySplit> sensitivities,
                          const std::string& sensitivity_source, const DecisionOptions& options,
                          std::optional<Relinearisation> relinearisation = std::nullopt,
                          const NullDistributionOptions& null_options = {});

nlohmann::json to_json(const DiscrepancyReport& report);

}  // namespace repose::discrepancy
