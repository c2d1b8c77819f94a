#include "repose/discrepancy/null_distribution.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "repose/discrepancy/projection.hpp"

namespace repose::discrepancy {
namespace {

struct RngDeleter {
  void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};

// One side's sample mean and sample variance of the mean, drawn as normal data would give them.
struct SideDraw {
  double mean;
  double variance_of_mean;
};

SideDraw draw_side(gsl_rng* rng, const SampleStats& s) {
  const double sd = s.sd, n = static_cast<double>(s.n);
  const double mean = gsl_ran_gaussian(rng, sd / std::sqrt(n));
  const double variance = sd * sd * gsl_ran_chisq(rng, n - 1) / (n - 1);
  return {mean, variance / n};
}

}  // namespace

NullPValues null_p_values(const ResidualSet& set, const Eigen::MatrixXd& calibration,
                          const std::vector<CandidateSignature>& candidates,
                          const Attribution& observed, const NullDistributionOptions& options) {
  const auto n = static_cast<Eigen::Index>(set.rows.size());
  if (options.draws < 1) throw std::invalid_argument("null distribution: draws must be >= 1");
  if (calibration.rows() != n || observed.candidates.size() != candidates.size())
    throw std::invalid_argument("null distribution: sizes of J, candidates and attribution differ");
  for (const auto& c : candidates)
    if (c.change.size() != n)
      throw std::invalid_argument("null distribution: candidate '" + c.name +
                                  "' has the wrong size");

  std::unique_ptr<gsl_rng, RngDeleter> rng(gsl_rng_alloc(gsl_rng_mt19937));
  gsl_rng_set(rng.get(), options.seed);

  const std::size_t k_count = candidates.size();
  long base_exceed = 0;
  std::vector<long> candidate_exceed(k_count, 0);
  Eigen::VectorXd r(n), inverse_variance(n);
  for (int b = 0; b < options.draws; ++b) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& row = set.rows[static_cast<std::size_t>(i)];
      const SideDraw m = draw_side(rng.get(), row.measured),
                     s = draw_side(rng.get(), row.simulated);
      r[i] = m.mean - s.mean;
      // A side without spread (sd 0) stays without: the other side must carry the variance, as
      // it does in the data (assemble_residuals refuses a residual with none at all).
      inverse_variance[i] = 1.0 / (m.variance_of_mean + s.variance_of_mean);
    }
    const CalibrationProjection projection(inverse_variance.asDiagonal(), calibration);
    const Eigen::VectorXd pr = projection.unabsorbed(r);
    if (pr.squaredNorm() >= observed.base.chi_square) ++base_exceed;
    for (std::size_t k = 0; k < k_count; ++k) {
      const auto& t = observed.candidates[k].t;
      if (!t) continue;
      const Eigen::VectorXd ps = projection.unabsorbed(candidates[k].change);
      const double norm2 = ps.squaredNorm();
      const double projected = ps.dot(pr);
      const double t_draw = norm2 > 0 ? projected * projected / norm2 : 0.0;
      if (t_draw >= *t) ++candidate_exceed[k];
    }
  }
  const auto p = [&](long exceed) {
    return (1.0 + static_cast<double>(exceed)) / (1.0 + options.draws);
  };
  NullPValues out;
  out.draws = options.draws;
  if (observed.base.dof > 0) out.base = p(base_exceed);
  out.candidates.resize(k_count);
  for (std::size_t k = 0; k < k_count; ++k)
    if (observed.candidates[k].t) out.candidates[k] = p(candidate_exceed[k]);
  return out;
}

}  // namespace repose::discrepancy
