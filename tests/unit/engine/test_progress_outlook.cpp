// The progress line's outlook on the rest stop: runs end at rest well before max_time, and the
// line says so, with what the criterion still waits for and, at rest, when the run stops.
#include <catch2/catch.hpp>

#include "run/stop_criterion.hpp"

using repose::rest_outlook;
using P = repose::StopCriterion::Phase;

TEST_CASE("progress outlook names the rest stop and, at rest, when it comes", "[engine][run]") {
  repose::StopSpec s;
  s.max_time = 7.0;
  s.min_time = 1.15;
  s.rest_kinetic_energy = 1e-9;
  s.rest_hold = 0.1;
  CHECK_THAT(rest_outlook(s, P::kTooEarly, 0.5, -1, 0, 30),
             Catch::Contains("stops at rest") && Catch::Contains("not before t = 1.15 s") &&
                 Catch::Contains("usually well before max_time"));
  CHECK_THAT(rest_outlook(s, P::kWallsNotClear, 1.5, -1, 0, 30),
             Catch::Contains("once the lifted walls clear the heap"));
  CHECK_THAT(rest_outlook(s, P::kMoving, 2.5, -1, 3.2e-7, 30),
             Catch::Contains("< 1e-09 J for 0.1 s") && Catch::Contains("now 3.2e-07 J"));
  // At rest since 3.35 s with a hold of 0.1 s: stops at 3.45 s, 0.05 s of simulation away,
  // at 30 wall s per simulated s: about 2 s.
  const std::string at_rest = rest_outlook(s, P::kResting, 3.40, 3.35, 5e-10, 30);
  CHECK_THAT(at_rest, Catch::Contains("at rest since t = 3.350 s") &&
                          Catch::Contains("stops at t = 3.450 s") &&
                          Catch::Contains("about 2s left"));
  CHECK(rest_outlook(s, P::kNoRestStop, 1, -1, 0, 30) == "no rest criterion: runs to max_time");
}

TEST_CASE("progress counts against the usual end when earlier runs tell it", "[engine][run]") {
  using repose::estimate_progress;
  // A run that usually stops at t = 3.5 s of max_time 7 s, 40 wall s per simulated s.
  auto p = estimate_progress(1.75, 7.0, 3.5, 40);
  CHECK(p.percent == Approx(50));
  CHECK(p.wall_left == Approx(70));
  CHECK_FALSE(p.at_most);
  CHECK_THAT(p.basis, Catch::Contains("usual end t = 3.50 s"));
  // Past the usual end: no percentage beyond 99, and only the bound max_time gives.
  p = estimate_progress(4.0, 7.0, 3.5, 40);
  CHECK(p.percent == Approx(99));
  CHECK(p.at_most);
  CHECK(p.wall_left == Approx(120));
  CHECK_THAT(p.basis, Catch::Contains("past the usual end"));
  // Nothing known: against max_time, said to be an upper bound.
  p = estimate_progress(1.75, 7.0, 0, 40);
  CHECK(p.percent == Approx(25));
  CHECK(p.at_most);
  CHECK(p.wall_left == Approx(210));
  CHECK_THAT(p.basis, Catch::Contains("no usual end known"));
  // An "usual end" at or beyond max_time says nothing max_time does not.
  CHECK(estimate_progress(1.0, 7.0, 9.0, 40).at_most);
}
