#include "repose/shapes/voxel_grid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace repose::shapes {

size_t VoxelGrid::count_inside() const {
  size_t n = 0;
  for (char c : inside) n += c != 0;
  return n;
}

VoxelGrid voxelize(const Solid& solid, double h, double pad, double phase) {
  if (!(h > 0)) throw std::invalid_argument("voxelize: spacing must be positive");
  const Box b = solid.bounds();
  VoxelGrid g;
  g.h = h;
  const Vec3 lo = b.lo - Vec3::Constant(pad);
  const Vec3 ext = b.size() + Vec3::Constant(2 * pad);
  g.origin = lo + Vec3::Constant(phase * h);
  g.nx = int(std::ceil(ext.x() / h)) + 1;
  g.ny = int(std::ceil(ext.y() / h)) + 1;
  g.nz = int(std::ceil(ext.z() / h)) + 1;
  if (double(g.nx) * g.ny * g.nz > 2e8) throw std::invalid_argument("voxelize: grid too large");
  g.inside.assign(size_t(g.nx) * g.ny * g.nz, 0);
  std::vector<double> z(g.nz);
  for (int k = 0; k < g.nz; ++k) z[k] = g.origin.z() + k * h;
  std::vector<char> col;
  for (int i = 0; i < g.nx; ++i)
    for (int j = 0; j < g.ny; ++j) {
      const Vec3 c = g.center(i, j, 0);
      solid.column(c.x(), c.y(), z, col);
      std::copy(col.begin(), col.end(), g.inside.begin() + g.index(i, j, 0));
    }
  return g;
}

namespace {
// 1-D squared distance transform of f (lower envelope of parabolas), in place, unit spacing;
// feat carries along which outside voxel each value came from.
void dt1d(std::vector<double>& f, std::vector<size_t>& feat, std::vector<double>& d,
          std::vector<size_t>& fd, std::vector<int>& v, std::vector<double>& zb) {
  const int n = int(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  zb[0] = -inf;
  zb[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == inf) continue;
    if (f[v[k]] == inf) {  // envelope so far is empty
      v[k] = q;
      continue;
    }
    double s;
    while (true) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
      if (s <= zb[k] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[k] = q;
    zb[k] = s;
    zb[k + 1] = inf;
  }
  if (f[v[0]] == inf) return;  // nothing finite on this line
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (zb[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
    fd[q] = feat[v[k]];
  }
  f = d;
  feat = fd;
}
}  // namespace

std::vector<size_t> nearest_outside(const VoxelGrid& g) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> sq(g.inside.size());
  std::vector<size_t> feature(g.inside.size());
  for (size_t n = 0; n < sq.size(); ++n) {
    sq[n] = g.inside[n] ? inf : 0.0;
    feature[n] = n;
  }
  const int dims[3] = {g.nx, g.ny, g.nz};
  const size_t strides[3] = {size_t(g.ny) * g.nz, size_t(g.nz), 1};
  for (int axis = 0; axis < 3; ++axis) {
    const int n = dims[axis];
    std::vector<double> f(n), d(n, inf), zb(n + 1);
    std::vector<size_t> ft(n), fd(n);
    std::vector<int> v(n);
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int p = 0; p < dims[a1]; ++p)
      for (int q = 0; q < dims[a2]; ++q) {
        const size_t base = p * strides[a1] + q * strides[a2];
        for (int t = 0; t < n; ++t) {
          f[t] = sq[base + t * strides[axis]];
          ft[t] = feature[base + t * strides[axis]];
        }
        std::fill(d.begin(), d.end(), inf);
        dt1d(f, ft, d, fd, v, zb);
        for (int t = 0; t < n; ++t) {
          sq[base + t * strides[axis]] = f[t];
          feature[base + t * strides[axis]] = ft[t];
        }
      }
  }
  return feature;
}

std::vector<float> inside_distance(const VoxelGrid& g) {
  const std::vector<size_t> near = nearest_outside(g);
  std::vector<float> out(near.size(), 0.0f);
  for (int i = 0; i < g.nx; ++i)
    for (int j = 0; j < g.ny; ++j)
      for (int k = 0; k < g.nz; ++k) {
        const size_t n = g.index(i, j, k), m = near[n];
        if (!g.inside[n]) continue;
        const int mi = int(m / (size_t(g.ny) * g.nz)), mj = int(m / g.nz % g.ny),
                  mk = int(m % g.nz);
        out[n] = float((g.center(i, j, k) - g.center(mi, mj, mk)).norm());
      }
  return out;
}

}  // namespace repose::shapes
