// Closed triangle meshes (STL, ASCII or binary) as solids. Inside is decided by ray parity along
// z, so a mesh must be closed: every edge shared by exactly two triangles.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "repose/shapes/solid.hpp"

namespace repose::shapes {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Reads ASCII or binary STL (told apart by the binary layout's exact size), welding vertices
// with identical coordinates. Throws InputError(path, ...) for unreadable or empty files.
TriangleMesh read_stl(const std::filesystem::path& path);

// Writes ASCII STL (for tests and for inspecting shapes in other tools).
void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh);

class MeshSolid final : public Solid {
 public:
  // Checks that the mesh is closed; `source` names the file in the InputError otherwise.
  MeshSolid(TriangleMesh mesh, std::string source);
  bool contains(const Vec3& p) const override;
  Box bounds() const override { return box_; }
  // Divergence theorem, when the triangles are consistently oriented.
  std::optional<double> exact_volume() const override { return volume_; }
  void column(double x, double y, std::span<const double> z,
              std::vector<char>& inside) const override;

 private:
  // Sorted z of the crossings of the vertical line through (x, y) with the surface.
  void crossings(double x, double y, std::vector<double>& zs) const;
  TriangleMesh mesh_;
  std::string source_;
  Box box_;
  std::optional<double> volume_;
  // Triangles binned by their x-y footprint, so a column visits only nearby triangles.
  int bx_ = 1, by_ = 1;
  std::vector<std::vector<int>> bins_;
};

}  // namespace repose::shapes
