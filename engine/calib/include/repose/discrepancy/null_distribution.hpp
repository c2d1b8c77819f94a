// The null distribution of the refit's statistics, by parametric bootstrap
// (docs/discrepancy.md, "Statistics").
//
// The weights are estimated from 3-5 replicates a side, so r^T W P r is not chi^2(n - p) and
// T_k is not chi^2(1): their tails are heavier, by an amount that depends on each observable's
// replicate counts and on how its measured and simulated sds compare. The bootstrap draws what
// the data would look like with no model-form error: for every observable a measured and a
// simulated sample of the same sizes, normal with the estimated sds (only their means and
// sample sds are drawn: for normal data those are independent, N(0, s^2 / n) and
// s^2 chi^2(n - 1) / (n - 1)). Each draw re-estimates the weights and recomputes the
// statistics, so the p-values carry the weights' own noise. A residual that the calibration
// columns absorb does not change the statistics, so the null needs no offset of mu_s, mu_r.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "repose/discrepancy/attribution.hpp"
#include "repose/discrepancy/residual.hpp"

namespace repose::discrepancy {

struct NullDistributionOptions {
  int draws = 4000;  // p is resolved to 1 / (draws + 1); alpha / K is ~0.007 with seven candidates
  std::uint64_t seed = 20211;  // fixed: the same inputs give the same p-values
};

struct NullPValues {
  int draws = 0;
  std::optional<double> base;                     // of attribution.base.chi_square
  std::vector<std::optional<double>> candidates;  // of each candidate's T; none where none
};

// p = (1 + draws at least as large as the observed statistic) / (1 + draws). `observed` is the
// attribution made with `set.weights()` and `calibration` (its candidates in the order of
// `candidates`). Throws std::invalid_argument for mismatched sizes or draws < 1.
NullPValues null_p_values(const ResidualSet& set, const Eigen::MatrixXd& calibration,
                          const std::vector<CandidateSignature>& candidates,
                          const Attribution& observed, const NullDistributionOptions& options = {});

}  // namespace repose::discrepancy
