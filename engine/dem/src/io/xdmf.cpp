#include "io/xdmf.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "repose/io/atomic_file.hpp"

namespace repose::io {

namespace {

// Half the width of the square that stands for an infinite plane: 1.2 times the largest
// distance from the plane's point to the other walls and the insertion regions, 0.1 m if none.
double plane_half_width(const SimulationSpec& spec, const Vec3& at) {
  double r = 0;
  for (const auto& w : spec.walls) {
    if (w.type == WallType::kPlate)
      r = std::max(r, (w.point - at).norm() + std::hypot(w.half_u, w.half_v));
    else if (w.type == WallType::kCylinder)
      r = std::max(r, (w.point - at).norm() + w.radius + w.height);
  }
  for (const auto& ins : spec.insertions) {
    const auto& g = ins.region;
    if (g.type == Region::Type::kBox) {
      r = std::max(r, (g.lo - at).norm());
      r = std::max(r, (g.hi - at).norm());
    } else {
      r = std::max(r, (Vec3(g.cx, g.cy, g.lo.z()) - at).norm() + g.radius);
      r = std::max(r, (Vec3(g.cx, g.cy, g.hi.z()) - at).norm() + g.radius);
    }
  }
  return r > 0 ? 1.2 * r : 0.1;
}

// Two unit vectors orthogonal to n and to each other.
void plane_axes(const Vec3& n, Vec3& a, Vec3& b) {
  const Vec3 t = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  a = n.cross(t).normalized();
  b = n.normalized().cross(a);
}

std::string numbers(const std::vector<double>& v, int per_line) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    out += fmt::format("{:.9g}", v[i]);
    out += (i + 1) % per_line == 0 ? "\n" : " ";
  }
  return out;
}

std::string numbers(const std::vector<int>& v, int per_line) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    out += std::to_string(v[i]);
    out += (i + 1) % per_line == 0 ? "\n" : " ";
  }
  return out;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void wall_quads(const SimulationSpec& spec, const std::vector<Vec3>& displacement,
                std::vector<Vec3>& points, std::vector<int>& quads, std::vector<int>& owner,
                int segments) {
  auto quad = [&](int w, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const int base = static_cast<int>(points.size());
    points.insert(points.end(), {a, b, c, d});
    quads.insert(quads.end(), {base, base + 1, base + 2, base + 3});
    owner.push_back(w);
  };
  for (int w = 0; w < static_cast<int>(spec.walls.size()); ++w) {
    const Wall& wall = spec.walls[w];
    const Vec3 d = w < static_cast<int>(displacement.size()) ? displacement[w] : Vec3(0, 0, 0);
    if (wall.type == WallType::kPlate) {
      const Vec3 c = wall.point + d, u = wall.half_u * wall.u, v = wall.half_v * wall.v;
      quad(w, c - u - v, c + u - v, c + u + v, c - u + v);
    } else if (wall.type == WallType::kPlane) {
      Vec3 a, b;
      plane_axes(wall.normal, a, b);
      const double h = plane_half_width(spec, wall.point);
      const Vec3 c = wall.point + d;
      a *= h;
      b *= h;
      quad(w, c - a - b, c + a - b, c + a + b, c - a + b);
    } else {  // cylinder shell
      Vec3 a, b;
      plane_axes(wall.axis, a, b);
      const Vec3 base = wall.point + d, up = wall.height * wall.axis.normalized();
      for (int k = 0; k < segments; ++k) {
        const double t0 = 2 * M_PI * k / segments, t1 = 2 * M_PI * (k + 1) / segments;
        const Vec3 r0 = wall.radius * (std::cos(t0) * a + std::sin(t0) * b);
        const Vec3 r1 = wall.radius * (std::cos(t1) * a + std::sin(t1) * b);
        quad(w, base + r0, base + r1, base + r1 + up, base + r0 + up);
      }
    }
  }
}

void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const SimulationSpec& spec, const std::vector<double>& times,
                const std::vector<int>& spheres, const std::vector<std::vector<Vec3>>& walls) {
  std::vector<XdmfFrame> frames;
  for (size_t i = 0; i < times.size(); ++i)
    frames.push_back({"/snapshots/" + std::to_string(i), times[i], spheres[i],
                      i < walls.size() ? walls[i] : std::vector<Vec3>{}});
  write_xdmf(path, h5_name, spec, frames);
}

void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const SimulationSpec& spec, const std::vector<XdmfFrame>& frames) {
  std::string names;
  for (size_t k = 0; k < spec.templates.size(); ++k)
    names += (k ? "; " : "") + std::to_string(k) + " = " + spec.templates[k].name;
  std::string x =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"spheres\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"
      "   <Information Name=\"template\" Value=\"" +
      xml_escape(names) + "\"/>\n";
  auto attribute = [](const std::string& name, const std::string& type, const std::string& dims,
                      const std::string& number, int precision, const std::string& ref) {
    return "    <Attribute Name=\"" + name + "\" AttributeType=\"" + type +
           "\" Center=\"Node\">\n     <DataItem Dimensions=\"" + dims + "\" NumberType=\"" +
           number + "\" Precision=\"" + std::to_string(precision) + "\" Format=\"HDF\">" + ref +
           "</DataItem>\n    </Attribute>\n";
  };
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string g = h5_name + ":" + frames[i].group;
    const std::string n = std::to_string(frames[i].spheres);
    x += "   <Grid Name=\"spheres" + std::to_string(i) + "\" GridType=\"Uniform\">\n";
    x += fmt::format("    <Time Value=\"{:.9g}\"/>\n", frames[i].time);
    // One vertex cell per sphere: Polyvertex cells of one node each, numbered 0..M-1.
    x += "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
         "\" NodesPerElement=\"1\">\n     <DataItem Dimensions=\"" + n +
         "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" + g +
         "/sphere_vertex</DataItem>\n    </Topology>\n";
    x += "    <Geometry GeometryType=\"XYZ\">\n     <DataItem Dimensions=\"" + n +
         " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + g +
         "/sphere_position</DataItem>\n    </Geometry>\n";
    x += attribute("radius", "Scalar", n, "Float", 8, g + "/sphere_radius");
    x += attribute("clump", "Scalar", n, "Int", 4, g + "/sphere_clump");
    x += attribute("template", "Scalar", n, "Int", 4, g + "/sphere_template");
    x += attribute("velocity", "Vector", n + " 3", "Float", 8, g + "/sphere_velocity");
    x += attribute("angular_velocity", "Vector", n + " 3", "Float", 8,
                   g + "/sphere_angular_velocity");
    x += attribute("orientation", "Matrix", n + " 4", "Float", 8, g + "/sphere_orientation");
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n";
  if (!spec.walls.empty()) {
    std::string wall_names;
    for (size_t k = 0; k < spec.walls.size(); ++k)
      wall_names += (k ? "; " : "") + std::to_string(k) + " = " + spec.walls[k].name;
    x += "  <Grid Name=\"walls\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"
         "   <Information Name=\"wall\" Value=\"" +
         xml_escape(wall_names) + "\"/>\n";
    for (size_t i = 0; i < frames.size(); ++i) {
      std::vector<Vec3> pts;
      std::vector<int> quads, owner;
      wall_quads(spec, frames[i].walls, pts, quads, owner);
      std::vector<double> xyz;
      for (const auto& p : pts) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
      const std::string nq = std::to_string(owner.size()), np = std::to_string(pts.size());
      x += "   <Grid Name=\"walls" + std::to_string(i) + "\" GridType=\"Uniform\">\n";
      x += fmt::format("    <Time Value=\"{:.9g}\"/>\n", frames[i].time);
      x += "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" + nq +
           "\">\n     <DataItem Dimensions=\"" + nq +
           " 4\" NumberType=\"Int\" Precision=\"4\" Format=\"XML\">\n" + numbers(quads, 4) +
           "     </DataItem>\n    </Topology>\n";
      x += "    <Geometry GeometryType=\"XYZ\">\n     <DataItem Dimensions=\"" + np +
           " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">\n" + numbers(xyz, 3) +
           "     </DataItem>\n    </Geometry>\n";
      x += "    <Attribute Name=\"wall\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
           "     <DataItem Dimensions=\"" +
           nq + "\" NumberType=\"Int\" Precision=\"4\" Format=\"XML\">\n" + numbers(owner, 16) +
           "\n     </DataItem>\n    </Attribute>\n";
      x += "   </Grid>\n";
    }
    x += "  </Grid>\n";
  }
  x += " </Domain>\n</Xdmf>\n";
  write_text_atomically(path, x);
}

}  // namespace repose::io
