#include "repose/measure/heap_statistics.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "repose/measure/flank_fit.hpp"
#include "repose/measure/measurement_error.hpp"

namespace repose::measure {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) throw MeasurementError("", "", "the state holds no particles");
  auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

double median_kernel_size(const ParticleState& s) {
  std::vector<double> reach(s.clump_count(), 0.0);
  for (std::size_t i = 0; i < s.sphere_count(); ++i) {
    const auto c = static_cast<std::size_t>(s.sphere_clump[i]);
    reach[c] =
        std::max(reach[c], (s.sphere_position[i] - s.position[c]).norm() + s.sphere_radius[i]);
  }
  for (auto& r : reach) r *= 2;
  return median(reach);
}

double median_sphere_diameter(const ParticleState& s) {
  std::vector<double> d(s.sphere_radius);
  for (auto& x : d) x *= 2;
  return median(d);
}

double heap_height(const ParticleState& s, double floor_z) {
  if (s.sphere_count() == 0) throw MeasurementError("", "", "the state holds no spheres");
  double top = -INFINITY;
  for (std::size_t i = 0; i < s.sphere_count(); ++i)
    top = std::max(top, s.sphere_position[i].z() + s.sphere_radius[i]);
  return top - floor_z;
}

double base_radius(const Profile& radial, double threshold, double smoothing) {
  const int window = 2 * static_cast<int>(std::lround(smoothing / radial.bin_width / 2)) + 1;
  const auto sm = running_median(radial.height, window);
  const auto crest = static_cast<std::size_t>(std::max_element(sm.begin(), sm.end()) - sm.begin());
  if (sm.empty() || sm[crest] < threshold)
    throw MeasurementError("", "heap_base_radius", "the heap is lower than the base threshold");
  for (std::size_t i = crest + 1; i < sm.size(); ++i) {
    if (sm[i] >= threshold) continue;
    const double a = radial.centre(i - 1), b = radial.centre(i);
    const double t = (sm[i - 1] - threshold) / (sm[i - 1] - sm[i]);
    return a + t * (b - a);
  }
  throw MeasurementError("", "heap_base_radius",
                         fmt::format("the azimuth-averaged surface never drops below {:.4f} m "
                                     "above the floor",
                                     threshold));
}

double discharged_fraction(const ParticleState& s, double baffle_x, int sign) {
  double out = 0, all = 0;
  for (std::size_t i = 0; i < s.clump_count(); ++i) {
    const double m = s.clump_mass(i);
    all += m;
    if (sign * (s.position[i].x() - baffle_x) > 0) out += m;
  }
  if (!(all > 0)) throw MeasurementError("", "", "the state holds no mass");
  return out / all;
}

double total_mass(const ParticleState& s) {
  double m = 0;
  for (std::size_t i = 0; i < s.clump_count(); ++i) m += s.clump_mass(i);
  return m;
}

}  // namespace repose::measure
