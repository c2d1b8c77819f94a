#include "repose/discrepancy/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include "repose/error.hpp"

namespace repose::discrepancy {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

json stats_json(const SampleStats& s) {
  return {{"mean", s.mean}, {"sd", s.sd}, {"n", s.n}, {"se", s.standard_error()}};
}

json vector_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json sensitivity_json(const Sensitivity& s, const ResidualSet& set) {
  json unresolved = json::array();
  for (Eigen::Index i = 0; i < s.change.size(); ++i) {
    if (!s.resolved(static_cast<int>(i))) {
      unresolved.push_back(
          {{"container", set.rows[i].key.container}, {"observable", set.rows[i].key.observable}});
    }
  }
  json pairs = json::array();
  for (Eigen::Index i = 0; i < s.pairs.size(); ++i) pairs.push_back(s.pairs[i]);
  return {{"parameter", s.parameter},
          {"method", s.method},
          {"delta", s.delta},
          {"change", vector_json(s.change)},
          {"change_se", vector_json(s.standard_error)},
          {"pairs", pairs},
          {"unresolved", unresolved},
          {"any_resolved", s.any_resolved()}};
}

json corrected_json(const ResidualSet& set, const LinearFit& fit) {
  json rows = json::array();
  for (std::size_t i = 0; i < set.rows.size(); ++i) {
    const auto& r = set.rows[i];
    const double after = fit.corrected_residual[static_cast<Eigen::Index>(i)];
    rows.push_back({{"container", r.key.container},
                    {"observable", r.key.observable},
                    {"before", r.residual},
                    {"after", after},
                    {"z_before", r.z()},
                    {"z_after", normal_score(after / r.standard_error(), r.dof)}});
  }
  return rows;
}

// Coefficients as named parameter changes: steps fitted, and steps times delta.
json fit_json(const LinearFit& fit, const std::vector<const Sensitivity*>& columns,
              const ResidualSet& set) {
  json parameters = json::array();
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const double se = std::sqrt(fit.covariance(i, i));
    parameters.push_back({{"parameter", columns[j]->parameter},
                          {"steps", fit.coefficients[i]},
                          {"steps_se", se},
                          {"change", fit.coefficients[i] * columns[j]->delta},
                          {"change_se", se * std::abs(columns[j]->delta)}});
  }
  return {{"parameters", parameters},
          {"chi_square", fit.chi_square},
          {"dof", fit.dof},
          {"p", optional_number(fit.p)},
          {"aic", fit.aic},
          {"parameter_count", fit.parameters},
          {"corrected_residuals", corrected_json(set, fit)}};
}

json split_json(const ErrorSplit& s) {
  return {{"container", s.key.container},
          {"observable", s.key.observable},
          {"root", {s.root[0], s.root[1]}},
          {"residual", s.residual},
          {"surface_at_root", s.surface_at_root},
          {"prediction_se", optional_number(s.prediction_se)},
          {"simulation_se", s.simulation_se},
          {"measurement_se", s.measurement_se},
          {"surrogate_error", s.surrogate_error},
          {"surrogate_error_se", optional_number(s.surrogate_error_se)},
          {"surrogate_z", optional_number(s.surrogate_z())},
          {"rest", s.rest},
          {"rest_se", optional_number(s.rest_se)},
          {"rest_z", optional_number(s.rest_z())}};
}

// The gate. `equivalent_chi_square` is the chi^2(dof) quantile of p: what adds up across
// independent draws (a pooled test of several null draws) when p is the bootstrap's.
json after_refit_json(const Attribution& a) {
  const auto& p = a.base.p;
  const bool drawn = a.base_p_from_null_draws;
  json equivalent = nullptr;
  if (p && a.base.dof > 0)
    equivalent = drawn ? gsl_cdf_chisq_Qinv(*p, a.base.dof) : a.base.chi_square;
  return {{"value", a.base.chi_square},
          {"dof", a.base.dof},
          {"p", optional_number(p)},
          {"p_method", drawn ? "parametric bootstrap" : "chi-square"},
          {"null_draws", drawn ? a.null_draws : 0},
          {"p_chi_square", optional_number(drawn ? a.base_p_chi_square : p)},
          {"equivalent_chi_square", equivalent},
          {"calibration_parameters", a.calibration_parameters}};
}

}  // namespace

const StrengthRange* StepBox::strength_of(const std::string& parameter) const {
  for (const auto& s : strengths)
    if (s.parameter == parameter) return &s;
  return nullptr;
}

DiscrepancyReport analyse(ResidualSet residuals, std::optional<SensitivitySplit> sensitivities,
                          const std::string& sensitivity_source, const DecisionOptions& options,
                          std::optional<Relinearisation> relinearisation,
                          const NullDistributionOptions& null_options,
                          std::optional<StepBox> step_box) {
  const Eigen::Index n = static_cast<Eigen::Index>(residuals.rows.size());
  Eigen::MatrixXd j(n, 0);
  std::vector<CandidateSignature> candidates;
  std::vector<double> deltas;
  // The calibration columns refitted: every one but those held at a bound.
  std::vector<int> free_columns;
  if (sensitivities) {
    const Eigen::MatrixXd all = as_matrix(sensitivities->calibration);
    for (int c = 0; c < static_cast<int>(all.cols()); ++c)
      if (!(all.cols() == 2 && options.held[static_cast<std::size_t>(c)])) free_columns.push_back(c);
    j.resize(n, static_cast<Eigen::Index>(free_columns.size()));
    for (std::size_t c = 0; c < free_columns.size(); ++c)
      j.col(static_cast<Eigen::Index>(c)) = all.col(free_columns[c]);
    for (const auto& c : sensitivities->candidates) {
      candidates.push_back({c.parameter, c.change});
      deltas.push_back(c.delta);
    }
  }
  if (relinearisation && (!sensitivities || sensitivities->calibration.size() != 2 ||
                          relinearisation->residual.size() != n))
    throw std::invalid_argument("analyse: a relinearisation needs two calibration columns");
  if (step_box && (!sensitivities || sensitivities->calibration.size() != 2))
    throw std::invalid_argument("analyse: a step box needs two calibration columns");
  if (relinearisation && (options.held[0] || options.held[1]))
    throw std::invalid_argument("analyse: a relinearisation refits both calibration parameters");
  DiscrepancyReport report{std::move(residuals), std::move(sensitivities), {}, {}, {}, {}, {}, {}};
  const Eigen::VectorXd at_root = report.residuals.residuals();
  const Eigen::MatrixXd weights = report.residuals.weights();
  try {
    report.attribution =
        attribute(relinearisation ? relinearisation->residual : at_root, weights, j, candidates);
  } catch (const std::invalid_argument&) {
    throw InputError(sensitivity_source, "parameter",
                     "the sensitivities to the calibration parameters are linearly dependent on "
                     "these observables, so they cannot be refitted separately");
  }
  auto& a = report.attribution;
  if (step_box) {
    // The attribution is about the relinearisation's point when there is one, the root
    // otherwise; a coefficient c there moves mu_k to about + c delta_k, which must stay in the
    // box. The counts from the root are added below with the unbounded fits'.
    const Eigen::Vector2d about = relinearisation ? relinearisation->point : step_box->from;
    const Eigen::VectorXd& r = relinearisation ? relinearisation->residual : at_root;
    for (std::size_t k = 0; k < a.candidates.size(); ++k) {
      if (!a.candidates[k].augmented) {
        report.steps_in_box.emplace_back();
        continue;
      }
      const auto free_count = static_cast<Eigen::Index>(free_columns.size());
      Eigen::MatrixXd design(r.size(), free_count + 1);
      design << j, candidates[k].change;
      constexpr double kInf = std::numeric_limits<double>::infinity();
      Eigen::VectorXd lower = Eigen::VectorXd::Constant(free_count + 1, -kInf);
      Eigen::VectorXd upper = Eigen::VectorXd::Constant(free_count + 1, kInf);
      // A coefficient counts steps of its delta; the bounds in steps from where the runs are.
      const auto hold = [&](Eigen::Index c, double delta, double from, double lo, double hi) {
        const double to_lower = (lo - from) / delta, to_upper = (hi - from) / delta;
        lower[c] = std::min(to_lower, to_upper);
        upper[c] = std::max(to_lower, to_upper);
      };
      for (Eigen::Index c = 0; c < free_count; ++c) {
        const int q = free_columns[static_cast<std::size_t>(c)];
        hold(c, report.sensitivities->calibration[q].delta, about[q], step_box->box.lower[q],
             step_box->box.upper[q]);
      }
      if (const auto* range = step_box->strength_of(candidates[k].name)) {
        if (range->is_switch)
          lower[free_count] = upper[free_count] =
              (range->upper - range->from) / deltas[k];  // on, not a fraction
        else
          hold(free_count, deltas[k], range->from, range->lower, range->upper);
      }
      report.steps_in_box.push_back(bounded_least_squares(r, weights, design, lower, upper));
    }
    report.step_box = std::move(step_box);
  }
  // Nothing is refitted at the root, so each observable's normal score is exact there; with
  // plain weights t^2 would add up heavy tails.
  a.chi_square_at_root = report.residuals.normal_score_chi_square();
  a.p_at_root = chi_square_p(a.chi_square_at_root, a.dof_at_root);
  if (relinearisation) {
    // Every fit's calibration coefficients counted from the root: point - root, in steps.
    for (int k = 0; k < 2; ++k) {
      const double shift = (relinearisation->point[k] - relinearisation->root[k]) /
                           report.sensitivities->calibration[k].delta;
      a.base.coefficients[k] += shift;
      for (auto& c : a.candidates)
        if (c.augmented) c.augmented->coefficients[k] += shift;
      for (auto& b : report.steps_in_box)
        if (b) b->fit.coefficients[k] += shift;
    }
    report.relinearisation = std::move(relinearisation);
  }
  if (null_options.draws > 0 && (j.cols() > 0 || !candidates.empty())) {
    const NullPValues p = null_p_values(report.residuals, j, candidates, a, null_options);
    a.null_draws = p.draws;
    if (j.cols() > 0) {
      a.base_p_chi_square = a.base.p;
      a.base.p = p.base;
      a.base_p_from_null_draws = true;
    }
    for (std::size_t k = 0; k < a.candidates.size(); ++k) {
      a.candidates[k].p_chi_square = a.candidates[k].p;
      a.candidates[k].p = p.candidates[k];
    }
  }
  if (j.cols() == 0) {
    // Nothing refitted: the base model is the root, tested as chi^2 at the root is.
    a.base.chi_square = a.chi_square_at_root;
    a.base.aic = a.base.chi_square;
    if (!report.sensitivities && options.calibrated_without_sensitivity > 0) {
      a.calibration_parameters = options.calibrated_without_sensitivity;
      a.base.dof = static_cast<int>(n) - options.calibrated_without_sensitivity;
    }
    a.base.p = chi_square_p(a.base.chi_square, a.base.dof);
    a.base_p_chi_square = a.base.p;
  }
  if (options.fitted_parameters > 0) {
    // As many fitted parameters as observables leave the residual as it stands nothing to be
    // tested on (dof 0, no p); more would be a mistake of the caller.
    if (static_cast<int>(n) < options.fitted_parameters)
      throw InputError("command line", "--fitted",
                       fmt::format("{} fitted parameters leave no degrees of freedom on {} "
                                   "observables",
                                   options.fitted_parameters, n));
    a.dof_at_root = static_cast<int>(n) - options.fitted_parameters;
    a.p_at_root = chi_square_p(a.chi_square_at_root, a.dof_at_root);
  }
  std::vector<std::optional<double>> in_box;
  for (const auto& b : report.steps_in_box)
    in_box.push_back(b ? std::optional<double>(b->fit.chi_square) : std::nullopt);
  if (options.choose_in_box && !report.step_box)
    throw std::invalid_argument("analyse: choosing in the box needs a step box");
  report.decision = decide(a, deltas, options, in_box);
  report.held = options.held;
  return report;
}

json to_json(const DiscrepancyReport& report) {
  const auto& set = report.residuals;
  const auto& a = report.attribution;
  json residuals = json::array(), not_simulated = json::array();
  for (const auto& r : set.rows) {
    residuals.push_back({{"container", r.key.container},
                         {"observable", r.key.observable},
                         {"unit", r.unit},
                         {"measured", stats_json(r.measured)},
                         {"simulated", stats_json(r.simulated)},
                         {"residual", r.residual},
                         {"se", r.standard_error()},
                         {"dof", r.dof},
                         {"t", r.t()},
                         {"noise_se", r.noise_standard_error()},
                         {"z", r.z()}});
  }
  for (const auto& k : set.not_simulated) {
    not_simulated.push_back({{"container", k.container}, {"observable", k.observable}});
  }
  // The columns the fits refitted: the calibration parameters not held at a bound.
  std::vector<const Sensitivity*> calibration;
  json calibration_json = json::array(), candidates = json::array();
  if (report.sensitivities) {
    const auto& all = report.sensitivities->calibration;
    for (std::size_t c = 0; c < all.size(); ++c) {
      const bool held = all.size() == 2 && report.held[c];
      if (!held) calibration.push_back(&all[c]);
      json entry = sensitivity_json(all[c], set);
      entry["held"] = held;
      calibration_json.push_back(entry);
    }
  }
  for (std::size_t k = 0; k < a.candidates.size(); ++k) {
    const auto& c = a.candidates[k];
    const auto& s = report.sensitivities->candidates[k];
    json entry = sensitivity_json(s, set);
    entry["unabsorbed_norm"] = c.unabsorbed_norm;
    entry["cosine_with_calibration"] = c.cosine;
    entry["identifiable"] = c.identifiable;
    entry["t"] = optional_number(c.t);
    entry["p"] = optional_number(c.p);
    entry["p_chi_square"] = optional_number(a.null_draws > 0 ? c.p_chi_square : c.p);
    entry["augmented"] = nullptr;
    if (c.augmented) {
      auto columns = calibration;
      columns.push_back(&s);
      entry["augmented"] = fit_json(*c.augmented, columns, set);
      if (report.step_box && report.steps_in_box[k]) {
        const BoundedFit& b = *report.steps_in_box[k];
        json in_box = fit_json(b.fit, columns, set);
        const auto* range = report.step_box->strength_of(s.parameter);
        for (std::size_t p = 0; p < b.active.size(); ++p)
          in_box["parameters"][p]["at_bound"] = b.active[p] == Bound::free    ? json(nullptr)
                                                : b.active[p] == Bound::lower ? json("lower")
                                                                              : json("upper");
        // A switch is set on, not held at a bound that the fit pushed against.
        if (range && range->is_switch)
          in_box["parameters"][calibration.size()]["at_bound"] = nullptr;
        const auto& box = report.step_box->box;
        in_box["box"] = {box.lower[0], box.upper[0], box.lower[1], box.upper[1]};
        const auto bound = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
        in_box["strength_range"] = range ? json{{"lower", bound(range->lower)},
                                                {"upper", bound(range->upper)},
                                                {"from", range->from},
                                                {"switch", range->is_switch}}
                                         : json(nullptr);
        entry["augmented_in_box"] = in_box;
      }
    }
    candidates.push_back(entry);
  }
  // Candidates whose probes left an observable with fewer than two pairs: no sensitivity, so no
  // score; the pairs per observable (in the residuals' order) say where the probes fell short.
  json unmeasured = json::array();
  if (report.sensitivities) {
    for (const auto& s : report.sensitivities->unmeasured) {
      json pairs = json::array();
      for (Eigen::Index i = 0; i < s.pairs.size(); ++i) pairs.push_back(s.pairs[i]);
      unmeasured.push_back({{"parameter", s.parameter},
                            {"delta", s.delta},
                            {"pairs", pairs},
                            {"reason", s.too_few_pairs->what()}});
    }
  }
  json splits = json::array();
  for (const auto& s : report.error_splits) splits.push_back(split_json(s));
  const auto& d = report.decision;
  const LinearFit& final_fit = d.chosen ? *a.candidates[*d.chosen].augmented : a.base;
  json base_refit = fit_json(a.base, calibration, set);
  base_refit["method"] = report.relinearisation ? "surfaces" : "linear";
  if (const auto& l = report.relinearisation) {
    base_refit["point"] = {l->point[0], l->point[1]};
    base_refit["point_on_boundary"] = l->on_boundary;
  }
  return {{"schema", kDiscrepancySchema},
          {"residuals", residuals},
          {"not_simulated", not_simulated},
          {"chi_square",
           {{"at_root",
             {{"value", a.chi_square_at_root},
              {"dof", a.dof_at_root},
              {"p", optional_number(a.p_at_root)}}},
            {"after_refit", after_refit_json(a)}}},
          {"error_split", splits},
          {"calibration", calibration_json},
          {"base_refit", base_refit},
          {"candidates", candidates},
          {"unmeasured_candidates", unmeasured},
          {"decision",
           {{"outcome", outcome_name(d.outcome)},
            {"alpha", d.alpha},
            {"candidate_threshold", optional_number(d.candidate_threshold)},
            {"chosen", d.chosen ? json(a.candidates[*d.chosen].name) : json(nullptr)},
            {"strength", optional_number(d.strength)},
            {"strength_se", optional_number(d.strength_se)},
            {"verdict", d.verdict}}},
          {"corrected_residuals", corrected_json(set, final_fit)}};
}

}  // namespace repose::discrepancy
