#include "repose/shapes/sphere_fill.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "repose/shapes/voxel_grid.hpp"

namespace repose::shapes {
namespace {

struct Candidate {
  int i, j, k;
  double radius;
};

// Calls fn(voxel index) for every voxel of g whose centre lies within r of center (which need
// not be a voxel centre: the evaluation grid is another lattice).
template <class Fn>
void for_each_voxel_in(const VoxelGrid& g, const Vec3& center, double r, Fn fn) {
  const Vec3 rel = (center - g.origin) / g.h;
  const double rr = r / g.h, rr2 = rr * rr;
  const int i0 = std::max(0, int(std::ceil(rel.x() - rr))),
            i1 = std::min(g.nx - 1, int(rel.x() + rr));
  const int j0 = std::max(0, int(std::ceil(rel.y() - rr))),
            j1 = std::min(g.ny - 1, int(rel.y() + rr));
  const int k0 = std::max(0, int(std::ceil(rel.z() - rr))),
            k1 = std::min(g.nz - 1, int(rel.z() + rr));
  for (int i = i0; i <= i1; ++i) {
    const double dx = i - rel.x();
    for (int j = j0; j <= j1; ++j) {
      const double dy = j - rel.y(), rem = rr2 - dx * dx - dy * dy;
      if (rem < 0) continue;
      const double half = std::sqrt(rem);
      const int ka = std::max(k0, int(std::ceil(rel.z() - half)));
      const int kb = std::min(k1, int(std::floor(rel.z() + half)));
      for (int k = ka; k <= kb; ++k) fn(g.index(i, j, k));
    }
  }
}

}  // namespace

FillResult fill_with_spheres(const Solid& solid, const FillOptions& o) {
  if (o.spheres < 1) throw std::invalid_argument("fill_with_spheres: need at least one sphere");
  if (o.resolution < 4) throw std::invalid_argument("fill_with_spheres: resolution below 4");
  if (o.radius_growth.empty() ||
      *std::min_element(o.radius_growth.begin(), o.radius_growth.end()) < 0)
    throw std::invalid_argument("fill_with_spheres: radius growth must be >= 0");
  const Box box = solid.bounds();
  const double smallest = box.size().minCoeff();
  const double h = smallest / o.resolution;
  const double rmin = o.min_radius > 0 ? o.min_radius : 0.1 * smallest;
  const double gmax = *std::max_element(o.radius_growth.begin(), o.radius_growth.end());
  // A sphere reaches at most gmax * smallest (+ the half-voxel error of d) beyond the surface.
  const double pad = gmax * smallest + 3 * h;
  const VoxelGrid g = voxelize(solid, h, pad);
  const std::vector<size_t> near = nearest_outside(g);
  // Distance to the surface: bisect the segment to the nearest outside voxel centre for the
  // crossing, and the axis-parallel segments of the same length on that side; each crossing
  // bounds the distance from above, the smallest is kept. The voxel distance alone is off by up
  // to half a voxel, 2 % of a 4 mm thickness at 24 voxels, on each face.
  auto crossing = [&](const Vec3& a, const Vec3& b) {
    double lo = 0, hi = 1;
    for (int it = 0; it < 24; ++it) {
      const double mid = 0.5 * (lo + hi);
      (solid.contains(a + mid * (b - a)) ? lo : hi) = mid;
    }
    return lo * (b - a).norm();
  };
  auto surface_distance = [&](int i, int j, int k) {
    const size_t m = near[g.index(i, j, k)];
    const Vec3 a = g.center(i, j, k);
    const Vec3 b = g.center(int(m / (size_t(g.ny) * g.nz)), int(m / g.nz % g.ny), int(m % g.nz));
    const Vec3 dir = b - a;
    double d = crossing(a, b);
    for (int ax = 0; ax < 3; ++ax) {
      if (dir[ax] == 0) continue;
      Vec3 e = Vec3::Zero();
      e[ax] = dir[ax] > 0 ? dir.norm() : -dir.norm();
      if (!solid.contains(a + e)) d = std::min(d, crossing(a, a + e));
    }
    return d;
  };
  std::vector<Candidate> cand;
  for (int i = 0; i < g.nx; ++i)
    for (int j = 0; j < g.ny; ++j)
      for (int k = 0; k < g.nz; ++k) {
        if (!g.inside[g.index(i, j, k)]) continue;
        const double d = surface_distance(i, j, k);
        for (double gr : o.radius_growth)
          if (d + gr * smallest >= rmin) cand.push_back({i, j, k, d + gr * smallest});
      }
  if (cand.empty())
    throw std::invalid_argument("fill_with_spheres: the solid is thinner than 2 x min_radius");

  std::vector<char> covered(g.inside.size(), 0);
  auto gain = [&](const Candidate& c) {
    double in = 0, out = 0;
    for_each_voxel_in(g, g.center(c.i, c.j, c.k), c.radius, [&](size_t n) {
      if (!g.inside[n])
        out += 1;
      else if (!covered[n])
        in += 1;
    });
    return in - o.outside_weight * out;
  };
  std::vector<double> initial(cand.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (long n = 0; n < long(cand.size()); ++n) initial[n] = gain(cand[n]);

  using Entry = std::pair<double, long>;  // (score bound, -index): ties go to the lower index
  std::priority_queue<Entry> queue;
  for (long n = 0; n < long(cand.size()); ++n) queue.push({initial[n], -n});

  FillResult result;
  while (int(result.spheres.size()) < o.spheres && !queue.empty()) {
    auto [bound, neg] = queue.top();
    queue.pop();
    const Candidate& c = cand[-neg];
    const double now = gain(c);
    if (!queue.empty() && now < queue.top().first) {
      queue.push({now, neg});
      continue;
    }
    if (now <= 0) break;  // no sphere left that improves the fit
    result.spheres.push_back({g.center(c.i, c.j, c.k), c.radius});
    for_each_voxel_in(g, g.center(c.i, c.j, c.k), c.radius, [&](size_t n) { covered[n] = 1; });
  }
  result.report = evaluate_fill(solid, result.spheres, 0.7 * h);
  result.report.fill_spacing = h;
  result.report.requested = o.spheres;
  return result;
}

FillReport evaluate_fill(const Solid& solid, const std::vector<Sphere>& spheres, double h) {
  if (spheres.empty()) throw std::invalid_argument("evaluate_fill: no spheres");
  const Box box = solid.bounds();
  Vec3 lo = spheres[0].center, hi = lo;
  for (const auto& s : spheres) {
    lo = lo.cwiseMin(s.center - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.center + Vec3::Constant(s.radius));
  }
  const double beyond = std::max({0.0, (box.lo - lo).maxCoeff(), (hi - box.hi).maxCoeff()});
  // Phase 0.25: the evaluation lattice never coincides with the fill lattice (phase 0.5).
  const VoxelGrid g = voxelize(solid, h, beyond + 2 * h, 0.25);
  std::vector<char> in_union(g.inside.size(), 0);
  for (const auto& s : spheres)
    for_each_voxel_in(g, s.center, s.radius, [&](size_t n) { in_union[n] = 1; });
  size_t inside = 0, covered_in = 0, covered_out = 0;
  for (size_t n = 0; n < g.inside.size(); ++n) {
    inside += g.inside[n] != 0;
    covered_in += g.inside[n] && in_union[n];
    covered_out += !g.inside[n] && in_union[n];
  }
  FillReport r;
  r.eval_spacing = h;
  r.solid_voxel_volume = double(inside) * h * h * h;
  const auto exact = solid.exact_volume();
  r.solid_volume_exact = exact.has_value();
  r.solid_volume = exact ? *exact : r.solid_voxel_volume;
  r.union_volume = union_mass_properties(spheres, 1.0).volume;
  r.volume_error = r.union_volume / r.solid_volume - 1;
  r.covered_fraction = inside ? double(covered_in) / inside : 0;
  r.outside_fraction = double(covered_out) / std::max<size_t>(1, covered_in + covered_out);
  r.extent = hi - lo;
  r.requested = int(spheres.size());
  return r;
}

double scale_to_volume(std::vector<Sphere>& spheres, double target_volume) {
  if (!(target_volume > 0)) throw std::invalid_argument("scale_to_volume: target must be > 0");
  const double v = union_mass_properties(spheres, 1.0).volume;
  const double s = std::cbrt(target_volume / v);
  for (auto& sp : spheres) {
    sp.center *= s;
    sp.radius *= s;
  }
  return s;
}

}  // namespace repose::shapes
