// The decision rule: whether to add a candidate effect to the model, and which.
//
// 1. If the base model has no dof left (as many calibration parameters as observables), the
//    residual cannot be tested beyond noise and no candidate can be identifiable: "untestable".
// 2. If the base model's chi^2 (calibration parameters refitted) has p >= alpha: "residual
//    within noise"; nothing is added.
// 3. Otherwise, among the identifiable candidates, those with p(T_k) < alpha / K (Bonferroni
//    over the K candidates scored, so that trying many effects does not make one look
//    significant by chance) and an AIC at least `min_aic_gain` below the base model's are
//    eligible; the one with the lowest AIC is chosen, with its strength theta_k * delta_k.
//    With choose_in_box and each candidate's chi^2 held in the step box, the eligible one with
//    the lowest of those is chosen instead: an augmented fit that gains its AIC by taking mu_s,
//    mu_r outside the design's range gains it on extrapolated surfaces (step-box study draw q3,
//    studies/power-step-box). Eligibility is unchanged.
// 4. If none is eligible: "not identifiable" when no candidate is identifiable, else
//    "unexplained residual".
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "repose/discrepancy/attribution.hpp"

namespace repose::discrepancy {

enum class Outcome { untestable, within_noise, effect_chosen, not_identifiable, unexplained };
const char* outcome_name(Outcome o);

struct DecisionOptions {
  double alpha = 0.05;
  double min_aic_gain = 2.0;
  // Calibration parameters the root was solved for on these observables, when their
  // sensitivities were not measured: the refit cannot be formed, but its degrees of freedom are
  // still n - calibrated (at most zero: untestable, not "unexplained").
  int calibrated_without_sensitivity = 0;
  // Parameters already fitted to these measured data at the point where the verification runs
  // were made (a recalibration round's mu_s, mu_r and theta): the residual as it stands then
  // has n - fitted degrees of freedom, not n.
  int fitted_parameters = 0;
  bool choose_in_box = false;  // rank the eligible by in_box_chi_square (decide's argument)
  // Calibration parameters (static_friction, rolling_friction) held at a bound of the admissible
  // region by the bounded calibration: their columns are not refitted, so the two angles keep
  // a degree of freedom each and a model no admissible pair fits can be rejected.
  std::array<bool, 2> held{false, false};
};

struct Decision {
  Outcome outcome = Outcome::untestable;
  double alpha = 0;
  std::optional<double> candidate_threshold;  // alpha / K, when there are candidates
  std::optional<std::size_t> chosen;          // index into the attribution's candidates
  std::optional<double> strength;             // theta * delta, in the parameter's units
  std::optional<double> strength_se;
  std::string verdict;  // one sentence, with the numbers
};

// `deltas[k]` is candidate k's step (same order as attribution.candidates); `in_box_chi_square`
// (empty, or one per candidate: none where it has no fit in the box) is used with
// options.choose_in_box. Throws std::invalid_argument for alpha outside (0, 1), mismatched sizes,
// or choose_in_box without a chi^2 in the box for every identifiable candidate.
Decision decide(const Attribution& attribution, const std::vector<double>& deltas,
                const DecisionOptions& options = {},
                const std::vector<std::optional<double>>& in_box_chi_square = {});

}  // namespace repose::discrepancy
