#include "repose/discrepancy/residual.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include "repose/analysis/measured_target.hpp"
#include "repose/error.hpp"

namespace repose::discrepancy {

double ObservableResidual::standard_error() const {
  return std::sqrt(variance);
}
double ObservableResidual::z() const {
  return residual / noise_standard_error();
}

double ObservableResidual::t() const {
  return residual / standard_error();
}

double ObservableResidual::noise_standard_error() const {
  return std::sqrt(noise_variance);
}

double welch_dof(const SampleStats& first, const SampleStats& second) {
  const double a = std::pow(first.standard_error(), 2), b = std::pow(second.standard_error(), 2);
  const double denominator = a * a / (first.n - 1) + b * b / (second.n - 1);
  return denominator > 0 ? (a + b) * (a + b) / denominator
                         : std::numeric_limits<double>::infinity();
}

double normal_score(double t, double dof) {
  if (!std::isfinite(dof)) return t;
  if (std::abs(t) < 1e-8) return t * gsl_ran_tdist_pdf(0.0, dof) / gsl_ran_ugaussian_pdf(0.0);
  // Upper tails, not 1 - p: the far tail of a huge |t| must not round to 1.
  const double z = gsl_cdf_ugaussian_Qinv(gsl_cdf_tdist_Q(std::abs(t), dof));
  return std::copysign(z, t);
}

Eigen::VectorXd ResidualSet::residuals() const {
  Eigen::VectorXd r(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) r[i] = rows[i].residual;
  return r;
}

Eigen::VectorXd ResidualSet::variances() const {
  Eigen::VectorXd v(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) v[i] = rows[i].variance;
  return v;
}

double ResidualSet::normal_score_chi_square() const {
  double sum = 0;
  for (const auto& row : rows) sum += row.z() * row.z();
  return sum;
}

Eigen::MatrixXd ResidualSet::weights() const {
  return variances().cwiseInverse().asDiagonal();
}

ObservableResidual residual_of(ObservableKey key, std::string unit, const SampleStats& measured,
                               const SampleStats& simulated) {
  ObservableResidual row;
  row.key = std::move(key);
  row.unit = std::move(unit);
  row.measured = measured;
  row.simulated = simulated;
  row.residual = measured.mean - simulated.mean;
  row.variance = std::pow(measured.standard_error(), 2) + std::pow(simulated.standard_error(), 2);
  if (!(row.variance > 0)) return row;
  row.dof = welch_dof(measured, simulated);
  // z = ratio * t, so the residual / z that gives z back is se / ratio.
  const double t = row.t();
  const double ratio =
      std::abs(t) < 1e-8 ? normal_score(1e-9, row.dof) / 1e-9 : normal_score(t, row.dof) / t;
  row.noise_variance = row.variance / (ratio * ratio);
  return row;
}

ResidualSet assemble_residuals(const analysis::CsvTable& measured, const RunTable& verification) {
  measured.require_columns({"container", "observable"});
  std::vector<ObservableKey> keys;
  for (std::size_t r = 0; r < measured.row_count(); ++r) {
    ObservableKey k{measured.text(r, "container"), measured.text(r, "observable")};
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  ResidualSet set;
  for (const auto& k : keys) {
    const auto sim = verification.values(k.container, k.observable);
    if (sim.empty()) {
      set.not_simulated.push_back(k);
      continue;
    }
    if (sim.size() < 2) {
      throw InputError(verification.source, k.observable,
                       fmt::format("only one simulated replicate for container '{}': its "
                                   "spread (needed for the residual's variance) is unknown; "
                                   "run at least two",
                                   k.container));
    }
    // measured_target names the measured file when it has fewer than two replicates.
    const auto m = analysis::measured_target(measured, k.container, k.observable);
    ObservableResidual row =
        residual_of(k, m.unit, {m.target.mean, m.target.sd, m.target.n}, sample_stats(sim));
    if (!(row.variance > 0)) {
      throw InputError(verification.source, k.observable,
                       fmt::format("container '{}': every measured and simulated replicate is "
                                   "identical, so the residual has no noise scale",
                                   k.container));
    }
    set.rows.push_back(std::move(row));
  }
  if (set.rows.empty()) {
    throw InputError(verification.source, "",
                     fmt::format("no (container, observable) pair is both in {} and simulated "
                                 "here",
                                 measured.source()));
  }
  return set;
}

}  // namespace repose::discrepancy
