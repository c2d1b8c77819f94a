#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>
#include <fmt/os.h>

#include "repose/error.hpp"
#include "repose/shapes/mesh.hpp"

namespace repose::shapes {
namespace {

struct Welder {
  std::string file;
  TriangleMesh mesh;
  std::map<std::array<double, 3>, int> ids;
  int id(const Vec3& p) {
    auto [it, fresh] = ids.try_emplace({p.x(), p.y(), p.z()}, int(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(p);
    return it->second;
  }
  void add(const Vec3& a, const Vec3& b, const Vec3& c) {
    // A NaN vertex would break the welding map's order and every later geometry test.
    for (const Vec3* p : {&a, &b, &c})
      if (!p->allFinite())
        throw InputError(file, "vertex",
                         fmt::format("facet {} has a vertex that is not finite ({}, {}, {})",
                                     mesh.triangles.size() + 1, p->x(), p->y(), p->z()));
    mesh.triangles.push_back({id(a), id(b), id(c)});
  }
};

TriangleMesh read_binary(const std::string& bytes, uint32_t n, const std::string& file) {
  Welder w{file, {}, {}};
  for (uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + size_t(t) * 50 + 12;  // skip the normal
    Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      float f[3];
      std::memcpy(f, rec + 12 * k, 12);
      v[k] = Vec3(f[0], f[1], f[2]);
    }
    w.add(v[0], v[1], v[2]);
  }
  return std::move(w.mesh);
}

TriangleMesh read_ascii(const std::string& text, const std::string& file) {
  Welder w{file, {}, {}};
  std::istringstream in(text);
  std::string word;
  std::vector<Vec3> facet;
  int line_vertices = 0;
  while (in >> word) {
    if (word == "vertex") {
      Vec3 p;
      if (!(in >> p.x() >> p.y() >> p.z()))
        throw InputError(file, "vertex",
                         fmt::format("vertex {} is not three numbers", line_vertices + 1));
      facet.push_back(p);
      ++line_vertices;
    } else if (word == "endloop") {
      if (facet.size() != 3)
        throw InputError(file, "facet",
                         fmt::format("a facet has {} vertices, not 3", facet.size()));
      w.add(facet[0], facet[1], facet[2]);
      facet.clear();
    }
  }
  return std::move(w.mesh);
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(file, "", "is a directory, expected an STL file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open STL file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh mesh;
  uint32_t n = 0;
  if (bytes.size() >= 84) std::memcpy(&n, bytes.data() + 80, 4);
  // A binary STL may also begin with "solid", so the layout's size decides, not the header.
  if (bytes.size() >= 84 && bytes.size() == 84 + 50 * size_t(n))
    mesh = read_binary(bytes, n, file);
  else if (bytes.rfind("solid", 0) == 0)
    mesh = read_ascii(bytes, file);
  else
    throw InputError(file, "",
                     "neither ASCII STL (\"solid ...\") nor binary STL of consistent size");
  if (mesh.triangles.empty()) throw InputError(file, "facet", "the mesh has no triangles");
  return mesh;
}

void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh) {
  auto out = fmt::output_file(path.string());
  out.print("solid repose\n");
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 nrm = (b - a).cross(c - a).normalized();
    out.print(" facet normal {:.9g} {:.9g} {:.9g}\n  outer loop\n", nrm.x(), nrm.y(), nrm.z());
    for (const Vec3* v : {&a, &b, &c})
      out.print("   vertex {:.17g} {:.17g} {:.17g}\n", v->x(), v->y(), v->z());
    out.print("  endloop\n endfacet\n");
  }
  out.print("endsolid repose\n");
}

}  // namespace repose::shapes
