// A closed solid in a body frame, known only through an inside test. Kernel shape classes and
// triangle meshes both present themselves this way, so one sphere-filling algorithm serves both.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "repose/types.hpp"

namespace repose::shapes {

struct Box {
  Vec3 lo, hi;
  Vec3 size() const { return hi - lo; }
};

class Solid {
 public:
  virtual ~Solid() = default;
  virtual bool contains(const Vec3& p) const = 0;
  // Tight axis-aligned bounds (exact for the kernel classes, the vertex box for a mesh).
  virtual Box bounds() const = 0;
  // The volume from the definition itself (closed form, 1-D quadrature or the divergence
  // theorem), when there is one; otherwise the filler estimates it on its voxel grid.
  virtual std::optional<double> exact_volume() const { return std::nullopt; }
  // Inside flags for the points (x, y, z[k]), z ascending. A mesh answers a whole column with one
  // ray, which is what makes voxelising a mesh affordable.
  virtual void column(double x, double y, std::span<const double> z,
                      std::vector<char>& inside) const {
    inside.resize(z.size());
    for (size_t k = 0; k < z.size(); ++k) inside[k] = contains(Vec3(x, y, z[k])) ? 1 : 0;
  }
};

}  // namespace repose::shapes
