// Sensitivities of the observables from common-seed finite differences: for a parameter p
// stepped by delta_p from the base point, s_p = mean over replicates of
// (observable at base + delta_p) - (observable at base), the two runs of a pair sharing a seed
// so that most of the run-to-run noise cancels. s_p is the change one step makes, not a
// derivative: for a candidate effect the step is a plausible strength of the effect, so s_k is
// "what a plausible effect would do".
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/discrepancy/residual.hpp"
#include "repose/discrepancy/run_table.hpp"
#include "repose/error.hpp"

namespace repose::discrepancy {

inline constexpr const char* kBaseParameter = "base";
inline constexpr const char* kFiniteDifferenceMethod = "common-seed finite differences";
inline constexpr const char* kSurfaceMethod = "gradient of the fitted surface";

struct Sensitivity {
  std::string parameter;
  double delta = 0;
  Eigen::VectorXd change;  // per observable, in the residual's order
  Eigen::VectorXd standard_error;
  Eigen::VectorXi pairs;
  std::string method = kFiniteDifferenceMethod;
  // Set when an observable of the residual has fewer than two common-seed pairs (a probe's
  // measurement left it out, `repose measure --partial`): the sensitivity is unknown, and
  // `change` holds nothing for that observable. The InputError it would be, kept.
  std::optional<InputError> too_few_pairs;

  // A component is unresolved when |change| < 2 SE: the finite difference cannot tell it from
  // zero at about 95 % (with 1 SE a truly zero sensitivity would pass as resolved one time in
  // three).
  bool resolved(int i) const;
  bool any_resolved() const;
};

// One sensitivity per parameter other than "base", in order of first appearance. Throws
// InputError naming the file and the field when: there are no base rows for a container that
// a parameter was run in; base rows have a nonzero delta or repeat a (container, replicate);
// a parameter's delta is zero or not the same on every row; or a perturbed row has no base row
// with its (container, replicate) or its seed differs from that base row's. An observable of
// the residual with fewer than two common-seed pairs for a parameter sets its too_few_pairs.
std::vector<Sensitivity> finite_difference_sensitivities(const RunTable& runs,
                                                         const std::vector<ObservableKey>& keys);

struct SensitivitySplit {
  std::vector<Sensitivity> calibration;  // in the order of the names asked for
  std::vector<Sensitivity> candidates;   // everything else, in file order
  // Candidates whose sensitivity is unknown (too_few_pairs): not scored, not counted among the
  // candidates tested, and reported as such rather than guessed.
  std::vector<Sensitivity> unmeasured;
  // A candidate goes to `candidates` or, without enough pairs, to `unmeasured`.
  void add_candidate(Sensitivity s);
};

// Throws InputError naming `source` when a calibration parameter has no rows, and a calibration
// parameter's too_few_pairs: without mu_s, mu_r's sensitivities nothing can be refitted.
SensitivitySplit split_calibration(const std::vector<Sensitivity>& all,
                                   const std::vector<std::string>& calibration_names,
                                   const std::string& source);

Eigen::MatrixXd as_matrix(const std::vector<Sensitivity>& columns);

}  // namespace repose::discrepancy
