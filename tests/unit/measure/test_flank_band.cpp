// The fit band widens when a small or steep flank holds too few bins, and says so.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/measure/flank_fit.hpp"
#include "repose/measure/measurement_error.hpp"

using namespace repose::measure;

namespace {

// A 20 mm crest plateau of 10 bins, then a 45 degree flank falling 2 mm per 2 mm bin to the floor:
// between 25 % and 75 % of the height (5..15 mm) lie only the five bins 14, 12, 10, 8, 6 mm.
Profile steep_short_flank() {
  Profile p;
  p.bin_width = 0.002;
  for (int i = 0; i < 10; ++i) p.height.push_back(0.020);
  for (int i = 1; i <= 10; ++i) p.height.push_back(0.020 - 0.002 * i);
  for (int i = 0; i < 10; ++i) p.height.push_back(0);
  p.occupied.assign(p.height.size(), true);
  return p;
}

}  // namespace

TEST_CASE("a flank with too few bins in the band is fitted on a wider band, reported",
          "[measure]") {
  FlankOptions o;  // 25..75 %, min_points 6, widened 5 % a side up to 10..90 %
  const auto f = fit_flank(steep_short_flank(), +1, o, "x+");
  CHECK(f.band_widened);
  CHECK(f.fit_band.first == Approx(0.20));
  CHECK(f.fit_band.second == Approx(0.80));
  CHECK(f.points >= o.min_points);
  CHECK(f.angle_deg == Approx(45).margin(1e-9));
  CHECK(f.fit_z_range.first == Approx(0.004));
  CHECK(f.fit_z_range.second == Approx(0.016));
}

TEST_CASE("a flank that holds enough bins keeps the band asked for", "[measure]") {
  FlankOptions o;
  o.min_points = 5;
  const auto f = fit_flank(steep_short_flank(), +1, o, "x+");
  CHECK_FALSE(f.band_widened);
  CHECK(f.fit_band.first == Approx(0.25));
  CHECK(f.fit_band.second == Approx(0.75));
  CHECK(f.points == 5);
}

TEST_CASE("without room to widen, a short flank is an error naming the flank", "[measure]") {
  FlankOptions o;
  SECTION("widening switched off") {
    o.band_step = 0;
  }
  SECTION("limit equal to the band") {
    o.band_limit_low = 0.25;
    o.band_limit_high = 0.75;
  }
  SECTION("even the widest band is too short") {
    o.min_points = 12;
  }
  try {
    fit_flank(steep_short_flank(), +1, o, "x+");
    FAIL("a flank of too few bins was fitted");
  } catch (const MeasurementError& e) {
    CHECK(e.field() == "x+");
    CHECK_THAT(e.detail(),
               Catch::Contains("fewer than") && Catch::Contains("even with the band widened"));
  }
}

TEST_CASE("a band asked for wider than the limit is never narrowed", "[measure]") {
  FlankOptions o;
  o.band_low = 0.05;
  o.band_high = 0.95;
  o.min_points = 9;  // 1..19 mm holds exactly the nine bins 18, 16, ..., 2 mm
  const auto f = fit_flank(steep_short_flank(), +1, o, "x+");
  CHECK_FALSE(f.band_widened);
  CHECK(f.fit_band.first == Approx(0.05));
  CHECK(f.angle_deg == Approx(45).margin(1e-9));
}
