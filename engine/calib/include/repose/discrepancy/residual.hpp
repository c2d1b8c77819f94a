// The verification residual, observable by observable: measured mean minus the mean of the
// simulations at the calibrated root, for every (container, observable) that both the
// variety's measured data and the verification runs have.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/analysis/csv_table.hpp"
#include "repose/analysis/sample_stats.hpp"
#include "repose/discrepancy/run_table.hpp"

namespace repose::discrepancy {

struct ObservableKey {
  std::string container;
  std::string observable;
  bool operator==(const ObservableKey& o) const {
    return container == o.container && observable == o.observable;
  }
};

using analysis::sample_stats;
using analysis::SampleStats;

struct ObservableResidual {
  ObservableKey key;
  std::string unit;  // from the measured data
  SampleStats measured;
  SampleStats simulated;
  double residual = 0;  // measured.mean - simulated.mean
  double variance = 0;  // measured sd^2 / n + simulated sd^2 / n
  // Welch-Satterthwaite degrees of freedom of that variance: with 3-5 replicates a side the
  // sample sds are themselves noisy, and t = residual / se has heavy tails.
  double dof = 0;
  // The variance of a normal residual that is as surprising as t on `dof` degrees of freedom:
  // (residual / z)^2 with z the normal score of t's two-sided p. It makes z, and chi^2 at the
  // root (nothing refitted), exact per observable: one sd that came out small by chance (an sd
  // of 4 replicates is a third of the true one about one time in twenty) made a plain z of 5.
  // It is not a weight: it depends on the residual itself, so a refit weighted by it would
  // down-weight exactly the observables whose residual is large (null_distribution.hpp).
  double noise_variance = 0;
  double standard_error() const;        // sqrt(variance)
  double t() const;                     // residual / standard error
  double noise_standard_error() const;  // sqrt(noise_variance)
  double z() const;                     // residual / noise standard error
};

// Welch-Satterthwaite degrees of freedom of a / 1 + b / 1 with a = s1^2 / n1, b = s2^2 / n2.
double welch_dof(const SampleStats& first, const SampleStats& second);

// The normal score with the same two-sided tail probability as t on dof degrees of freedom,
// with t's sign. At t = 0 it is 0; small |t| scale by f_t(0) / phi(0).
double normal_score(double t, double dof);

struct ResidualSet {
  std::vector<ObservableResidual> rows;
  // Measured but not simulated at verification: listed so that nothing is dropped silently.
  std::vector<ObservableKey> not_simulated;

  Eigen::VectorXd residuals() const;
  Eigen::VectorXd variances() const;  // Var r, the Welch variances
  // Sum of z^2: chi^2 at the root with each observable's small-sample correction.
  double normal_score_chi_square() const;
  // The fits' weights, diag(1 / Var r): the estimated inverse covariance, the same whatever the
  // residual's value (the refit's p-values account for its noise by bootstrap). Diagonal:
  // observables are treated as independent,
  // because a handful of replicates cannot estimate a 6x6 covariance per container (the
  // sample covariance would be singular), and measured observables are often different
  // specimens.
  Eigen::MatrixXd weights() const;
};

// One observable's residual from its two samples: variance, Welch dof, noise variance. A
// residual without variance (every replicate identical on both sides) is returned with zero
// noise fields; assemble_residuals refuses it.
ObservableResidual residual_of(ObservableKey key, std::string unit, const SampleStats& measured,
                               const SampleStats& simulated);

// Pairs in the measured table's order of first appearance. Throws InputError naming the file
// and the observable when a pair has fewer than two replicates on either side (its variance
// would be unknown), when its variance is zero (every replicate identical on both sides), or
// when no pair is shared at all.
ResidualSet assemble_residuals(const analysis::CsvTable& measured, const RunTable& verification);

}  // namespace repose::discrepancy
