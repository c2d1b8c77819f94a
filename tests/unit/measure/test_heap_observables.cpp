// Discharged fraction, fill height and bulk density on constructed states with exact values, and
// beds that must give an error instead of an angle.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/measure/heap_statistics.hpp"
#include "repose/measure/measurement.hpp"
#include "repose/measure/measurement_error.hpp"
#include "synthetic_heap.hpp"

using namespace repose;
using namespace repose::measure;

namespace {

MeasureConfig box_config(nlohmann::json extra = nlohmann::json::object()) {
  nlohmann::json j{{"method", "slope"},
                   {"slope_direction", "+x"},
                   {"slice_y", 0.03},
                   {"baffle_x", 0.05},
                   {"profile_range", {0.0, 0.1}}};
  j.update(extra);
  return parse_measure_config(j, "test");
}

MeasureConfig cylinder_config(nlohmann::json extra = nlohmann::json::object()) {
  nlohmann::json j{{"method", "cone"}, {"axis", {0, 0}}};
  j.update(extra);
  return parse_measure_config(j, "test");
}

// A slope in the box as left after the baffle has lifted (45 mm high, 30 degrees).
ParticleState box_heap() {
  return synthetic::as_state(synthetic::rough_wedge(30, 0.045, 0.008, 0.1, 0.06, 1500, 5));
}

}  // namespace

TEST_CASE("discharged fraction is the mass beyond the baffle", "[measure]") {
  // Three 4 mm spheres behind the baffle, two 5 mm and one 3 mm beyond it: masses go as r^3.
  auto s = synthetic::as_state(
      {{Vec3(0.02, 0.03, 0.004), Vec3(0.03, 0.03, 0.004), Vec3(0.04, 0.03, 0.004),
        Vec3(0.07, 0.03, 0.005), Vec3(0.06, 0.02, 0.005), Vec3(0.08, 0.03, 0.003)},
       {0.004, 0.004, 0.004, 0.005, 0.005, 0.003}});
  const double beyond = 2 * 125.0 + 27.0, all = 3 * 64.0 + beyond;
  CHECK(discharged_fraction(s, 0.05, +1) == Approx(beyond / all).epsilon(1e-12));
  CHECK(discharged_fraction(s, 0.05, -1) == Approx(1 - beyond / all).epsilon(1e-12));
  // Whole measurement on a slope: the part of the wedge beyond x = 0.05.
  const auto heap = box_heap();
  const auto m = measure_state(heap, nullptr, box_config());
  double out = 0, total = 0;
  for (std::size_t i = 0; i < heap.clump_count(); ++i) {
    total += heap.clump_mass(i);
    if (heap.position[i].x() > 0.05) out += heap.clump_mass(i);
  }
  CHECK(m.at("discharged_fraction").value == Approx(out / total).epsilon(1e-12));
  CHECK(m.at("discharged_fraction").unit == "1");
  CHECK(std::abs(m.at("angle").value - 30) < 1.5);  // a 45 mm slope: noisy, see test_heap_angles
}

TEST_CASE("fill height and bulk density of a simple cubic bed are exact", "[measure]") {
  // 10 x 12 x 8 spheres of 2.5 mm fill the box's fill region 50 x 60 x 40 mm: the surface is the
  // tops of the top layer, 40 mm, and the bulk density the lattice's pi/6 of the solid's.
  const double r = 0.0025, rho = 1180;
  const auto bed = synthetic::as_state(synthetic::cubic_bed(r, 0, 0, 10, 12, 8), rho);
  for (double cell : {2 * r, r}) {
    auto c = box_config(
        {{"fill_region", {{"x", {0.0, 0.05}}, {"y", {0.0, 0.06}}}}, {"bin_width", cell}});
    const auto m = measure_state(box_heap(), &bed, c);
    CHECK(m.at("fill_height").value == Approx(0.04).epsilon(1e-12));
    CHECK(m.at("bulk_density").value == Approx(rho * M_PI / 6).epsilon(1e-12));
    CHECK(m.at("bulk_density").unit == "kg/m^3");
  }
  // Cylinder: the lattice spheres inside the 27 mm disc; the cells of the mean are the lattice's
  // columns, so the height is exact and the density is mass / (pi R^2 h) by count.
  const double rc = 0.0027;
  auto square = synthetic::cubic_bed(rc, -0.027, -0.027, 10, 10, 12);
  synthetic::SphereCloud disc;
  for (std::size_t i = 0; i < square.radii.size(); ++i)
    if (std::hypot(square.centres[i].x(), square.centres[i].y()) <= 0.027) {
      disc.centres.push_back(square.centres[i]);
      disc.radii.push_back(rc);
    }
  const auto fill = synthetic::as_state(disc, rho);
  const double h = 12 * 2 * rc;
  const double mass =
      static_cast<double>(disc.radii.size()) * rho * 4.0 / 3.0 * M_PI * rc * rc * rc;
  const auto cone = synthetic::as_state(synthetic::rough_cone(25, 0.045, 0.012, 8000, 11));
  auto c = cylinder_config(
      {{"fill_region", {{"center", {0.0, 0.0}}, {"radius", 0.027}}}, {"bin_width", 2 * rc}});
  const auto m = measure_state(cone, &fill, c);
  CHECK(m.at("fill_height").value == Approx(h).epsilon(1e-12));
  CHECK(m.at("bulk_density").value == Approx(mass / (M_PI * 0.027 * 0.027 * h)).epsilon(1e-12));
}

TEST_CASE("an empty slice, a flat bed or a single layer gives an error, not an angle",
          "[measure]") {
  // Spheres only far off the slice through the axis.
  const auto off =
      synthetic::as_state({{Vec3(0.0, 0.1, 0.004), Vec3(0.1, 0.1, 0.004)}, {0.004, 0.004}});
  CHECK_THROWS_WITH(measure_state(off, nullptr, cylinder_config()),
                    Catch::Contains("x slice") && Catch::Contains("no sphere lies in the slice"));

  // A level bed 30 mm deep: high enough, but no flank.
  const auto level_cyl =
      synthetic::as_state(synthetic::rough_flat_bed(0.03, -0.1, 0.1, -0.1, 0.1, 4000, 3));
  CHECK_THROWS_WITH(measure_state(level_cyl, nullptr, cylinder_config()),
                    Catch::Contains("no flank"));
  const auto level_box =
      synthetic::as_state(synthetic::rough_flat_bed(0.03, 0.005, 0.095, 0.005, 0.055, 800, 3));
  CHECK_THROWS_AS(measure_state(level_box, nullptr, box_config()), MeasurementError);
  CHECK_THROWS_WITH(measure_state(level_box, nullptr, box_config()), Catch::Contains("no flank"));

  // One layer of spheres on the floor (here a "kernel" is one sphere, so the layer is one kernel
  // size high): refused by default for having no flank, and as a flat bed when the heap must be
  // two kernel sizes high.
  const auto layer =
      synthetic::as_state(synthetic::rough_flat_bed(0.008, -0.1, 0.1, -0.1, 0.1, 0, 3));
  CHECK_THROWS_AS(measure_state(layer, nullptr, cylinder_config()), MeasurementError);
  auto two_kernels = cylinder_config();
  two_kernels.min_heap_kernels = 2;
  CHECK_THROWS_WITH(measure_state(layer, nullptr, two_kernels), Catch::Contains("flat bed"));
}

TEST_CASE("a slope that cannot be told from flat is refused", "[measure]") {
  // Crest, then a long plateau at half height with +-1 mm noise: the band finds a "flank" whose
  // fitted slope is zero within its error.
  Profile p;
  p.u0 = 0;
  p.bin_width = 0.002;
  for (int i = 0; i < 60; ++i) {
    p.height.push_back(i < 3 ? 0.04 : 0.02 + (i % 2 ? 0.001 : -0.001));
    p.occupied.push_back(true);
  }
  FlankOptions o;
  o.smoothing = 0.002;
  CHECK_THROWS_WITH(fit_flank(p, +1, o, "x+"), Catch::Contains("indistinguishable from a flat"));
  // The same plateau descending at 20 degrees is measured.
  for (int i = 3; i < 60; ++i)
    p.height[static_cast<std::size_t>(i)] -= std::tan(20 * M_PI / 180) * 0.002 * (i - 3) * 0.25;
  CHECK_NOTHROW(fit_flank(p, +1, o, "x+"));
}

TEST_CASE("a slope that runs into the far wall is fitted up to the wall margin", "[measure]") {
  // 22 degrees from 50 mm at the back wall: the surface meets the far wall 9.6 mm high, below
  // the band's 25 %, so the fit ends at the line's crossing; with a 15 mm margin at the wall.
  const auto heap =
      synthetic::as_state(synthetic::rough_wedge(22, 0.05, 0.008, 0.1, 0.06, 1500, 9));
  const auto m = measure_state(heap, nullptr, box_config({{"wall_margin", 0.015}}));
  const auto& f = m.flanks[0];
  INFO(f.angle_deg << " deg, u " << f.fit_u_range.first << ".." << f.fit_u_range.second);
  CHECK(f.fit_u_range.second <= 0.085 + 1e-12);  // the last bin wholly outside the margin
  CHECK(f.fit_u_range.second > 0.080);           // the margin, not the band, ends this fit
  CHECK(f.fit_u_range.first > 0.015);
  CHECK(std::abs(f.angle_deg - 22) < 1.5);  // a 100 mm box: ~0.3-0.6 degree scatter
  CHECK(m.at("discharged_fraction").value > 0.3);
}

TEST_CASE(
    "a partial measurement leaves out what a flank that cannot be measured carries, and "
    "only that",
    "[measure]") {
  const auto cone = synthetic::rough_cone(25, 0.045, 0.012, 8000, 7);
  // The y- flank cut away: no sphere reaches the y slice's slab (|x| <= 10 mm) beyond y = -3 mm.
  synthetic::SphereCloud cut;
  for (std::size_t i = 0; i < cone.radii.size(); ++i) {
    const auto& p = cone.centres[i];
    if (p.y() < -0.003 && std::abs(p.x()) < 0.016) continue;
    cut.centres.push_back(p);
    cut.radii.push_back(cone.radii[i]);
  }
  const auto full = measure_state(synthetic::as_state(cone), nullptr, cylinder_config());
  const auto state = synthetic::as_state(cut);
  CHECK_THROWS_WITH(measure_state(state, nullptr, cylinder_config()), Catch::Contains("y-"));

  const auto m = measure_state(state, nullptr, cylinder_config(), Unmeasurable::leave_out);
  REQUIRE(m.unmeasured.size() == 1);
  CHECK(m.unmeasured[0].field == "y-");
  CHECK(m.unmeasured[0].observables == std::vector<std::string>{"angle", "angle_y1"});
  CHECK(!m.unmeasured[0].reason.empty());
  CHECK(!m.unmeasured[0].profile.empty());  // kept, so the figure can show what was refused
  // The slice angle is the mean of all four flanks: with one missing there is none.
  CHECK_THROWS_AS(m.at("angle"), std::out_of_range);
  CHECK_THROWS_AS(m.at("angle_y1"), std::out_of_range);
  REQUIRE(m.flanks.size() == 3);
  for (const char* name : {"angle_x1", "angle_x2", "angle_y2"})
    CHECK(m.at(name).value == Approx(full.at(name).value).margin(0.5));
  for (const char* name : {"cone_angle", "heap_height", "heap_base_radius"})
    CHECK_NOTHROW(m.at(name));

  // Without the cut nothing is left out, and the two modes agree exactly.
  const auto whole =
      measure_state(synthetic::as_state(cone), nullptr, cylinder_config(), Unmeasurable::leave_out);
  CHECK(whole.unmeasured.empty());
  REQUIRE(whole.observables.size() == full.observables.size());
  for (std::size_t i = 0; i < full.observables.size(); ++i) {
    CHECK(whole.observables[i].name == full.observables[i].name);
    CHECK(whole.observables[i].value == full.observables[i].value);
  }
}

TEST_CASE("a partial measurement of a box with no flank keeps the heights and the discharge",
          "[measure]") {
  const auto level_box =
      synthetic::as_state(synthetic::rough_flat_bed(0.03, 0.005, 0.095, 0.005, 0.055, 800, 3));
  const auto m = measure_state(level_box, nullptr, box_config(), Unmeasurable::leave_out);
  REQUIRE(m.unmeasured.size() == 1);
  CHECK(m.unmeasured[0].field == "x+");
  CHECK(m.unmeasured[0].observables == std::vector<std::string>{"angle", "angle_se"});
  CHECK_THAT(m.unmeasured[0].reason, Catch::Contains("no flank"));
  CHECK(m.flanks.empty());
  CHECK_THROWS_AS(m.at("angle"), std::out_of_range);
  CHECK(m.at("heap_height").value == Approx(heap_height(level_box, 0)).epsilon(1e-12));
  CHECK(m.at("discharged_fraction").value ==
        Approx(discharged_fraction(level_box, 0.05, +1)).epsilon(1e-12));
}
