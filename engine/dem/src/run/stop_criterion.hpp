// When a run ends: at max_time, or once every insertion is done, every wall listed in
// clear_walls has risen above the heap, and the mean kinetic energy per clump has stayed below
// the rest threshold for the hold time.
#pragma once
#include <string>

#include "repose/solver/solver.hpp"

namespace repose {

class StopCriterion {
 public:
  explicit StopCriterion(const StopSpec& s) : s_(s) {}
  // Called at each time-series sample; returns the reason to stop, or "" to go on.
  std::string check(const Solver& solver, bool insertion_done);

  // What the last check() found, for the progress line: why the run has not stopped for rest.
  enum class Phase { kNoRestStop, kTooEarly, kWallsNotClear, kMoving, kResting };
  Phase phase() const { return phase_; }
  double rest_since() const { return rest_since_; }        // < 0: not at rest
  double mean_kinetic_energy() const { return mean_ke_; }  // J per clump, at the last check

 private:
  const StopSpec& s_;
  double rest_since_ = -1;
  double mean_ke_ = 0;
  Phase phase_ = Phase::kTooEarly;
};

// The progress line's words on when the run stops for rest, the criterion that ends most runs
// long before max_time: which condition it waits for and, once the heap is at rest, when it
// stops. `wall_per_sim_s`: wall seconds per simulated second lately (for the time left).
std::string rest_outlook(const StopSpec& s, StopCriterion::Phase phase, double time,
                         double rest_since, double mean_kinetic_energy, double wall_per_sim_s);

// The progress line's percentage and wall time left. Runs stop at rest, usually near half of
// max_time, so against max_time alone the bar would stall near 50 % and the time left would be
// twice the truth: with `expected_end` (the usual stop time, from earlier runs) both count
// against it, and past it the line says so and gives only the bound max_time sets.
struct ProgressEstimate {
  double percent = 0;
  double wall_left = 0;  // s; an upper bound when `at_most`
  bool at_most = false;
  std::string basis;  // what the percentage is of
};
ProgressEstimate estimate_progress(double time, double max_time, double expected_end,
                                   double wall_per_sim_s);

}  // namespace repose
