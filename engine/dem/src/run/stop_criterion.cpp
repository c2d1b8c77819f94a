#include "run/stop_criterion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace repose {

std::string StopCriterion::check(const Solver& solver, bool insertion_done) {
  const double t = solver.time();
  if (t >= s_.max_time) return "max_time";
  if (s_.rest_kinetic_energy <= 0 || !insertion_done || t < s_.min_time) {
    rest_since_ = -1;
    phase_ = s_.rest_kinetic_energy <= 0 ? Phase::kNoRestStop : Phase::kTooEarly;
    return "";
  }
  double top = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < solver.sphere_count(); ++k)
    top = std::max(top, solver.sphere_position(k).z() + solver.sphere_radius(k));
  for (int w : s_.clear_walls) {
    if (solver.spec().walls[w].lowest_z(solver.wall_displacement(w)) <= top) {
      rest_since_ = -1;
      phase_ = Phase::kWallsNotClear;
      return "";
    }
  }
  const auto e = solver.energies();
  const double mean = (e.translational + e.rotational) / std::max(1, solver.clump_count());
  mean_ke_ = mean;
  if (mean >= s_.rest_kinetic_energy) {
    rest_since_ = -1;
    phase_ = Phase::kMoving;
    return "";
  }
  if (rest_since_ < 0) rest_since_ = t;
  phase_ = Phase::kResting;
  return t - rest_since_ >= s_.rest_hold ? "at_rest" : "";
}

ProgressEstimate estimate_progress(double time, double max_time, double expected_end,
                                   double wall_per_sim_s) {
  ProgressEstimate p;
  if (expected_end > 0 && expected_end < max_time && time < expected_end) {
    p.percent = 100 * time / expected_end;
    p.wall_left = (expected_end - time) * wall_per_sim_s;
    p.basis = fmt::format("of the usual end t = {:.2f} s", expected_end);
  } else if (expected_end > 0 && expected_end < max_time) {
    p.percent = 99;
    p.wall_left = (max_time - time) * wall_per_sim_s;
    p.at_most = true;
    p.basis =
        fmt::format("past the usual end t = {:.2f} s; max_time {:.2f} s", expected_end, max_time);
  } else {
    p.percent = 100 * time / max_time;
    p.wall_left = (max_time - time) * wall_per_sim_s;
    p.at_most = true;
    p.basis = fmt::format("of max_time {:.2f} s; no usual end known", max_time);
  }
  return p;
}

std::string rest_outlook(const StopSpec& s, StopCriterion::Phase phase, double time,
                         double rest_since, double mean_kinetic_energy, double wall_per_sim_s) {
  using P = StopCriterion::Phase;
  const std::string rule =
      fmt::format("mean KE per clump < {:.3g} J for {:g} s", s.rest_kinetic_energy, s.rest_hold);
  switch (phase) {
    case P::kNoRestStop:
      return "no rest criterion: runs to max_time";
    case P::kTooEarly:
      return fmt::format("stops at rest ({}, not before t = {:g} s), usually well before max_time",
                         rule, s.min_time);
    case P::kWallsNotClear:
      return fmt::format(
          "stops at rest ({}) once the lifted walls clear the heap, usually well "
          "before max_time",
          rule);
    case P::kMoving:
      return fmt::format("stops at rest ({}; now {:.3g} J), usually well before max_time", rule,
                         mean_kinetic_energy);
    case P::kResting: {
      const double stop = std::min(rest_since + s.rest_hold, s.max_time);
      const double left = std::max(0.0, stop - time) * wall_per_sim_s;
      const long n = std::isfinite(left) ? std::lround(left) : -1;
      return fmt::format(
          "at rest since t = {:.3f} s: stops at t = {:.3f} s ({}) unless it moves "
          "again",
          rest_since, stop, n < 0 ? "?" : fmt::format("about {}s left", n));
    }
  }
  return "";
}

}  // namespace repose
