// Two-way analysis of variance with interaction, the factors being the distinct levels of x1
// (factor A) and x2 (factor B), as in the paper's Table 5.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "repose/analysis/quadratic_surface.hpp"

namespace repose::analysis {

struct AnovaRow {
  std::string source;
  int df = 0;
  double ss = 0;
  // Mean square is absent where df = 0 (and for the corrected total, as conventionally
  // printed); F and p need an error term with df > 0, i.e. replicated cells.
  std::optional<double> ms;
  std::optional<double> f;
  std::optional<double> p;
};

struct TwoWayAnova {
  int levels_a = 0;
  int levels_b = 0;
  int observations = 0;
  AnovaRow factor_a;
  AnovaRow factor_b;
  AnovaRow interaction;
  AnovaRow model;
  AnovaRow error;
  AnovaRow corrected_total;
};

// Every cell (level of A x level of B) must hold at least one observation; throws
// std::invalid_argument otherwise. Main effects are type II sums of squares (each main effect
// adjusted for the other, the interaction adjusted for both), which for a balanced design are
// the textbook sums of squares of level means, and stay order-independent when a failed run
// leaves a cell short.
TwoWayAnova two_way_anova(const std::vector<Observation>& data);

}  // namespace repose::analysis
