// The small-sample correction of the residuals: Welch-Satterthwaite degrees of freedom and the
// normal score of Welch's t, checked against their definitions and the limits they must meet.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <gsl/gsl_cdf.h>

#include "repose/discrepancy/residual.hpp"

using namespace repose::discrepancy;

TEST_CASE("Welch degrees of freedom: equal sides, one side exact, the textbook formula",
          "[discrepancy]") {
  // Equal variances and counts: (2a)^2 / (2 a^2 / (n - 1)) = 2 (n - 1).
  CHECK(welch_dof({0, 1.0, 4}, {0, 1.0, 4}) == Approx(6.0));
  // A side without spread adds nothing: the other side's n - 1 is left.
  CHECK(welch_dof({0, 0.0, 4}, {0, 2.0, 3}) == Approx(2.0));
  // The loop test's null case at its cylinder fill height: sd 0.2 mm over 4, 0.4 mm over 3.
  const double a = 0.0002 * 0.0002 / 4, b = 0.0004 * 0.0004 / 3;
  CHECK(welch_dof({0, 0.0002, 4}, {0, 0.0004, 3}) ==
        Approx((a + b) * (a + b) / (a * a / 3 + b * b / 2)));
}

TEST_CASE("Normal score of t: same two-sided p, sign kept, finite far out", "[discrepancy]") {
  for (double dof : {2.5, 3.0, 10.0, 100.0}) {
    for (double t : {0.5, 2.0, 5.01, -3.0}) {
      INFO("t " << t << " dof " << dof);
      const double z = normal_score(t, dof);
      CHECK(std::signbit(z) == std::signbit(t));
      CHECK(gsl_cdf_ugaussian_Q(std::abs(z)) ==
            Approx(gsl_cdf_tdist_Q(std::abs(t), dof)).epsilon(1e-9));
      CHECK(std::abs(z) < std::abs(t));  // t's tails are heavier
    }
  }
  // Infinitely many degrees of freedom: t is already normal.
  CHECK(normal_score(2.7, std::numeric_limits<double>::infinity()) == 2.7);
  // Near zero: linear with slope f_t(0) / phi(0), and exactly 0 at 0.
  CHECK(normal_score(0.0, 3.0) == 0.0);
  CHECK(normal_score(1e-10, 3.0) / 1e-10 == Approx(normal_score(1e-3, 3.0) / 1e-3).epsilon(1e-5));
  // A far tail stays finite and ordered (a 1 - p form would round to 1 and give infinity).
  const double far = normal_score(1e4, 3.0), farther = normal_score(1e5, 3.0);
  CHECK(std::isfinite(far));
  CHECK(farther > far);
  // The case that made the null test's false positive: t = 5.01 on ~2.8 dof is z ~ 2.4.
  CHECK(normal_score(5.01, 2.77) == Approx(2.4).margin(0.15));
}
