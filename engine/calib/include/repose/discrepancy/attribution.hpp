// Attribution of a residual to candidate effects (docs/discrepancy.md). r is the residual over the
// observables, W its inverse covariance, J the sensitivities to the calibration parameters,
// s_k those to candidate k (the change one plausible step of the effect makes).
//
// - Base model: the calibration parameters refitted (linearised), chi^2 = r^T W P r on
//   n - rank(J) dof; with J empty this is r^T W r on n dof (parameters held at the root).
// - Score: T_k = (s_k^T W P r)^2 / (s_k^T W P s_k), about chi^2(1) under "no effect k".
// - Identifiable: ||P s_k||_W >= 1, i.e. what the calibration cannot mimic of a plausible
//   effect is at least one standard deviation of the residual noise. Equivalently the
//   standard error of theta_k in the augmented fit, 1 / ||P s_k||_W, is at most one step.
//   (And ||P s_k||_W above rounding level relative to ||s_k||_W.)
// - Augmented model: r on [J, s_k] by weighted least squares; chi^2 = chi^2_base - T_k.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace repose::discrepancy {

struct LinearFit {
  Eigen::VectorXd coefficients;  // in steps of each column's delta
  Eigen::MatrixXd covariance;    // (X^T W X)^-1: W is taken as known
  double chi_square = 0;         // (r - X b)^T W (r - X b)
  int dof = 0;                   // n - parameters
  std::optional<double> p;       // upper tail of chi^2(dof); none at dof 0
  int parameters = 0;
  double aic = 0;                      // chi^2 + 2 parameters
  Eigen::VectorXd corrected_residual;  // r - X b
};

// Upper tail of chi^2 on dof degrees of freedom; none at dof <= 0.
std::optional<double> chi_square_p(double chi_square, int dof);

// Throws std::invalid_argument when X is rank-deficient (a coefficient would be undefined).
LinearFit weighted_least_squares(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                                 const Eigen::MatrixXd& design);

struct CandidateSignature {
  std::string name;
  Eigen::VectorXd change;
};

struct CandidateScore {
  std::string name;
  double unabsorbed_norm = 0;  // ||P s||_W
  double cosine = 0;           // W-cosine between s and span(J)
  bool identifiable = false;
  // Only for identifiable candidates: for the others P s is at noise level, and a score built
  // on it would be a ratio of two numbers that mean nothing.
  std::optional<double> t;
  std::optional<double> p;             // as made: the chi^2(1) tail of t (see null_draws)
  std::optional<double> p_chi_square;  // the chi^2(1) tail, kept when p is the bootstrap's
  std::optional<LinearFit> augmented;  // coefficients (calibration..., theta)
};

struct Attribution {
  int observables = 0;
  int calibration_parameters = 0;  // columns of J
  int calibration_rank = 0;
  double chi_square_at_root = 0;    // r^T W r, nothing refitted
  int dof_at_root = 0;              // n, less the parameters fitted to these data beforehand
  std::optional<double> p_at_root;  // against chi^2(dof_at_root)
  LinearFit base;                   // r on J
  std::vector<CandidateScore> candidates;
  // 0: base.p and the candidates' p are chi^2 tails, as attribute() makes them. Otherwise they
  // come from this many parametric bootstrap draws (null_distribution.hpp), and the chi^2
  // tails are kept beside them for comparison.
  int null_draws = 0;
  bool base_p_from_null_draws = false;  // false without calibration columns: nothing refitted
  std::optional<double> base_p_chi_square;
};

// Throws std::invalid_argument for mismatched sizes or a rank-deficient J.
Attribution attribute(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                      const Eigen::MatrixXd& calibration,
                      const std::vector<CandidateSignature>& candidates);

}  // namespace repose::discrepancy
