#include "repose/discrepancy/decision.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace repose::discrepancy {
namespace {

std::string base_chi_square_text(const Attribution& a) {
  const char* how = a.calibration_parameters > 0 ? "after refitting the calibration parameters"
                                                 : "with the calibration parameters held at "
                                                   "the root";
  const std::string source =
      a.base_p_from_null_draws ? fmt::format(", from {} bootstrap draws", a.null_draws) : "";
  return fmt::format("chi2 = {:.3g} on {} dof {} (p = {:.3g}{})", a.base.chi_square, a.base.dof,
                     how, *a.base.p, source);
}

// The candidate that comes closest to being identifiable, for the message.
std::optional<std::size_t> largest_unabsorbed(const Attribution& a) {
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < a.candidates.size(); ++k) {
    if (!best || a.candidates[k].unabsorbed_norm > a.candidates[*best].unabsorbed_norm) best = k;
  }
  return best;
}

}  // namespace

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::untestable:
      return "untestable";
    case Outcome::within_noise:
      return "residual within noise";
    case Outcome::effect_chosen:
      return "effect chosen";
    case Outcome::not_identifiable:
      return "not identifiable";
    case Outcome::unexplained:
      return "unexplained residual";
  }
  return "?";
}

Decision decide(const Attribution& a, const std::vector<double>& deltas,
                const DecisionOptions& options,
                const std::vector<std::optional<double>>& in_box_chi_square) {
  if (!(options.alpha > 0 && options.alpha < 1)) {
    throw std::invalid_argument("decision: alpha must lie in (0, 1)");
  }
  if (deltas.size() != a.candidates.size()) {
    throw std::invalid_argument("decision: one delta per candidate is needed");
  }
  Decision d;
  d.alpha = options.alpha;
  const std::size_t k_count = a.candidates.size();
  if (k_count > 0) d.candidate_threshold = options.alpha / static_cast<double>(k_count);
  const auto closest = largest_unabsorbed(a);

  if (a.base.dof <= 0) {
    d.outcome = Outcome::untestable;
    d.verdict = fmt::format(
        "{} observables and {} calibration parameters leave {} degrees of freedom: the "
        "residual cannot be tested beyond noise (at the root chi2 = {:.3g} on {} observables, "
        "p = {:.3g}) and every candidate is not identifiable{}.",
        a.observables, a.calibration_parameters, a.base.dof, a.chi_square_at_root, a.observables,
        *a.p_at_root,
        closest ? fmt::format(" (largest ||P s||_W = {:.3g}, '{}')",
                              a.candidates[*closest].unabsorbed_norm, a.candidates[*closest].name)
                : std::string());
    return d;
  }
  if (*a.base.p >= options.alpha) {
    d.outcome = Outcome::within_noise;
    d.verdict = fmt::format("Residual within noise: {} >= alpha = {}; no effect is added.",
                            base_chi_square_text(a), options.alpha);
    return d;
  }

  if (options.choose_in_box) {
    for (std::size_t k = 0; k < k_count; ++k) {
      if (a.candidates[k].identifiable && (k >= in_box_chi_square.size() || !in_box_chi_square[k]))
        throw std::invalid_argument(
            "decision: choose_in_box needs every identifiable "
            "candidate's chi^2 in the box");
    }
  }
  // What the eligible are ranked by: the augmented fit's AIC, or its chi^2 in the box (every
  // candidate has the same three parameters there, so chi^2 ranks as AIC would).
  const auto rank = [&](std::size_t k) {
    return options.choose_in_box ? *in_box_chi_square[k] : a.candidates[k].augmented->aic;
  };
  std::optional<std::size_t> best, best_scored;
  for (std::size_t k = 0; k < k_count; ++k) {
    const auto& c = a.candidates[k];
    if (!c.identifiable) continue;
    if (!best_scored || *c.t > *a.candidates[*best_scored].t) best_scored = k;
    const bool significant = *c.p < *d.candidate_threshold;
    const bool better = c.augmented->aic <= a.base.aic - options.min_aic_gain;
    if (significant && better && (!best || rank(k) < rank(*best))) best = k;
  }
  const std::string beyond = fmt::format("Residual beyond noise ({})", base_chi_square_text(a));
  if (best) {
    const auto& c = a.candidates[*best];
    const auto& fit = *c.augmented;
    const Eigen::Index i = fit.coefficients.size() - 1;
    const double theta = fit.coefficients[i], theta_se = std::sqrt(fit.covariance(i, i));
    d.outcome = Outcome::effect_chosen;
    d.chosen = best;
    d.strength = theta * deltas[*best];
    d.strength_se = theta_se * std::abs(deltas[*best]);
    d.verdict = fmt::format(
        "{}; candidate '{}' explains it: T = {:.3g} (p = {:.3g} < alpha/K = {:.3g}), AIC "
        "{:.3g} -> {:.3g}, chi2 {:.3g} on {} dof after (p = {}), estimated strength {:.4g} "
        "+/- {:.2g} ({:.3g} +/- {:.2g} steps of {:.4g}).",
        beyond, c.name, *c.t, *c.p, *d.candidate_threshold, a.base.aic, fit.aic, fit.chi_square,
        fit.dof, fit.p ? fmt::format("{:.3g}", *fit.p) : std::string("n/a"), *d.strength,
        *d.strength_se, theta, theta_se, deltas[*best]);
    if (options.choose_in_box) {
      d.verdict.pop_back();  // the full stop
      d.verdict += fmt::format(
          "; chosen among the eligible on the fit held in the design box (chi2 {:.3g}).",
          *in_box_chi_square[*best]);
    }
    return d;
  }
  if (k_count == 0) {
    d.outcome = Outcome::unexplained;
    d.verdict = beyond + "; no candidate sensitivities were given, so it is not attributed.";
  } else if (!best_scored) {
    d.outcome = Outcome::not_identifiable;
    d.verdict = fmt::format(
        "{}, but no candidate is identifiable on these observables (largest ||P s||_W = {:.3g} "
        "for '{}', below 1): the calibration parameters can mimic every candidate, so the "
        "residual is not attributed.",
        beyond, a.candidates[*closest].unabsorbed_norm, a.candidates[*closest].name);
  } else {
    const auto& c = a.candidates[*best_scored];
    d.outcome = Outcome::unexplained;
    d.verdict = fmt::format(
        "{}; no identifiable candidate has both p(T) < alpha/K = {:.3g} and an AIC gain >= {} "
        "(best '{}': T = {:.3g}, p = {:.3g}, AIC {:.3g} -> {:.3g}): unexplained residual.",
        beyond, *d.candidate_threshold, options.min_aic_gain, c.name, *c.t, *c.p, a.base.aic,
        c.augmented->aic);
  }
  return d;
}

}  // namespace repose::discrepancy
