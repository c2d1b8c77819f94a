#include "repose/measure/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "repose/measure/measurement_error.hpp"

namespace repose::measure {

namespace {

// Highest point of a sphere above a horizontal region whose nearest point is a horizontal
// distance d from the centre; -inf when the sphere does not reach over the region.
double top_over(double zc, double r, double d) {
  if (d >= r) return -INFINITY;
  return zc + std::sqrt(r * r - d * d);
}

double gap(double x, double lo, double hi) {
  return std::max({0.0, lo - x, x - hi});
}

Profile empty_profile(double u0, double w, std::size_t n) {
  Profile p;
  p.u0 = u0;
  p.bin_width = w;
  p.height.assign(n, -INFINITY);
  p.occupied.assign(n, false);
  return p;
}

void floor_empty_bins(Profile& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.occupied[i] = std::isfinite(p.height[i]);
    if (!p.occupied[i]) p.height[i] = 0;
  }
}

constexpr double two_pi = 2 * M_PI;

// Nearest horizontal distance from a point (polar rho, phi) to the annular sector
// ra <= rho <= rb, phi_s <= phi <= phi_s + width (width <= pi, or 2 pi for a whole annulus).
double distance_to_sector(double rho, double phi, double ra, double rb, double phi_s,
                          double width) {
  double off = std::fmod(phi - phi_s, two_pi);
  if (off < 0) off += two_pi;
  if (width >= two_pi || off <= width) return gap(rho, ra, rb);
  // Outside the angular range the nearest point lies on one of the two radial edges.
  const Vec2 p(rho * std::cos(phi), rho * std::sin(phi));
  double best = INFINITY;
  for (double psi : {phi_s, phi_s + width}) {
    const Vec2 e(std::cos(psi), std::sin(psi));
    const double t = std::clamp(p.dot(e), ra, rb);
    best = std::min(best, (p - t * e).norm());
  }
  return best;
}

}  // namespace

Profile slice_profile(const ParticleState& s, const SliceGeometry& g) {
  const Vec2 dir = g.direction.normalized();
  const Vec2 perp(-dir.y(), dir.x());
  const double half = g.thickness / 2;
  const double w = g.bin_width;

  struct Cut {
    double u, d_v, z, r;
  };
  std::vector<Cut> cuts;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < s.sphere_count(); ++i) {
    const Vec3& c = s.sphere_position[i];
    const double r = s.sphere_radius[i];
    const Vec2 rel(c.x() - g.origin.x(), c.y() - g.origin.y());
    const double d_v = std::max(0.0, std::abs(rel.dot(perp)) - half);
    if (d_v >= r) continue;
    const double u = rel.dot(dir);
    cuts.push_back({u, d_v, c.z(), r});
    lo = std::min(lo, u - r);
    hi = std::max(hi, u + r);
  }
  if (cuts.empty())
    throw MeasurementError(
        "", "", "no sphere lies in the slice (thickness " + std::to_string(g.thickness) + " m)");
  if (g.has_u_range) std::tie(lo, hi) = g.u_range;
  const double u0 = std::floor(lo / w) * w;
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((hi - u0) / w - 1e-9)));
  Profile p = empty_profile(u0, w, n);
  for (const auto& c : cuts) {
    const double r_in = std::sqrt(c.r * c.r - c.d_v * c.d_v);  // radius of the cut at the face
    const long first = std::max(0L, static_cast<long>(std::floor((c.u - r_in - u0) / w)));
    const long last =
        std::min(static_cast<long>(n) - 1, static_cast<long>(std::floor((c.u + r_in - u0) / w)));
    for (long b = first; b <= last; ++b) {
      const double a = u0 + static_cast<double>(b) * w;
      const double d = std::hypot(gap(c.u, a, a + w), c.d_v);
      p.height[static_cast<std::size_t>(b)] =
          std::max(p.height[static_cast<std::size_t>(b)], top_over(c.z, c.r, d) - g.floor_z);
    }
  }
  floor_empty_bins(p);
  return p;
}

Profile width_averaged_profile(const ParticleState& s, const SliceGeometry& g, double v0,
                               double v1) {
  if (!g.has_u_range)
    throw MeasurementError("", "width_range", "a width-averaged profile needs a profile_range");
  const int slabs = std::max(1, static_cast<int>(std::lround((v1 - v0) / g.thickness)));
  const double t = (v1 - v0) / slabs;
  const Vec2 dir = g.direction.normalized();
  const Vec2 perp(-dir.y(), dir.x());
  Profile mean;
  int reached = 0;
  for (int k = 0; k < slabs; ++k) {
    SliceGeometry slab = g;
    slab.thickness = t;
    slab.origin = g.origin + (v0 + (k + 0.5) * t) * perp;
    Profile p;
    try {
      p = slice_profile(s, slab);
    } catch (const MeasurementError&) {
      continue;  // an empty slab is floor everywhere: it adds zeros
    }
    if (reached++ == 0) {
      mean = p;
    } else {
      for (std::size_t i = 0; i < p.size(); ++i) {
        mean.height[i] += p.height[i];
        mean.occupied[i] = mean.occupied[i] || p.occupied[i];
      }
    }
  }
  if (reached == 0)
    throw MeasurementError("", "width_range", "no sphere lies in any slab across the width");
  for (auto& h : mean.height) h /= slabs;
  return mean;
}

Profile radial_profile(const ParticleState& s, const RadialGeometry& g) {
  if (s.sphere_count() == 0) throw MeasurementError("", "", "the state holds no spheres");
  const double w = g.bin_width;
  double hi = 0;
  for (std::size_t i = 0; i < s.sphere_count(); ++i) {
    const Vec3& c = s.sphere_position[i];
    hi = std::max(hi, std::hypot(c.x() - g.axis.x(), c.y() - g.axis.y()) + s.sphere_radius[i]);
  }
  const auto n = static_cast<std::size_t>(std::ceil(hi / w));
  std::vector<int> cells(n);
  std::vector<std::size_t> offset(n + 1, 0);
  for (std::size_t b = 0; b < n; ++b) {
    const double rho = (static_cast<double>(b) + 0.5) * w;
    cells[b] = std::max(1, static_cast<int>(std::lround(two_pi * rho / g.cell_arc)));
    offset[b + 1] = offset[b] + static_cast<std::size_t>(cells[b]);
  }
  std::vector<double> top(offset[n], -INFINITY);

  for (std::size_t i = 0; i < s.sphere_count(); ++i) {
    const Vec3& c = s.sphere_position[i];
    const double r = s.sphere_radius[i];
    const double rho = std::hypot(c.x() - g.axis.x(), c.y() - g.axis.y());
    const double phi = std::atan2(c.y() - g.axis.y(), c.x() - g.axis.x());
    // Points within r of the centre lie within this angle of phi (all angles near the axis).
    const double reach = rho > r ? std::asin(r / rho) : M_PI;
    const long first = std::max(0L, static_cast<long>(std::floor((rho - r) / w)));
    const long last =
        std::min(static_cast<long>(n) - 1, static_cast<long>(std::floor((rho + r) / w)));
    for (long b = first; b <= last; ++b) {
      const auto bu = static_cast<std::size_t>(b);
      const int m = cells[bu];
      const double width = two_pi / m;
      const double ra = static_cast<double>(b) * w, rb = ra + w;
      // Cells overlapping [phi - reach, phi + reach], visited once each.
      const long k_lo = static_cast<long>(std::floor((phi - reach) / width));
      const long k_hi = static_cast<long>(std::floor((phi + reach) / width));
      const long count = std::min<long>(m, k_hi - k_lo + 1);
      for (long j = 0; j < count; ++j) {
        const long k = ((k_lo + j) % m + m) % m;
        const double d =
            m == 1 ? gap(rho, ra, rb) : distance_to_sector(rho, phi, ra, rb, k * width, width);
        double& t = top[offset[bu] + static_cast<std::size_t>(k)];
        t = std::max(t, top_over(c.z(), r, d) - g.floor_z);
      }
    }
  }

  Profile p = empty_profile(0, w, n);
  for (std::size_t b = 0; b < n; ++b) {
    double sum = 0;
    bool any = false;
    for (std::size_t k = offset[b]; k < offset[b + 1]; ++k) {
      if (std::isfinite(top[k])) {
        sum += top[k];
        any = true;
      }
    }
    p.height[b] = any ? sum / cells[b] : -INFINITY;
  }
  floor_empty_bins(p);
  return p;
}

double mean_surface_height(const ParticleState& s, const FillRegion& region, double floor_z,
                           double cell) {
  const double x0 = region.disc ? region.centre.x() - region.radius : region.x0;
  const double x1 = region.disc ? region.centre.x() + region.radius : region.x1;
  const double y0 = region.disc ? region.centre.y() - region.radius : region.y0;
  const double y1 = region.disc ? region.centre.y() + region.radius : region.y1;
  const int nx = std::max(1, static_cast<int>(std::lround((x1 - x0) / cell)));
  const int ny = std::max(1, static_cast<int>(std::lround((y1 - y0) / cell)));
  const double hx = (x1 - x0) / nx, hy = (y1 - y0) / ny;
  std::vector<double> top(static_cast<std::size_t>(nx) * ny, -INFINITY);
  for (std::size_t i = 0; i < s.sphere_count(); ++i) {
    const Vec3& c = s.sphere_position[i];
    const double r = s.sphere_radius[i];
    const int i0 = std::max(0, static_cast<int>(std::floor((c.x() - r - x0) / hx)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((c.x() + r - x0) / hx)));
    const int j0 = std::max(0, static_cast<int>(std::floor((c.y() - r - y0) / hy)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((c.y() + r - y0) / hy)));
    for (int a = i0; a <= i1; ++a)
      for (int b = j0; b <= j1; ++b) {
        const double d = std::hypot(gap(c.x(), x0 + a * hx, x0 + (a + 1) * hx),
                                    gap(c.y(), y0 + b * hy, y0 + (b + 1) * hy));
        double& t = top[static_cast<std::size_t>(a) * ny + b];
        t = std::max(t, top_over(c.z(), r, d) - floor_z);
      }
  }
  double sum = 0;
  int used = 0;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b) {
      const Vec2 mid(x0 + (a + 0.5) * hx, y0 + (b + 0.5) * hy);
      if (region.disc && (mid - region.centre).norm() > region.radius) continue;
      const double t = top[static_cast<std::size_t>(a) * ny + b];
      sum += std::isfinite(t) ? t : 0.0;
      ++used;
    }
  if (used == 0) throw MeasurementError("", "fill_region", "the fill region holds no cell");
  return sum / used;
}

}  // namespace repose::measure
