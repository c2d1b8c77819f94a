#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/core.h>

#include "repose/error.hpp"
#include "repose/shapes/mesh.hpp"

namespace repose::shapes {

MeshSolid::MeshSolid(TriangleMesh mesh, std::string source)
    : mesh_(std::move(mesh)), source_(std::move(source)) {
  if (mesh_.triangles.empty()) throw InputError(source_, "facet", "the mesh has no triangles");
  // Each undirected edge must be used by exactly two triangles; if they traverse it in opposite
  // directions everywhere, the orientation is consistent and the divergence volume is exact.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (count, direction sum)
  for (const auto& t : mesh_.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // collapsed sliver: no area
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      auto& c = edges[{std::min(a, b), std::max(a, b)}];
      c.first += 1;
      c.second += a < b ? 1 : -1;
    }
  }
  size_t open = 0, non_manifold = 0, flipped = 0;
  for (const auto& [key, c] : edges) {
    open += c.first == 1;
    non_manifold += c.first > 2;
    flipped += c.first == 2 && c.second != 0;
  }
  if (open || non_manifold)
    throw InputError(source_, "facet",
                     fmt::format("the mesh is not closed: {} edges belong to one triangle only, {} "
                                 "to more than two (of {} edges)",
                                 open, non_manifold, edges.size()));
  box_.lo = box_.hi = mesh_.vertices[mesh_.triangles[0][0]];
  for (const auto& t : mesh_.triangles)
    for (int v : t) {
      box_.lo = box_.lo.cwiseMin(mesh_.vertices[v]);
      box_.hi = box_.hi.cwiseMax(mesh_.vertices[v]);
    }
  // A closed but flat mesh (all vertices in a plane) encloses nothing: the voxel fill would
  // divide by its zero extent.
  const Vec3 extent = box_.size();
  for (int k = 0; k < 3; ++k)
    if (!(extent[k] > 0))
      throw InputError(source_, "facet",
                       fmt::format("the mesh is flat: its extent along {} is {}, it encloses no "
                                   "volume",
                                   "xyz"[k], extent[k]));
  if (flipped == 0) {
    double v6 = 0;
    for (const auto& t : mesh_.triangles)
      v6 += mesh_.vertices[t[0]].dot(mesh_.vertices[t[1]].cross(mesh_.vertices[t[2]]));
    volume_ = std::abs(v6) / 6;
  }
  const int nb = std::clamp(int(std::sqrt(mesh_.triangles.size() / 4.0)), 1, 128);
  bx_ = by_ = nb;
  bins_.assign(size_t(nb) * nb, {});
  const Vec3 ext = box_.size();
  for (int ti = 0; ti < int(mesh_.triangles.size()); ++ti) {
    const auto& t = mesh_.triangles[ti];
    Vec3 lo = mesh_.vertices[t[0]], hi = lo;
    for (int v : t) {
      lo = lo.cwiseMin(mesh_.vertices[v]);
      hi = hi.cwiseMax(mesh_.vertices[v]);
    }
    auto cell = [&](double v, double o, double e, int n) {
      return std::clamp(int((v - o) / e * n), 0, n - 1);
    };
    for (int i = cell(lo.x(), box_.lo.x(), ext.x(), bx_);
         i <= cell(hi.x(), box_.lo.x(), ext.x(), bx_); ++i)
      for (int j = cell(lo.y(), box_.lo.y(), ext.y(), by_);
           j <= cell(hi.y(), box_.lo.y(), ext.y(), by_); ++j)
        bins_[size_t(i) * by_ + j].push_back(ti);
  }
}

void MeshSolid::crossings(double x, double y, std::vector<double>& zs) const {
  const Vec3 ext = box_.size();
  // A line through a vertex or an edge would be counted twice or not at all; moving it by an
  // amount far below any grid spacing, in an irrational direction, makes that a measure-zero
  // event, and an odd count (the sign it happened) is retried with another offset.
  const double scale = ext.norm() * 1e-9;
  const double offsets[3][2] = {
      {0.5772156649, 0.3183098862}, {-0.7071067812, 0.4142135624}, {0.2718281828, -0.6180339887}};
  for (const auto& off : offsets) {
    const double px = x + scale * off[0], py = y + scale * off[1];
    zs.clear();
    if (px < box_.lo.x() || px > box_.hi.x() || py < box_.lo.y() || py > box_.hi.y()) return;
    const int i = std::clamp(int((px - box_.lo.x()) / ext.x() * bx_), 0, bx_ - 1);
    const int j = std::clamp(int((py - box_.lo.y()) / ext.y() * by_), 0, by_ - 1);
    for (int ti : bins_[size_t(i) * by_ + j]) {
      const auto& t = mesh_.triangles[ti];
      const Vec3 &a = mesh_.vertices[t[0]], &b = mesh_.vertices[t[1]], &c = mesh_.vertices[t[2]];
      const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      if (area == 0) continue;  // seen edge-on: the line grazes it
      const double wa = (b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px);
      const double wb = (c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px);
      const double wc = area - wa - wb;
      const bool in = area > 0 ? (wa >= 0 && wb >= 0 && wc >= 0) : (wa <= 0 && wb <= 0 && wc <= 0);
      if (in) zs.push_back((wa * a.z() + wb * b.z() + wc * c.z()) / area);
    }
    if (zs.size() % 2 == 0) {
      std::sort(zs.begin(), zs.end());
      return;
    }
  }
  throw std::runtime_error(
      fmt::format("{}: ray parity failed at x={}, y={} (degenerate mesh?)", source_, x, y));
}

bool MeshSolid::contains(const Vec3& p) const {
  std::vector<double> zs;
  crossings(p.x(), p.y(), zs);
  return std::count_if(zs.begin(), zs.end(), [&](double z) { return z < p.z(); }) % 2 == 1;
}

void MeshSolid::column(double x, double y, std::span<const double> z,
                       std::vector<char>& inside) const {
  std::vector<double> zs;
  crossings(x, y, zs);
  inside.assign(z.size(), 0);
  size_t below = 0;
  for (size_t k = 0; k < z.size(); ++k) {
    while (below < zs.size() && zs[below] < z[k]) ++below;
    inside[k] = below % 2;
  }
}

}  // namespace repose::shapes
