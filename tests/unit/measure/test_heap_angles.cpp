// Known angles recovered from synthetic rough heaps: a 25 degree cone (four slice flanks and the
// azimuth-averaged cone angle) and a 30 degree wedge measured by the box method.
//
// The heaps are taller than the paper's (160 mm) on purpose: the sphere-scale roughness alone
// scatters a slice angle by ~0.6 degree per flank on a 45 mm heap (20 seeds), which would hide a
// bias of a few tenths. On 160 mm flanks the scatter is ~0.08 degree per flank (cone angle
// ~0.01), so 0.3 degree tests the method, not the luck of one seed.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/measure/measurement.hpp"
#include "synthetic_heap.hpp"

using namespace repose::measure;

namespace {

constexpr double cone_height = 0.16, cone_angle = 25, crest_radius = 0.012;
constexpr double wedge_height = 0.16, wedge_angle = 30, wedge_length = 0.32;

MeasureConfig cylinder_config() {
  return parse_measure_config(nlohmann::json{{"method", "cone"}, {"axis", {0, 0}}}, "test");
}

MeasureConfig box_config() {
  return parse_measure_config(nlohmann::json{{"method", "slope"},
                                             {"slope_direction", "+x"},
                                             {"slice_y", 0.03},
                                             {"baffle_x", 0.05},
                                             {"profile_range", {0.0, wedge_length}}},
                              "test");
}

}  // namespace

TEST_CASE("25 degree rough cone: four slice flanks and the cone angle within 0.3 degrees",
          "[measure]") {
  const auto heap = synthetic::as_state(
      synthetic::rough_cone(cone_angle, cone_height, crest_radius, 100000, 2021));
  const auto m = measure_state(heap, nullptr, cylinder_config());
  REQUIRE(m.flanks.size() == 4);
  const char* names[] = {"x-", "x+", "y-", "y+"};
  for (int i = 0; i < 4; ++i) {
    const auto& f = m.flanks[static_cast<std::size_t>(i)];
    INFO(f.name << ": " << f.angle_deg << " deg, se " << f.angle_se_deg << ", " << f.points
                << " bins, u " << f.fit_u_range.first << ".." << f.fit_u_range.second);
    CHECK(f.name == names[i]);
    CHECK(std::abs(f.angle_deg - cone_angle) < 0.3);
    CHECK(f.r2 > 0.99);
    // The fit keeps off the rounded crest and the foot: it lies between 25 % and 75 % of the
    // height, i.e. |u| between 0.25 H / tan and 0.75 H / tan, give or take a kernel.
    CHECK(std::abs(f.fit_u_range.first) > 0.08);
    CHECK(std::abs(f.fit_u_range.second) > 0.08);
    CHECK(std::abs(f.fit_u_range.first) < 0.27);
    CHECK(std::abs(f.fit_u_range.second) < 0.27);
  }
  // The flank toward -u rises with u: the slope's sign tells the two sides apart.
  CHECK(m.flanks[0].slope > 0);
  CHECK(m.flanks[1].slope < 0);
  CHECK(std::abs(m.at("angle").value - cone_angle) < 0.3);
  REQUIRE(m.averaged);
  INFO("cone angle " << m.averaged->angle_deg << " over " << m.averaged->points << " bins");
  CHECK(std::abs(m.at("cone_angle").value - cone_angle) < 0.3);
  // No top lies above the rounded apex, H - tan * crest_radius / 2 = 157.2 mm, and with tops
  // within 1 mm of the surface the highest is less than 1 mm below it.
  const double apex = cone_height - std::tan(cone_angle * M_PI / 180) * crest_radius / 2;
  CHECK(m.at("heap_height").value <= apex);
  CHECK(m.at("heap_height").value > apex - 0.001);
  // The flank meets the floor at 343 mm; spheres there rest on the floor, one diameter high,
  // and the scattered foot beyond is lower on average: the base is the toe within a diameter.
  CHECK(std::abs(m.at("heap_base_radius").value - cone_height / std::tan(cone_angle * M_PI / 180)) <
        0.008);
}

TEST_CASE("30 degree rough wedge in the box: the slope angle within 0.3 degrees", "[measure]") {
  const auto heap = synthetic::as_state(
      synthetic::rough_wedge(wedge_angle, wedge_height, 0.008, wedge_length, 0.06, 6400, 2021));
  const auto m = measure_state(heap, nullptr, box_config());
  REQUIRE(m.flanks.size() == 1);
  const auto& f = m.flanks[0];
  INFO(f.name << ": " << f.angle_deg << " deg, se " << f.angle_se_deg << ", " << f.points
              << " bins, u " << f.fit_u_range.first << ".." << f.fit_u_range.second);
  CHECK(f.name == "x+");
  CHECK(std::abs(m.at("angle").value - wedge_angle) < 0.3);
  CHECK(f.slope < 0);
  // Between 25 % and 75 % of the height: x from 0.25 H / tan 30 = 69 mm to 0.75 H / tan 30 =
  // 208 mm, the crest's rounding (x < 8 mm) and the foot (x > 277 mm) well outside.
  CHECK(f.fit_u_range.first == Approx(0.069).margin(0.008));
  CHECK(f.fit_u_range.second == Approx(0.208).margin(0.008));
}
