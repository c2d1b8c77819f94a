// Materials, interactions, clump templates, walls and regions of a run file (run_file_sections.hpp).
#include <cmath>

#include "repose/io/run_file_sections.hpp"

namespace repose::io {

int material_index(const JsonCursor& c, const std::string& key, const SimulationSpec& spec) {
  const std::string name = c.string(key);
  const int m = spec.materials.index_of(name);
  if (m < 0) c.fail(key, "unknown material '" + name + "'");
  return m;
}

Material parse_material(const JsonCursor& m, const std::string& name) {
  m.allow_only({"poisson_ratio", "shear_modulus", "density", "source"});
  Material mat{name, m.number("poisson_ratio"), m.positive("shear_modulus"),
               m.positive("density")};
  if (mat.poisson_ratio < 0 || mat.poisson_ratio >= 0.5)
    m.fail("poisson_ratio", "must be in [0, 0.5), got " + std::to_string(mat.poisson_ratio));
  return mat;
}

Interaction parse_interaction_values(const JsonCursor& in) {
  in.allow_only({"pair", "restitution", "static_friction", "rolling_friction",
                 "cohesion_energy_density", "source"});
  Interaction it{in.number("restitution"), in.number("static_friction"),
                 in.number("rolling_friction", 0.0)};
  if (!(it.restitution > 0 && it.restitution <= 1))
    in.fail("restitution", "must be in (0, 1], got " + std::to_string(it.restitution));
  if (it.static_friction < 0) in.fail("static_friction", "must be >= 0");
  if (it.rolling_friction < 0) in.fail("rolling_friction", "must be >= 0");
  it.cohesion_energy_density = in.non_negative("cohesion_energy_density", 0.0);
  return it;
}

void parse_materials(const JsonCursor& doc, SimulationSpec& spec) {
  const JsonCursor mats = doc.at("materials");
  mats.require_object();
  if (mats.json().empty()) mats.fail("", "at least one material is needed");
  for (const auto& [name, value] : mats.json().items())
    spec.materials.add(parse_material(mats.at(name), name));
  doc.require_array("interactions");
  const JsonCursor list = doc.at("interactions");
  for (size_t k = 0; k < list.size(); ++k) {
    JsonCursor in = list.at(k);
    in.require_object();
    const auto& pair = in.at("pair").json();
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
      in.fail("pair", "must be two material names");
    const int a = spec.materials.index_of(pair[0].get<std::string>());
    const int b = spec.materials.index_of(pair[1].get<std::string>());
    if (a < 0 || b < 0) in.fail("pair", "names an unknown material");
    const Interaction it = parse_interaction_values(in);
    if (spec.materials.has_interaction(a, b)) in.fail("pair", "is defined twice");
    spec.materials.set_interaction(a, b, it);
  }
}

void parse_templates(const JsonCursor& doc, SimulationSpec& spec) {
  doc.require_array("templates");
  const JsonCursor list = doc.at("templates");
  if (list.size() == 0) list.fail("", "at least one template is needed");
  for (size_t k = 0; k < list.size(); ++k) {
    JsonCursor t = list.at(k);
    t.allow_only({"name", "material", "spheres", "source", "volume_error"});
    const std::string name = t.string("name");
    for (const auto& other : spec.templates)
      if (other.name == name) t.fail("name", "template '" + name + "' is defined twice");
    const int mat = material_index(t, "material", spec);
    t.require_array("spheres");
    const auto& sj = t.at("spheres").json();
    if (sj.empty()) t.fail("spheres", "must not be empty");
    std::vector<Sphere> spheres;
    for (size_t s = 0; s < sj.size(); ++s) {
      const std::string field = "spheres[" + std::to_string(s) + "]";
      if (!sj[s].is_array() || sj[s].size() != 4)
        t.fail(field, "must be [x, y, z, radius] in metres");
      for (int c = 0; c < 4; ++c)
        if (!sj[s][c].is_number()) t.fail(field, "must be [x, y, z, radius] in metres");
      Sphere sp{Vec3(sj[s][0].get<double>(), sj[s][1].get<double>(), sj[s][2].get<double>()),
                sj[s][3].get<double>()};
      if (!(sp.radius > 0)) t.fail(field, "radius must be > 0");
      spheres.push_back(sp);
    }
    // Every template's material needs an interaction with every material it can meet.
    for (int m = 0; m < spec.materials.size(); ++m)
      if (!spec.materials.has_interaction(mat, m))
        t.fail("material", "no interaction given between '" + spec.materials[mat].name + "' and '" +
                               spec.materials[m].name + "'");
    spec.templates.push_back(ClumpTemplate::build(name, mat, spheres, spec.materials[mat].density));
  }
}

namespace {
WallMotion parse_motion(const JsonCursor& m) {
  m.allow_only({"start", "stop", "velocity"});
  WallMotion w;
  w.start = m.non_negative("start", 0.0);
  w.stop = m.has("stop") ? m.number("stop") : std::numeric_limits<double>::infinity();
  if (w.stop <= w.start) m.fail("stop", "must be after start");
  w.velocity = m.vec3("velocity");
  return w;
}
}  // namespace

void parse_walls(const JsonCursor& doc, SimulationSpec& spec) {
  if (!doc.has("walls")) return;
  doc.require_array("walls");
  const JsonCursor list = doc.at("walls");
  for (size_t k = 0; k < list.size(); ++k) {
    JsonCursor c = list.at(k);
    Wall w;
    w.name = c.string("name");
    for (const auto& other : spec.walls)
      if (other.name == w.name) c.fail("name", "wall '" + w.name + "' is defined twice");
    const std::string type = c.string("type");
    if (type == "plane") {
      c.allow_only({"name", "type", "material", "point", "normal", "motion"});
      w.type = WallType::kPlane;
      w.point = c.vec3("point");
      w.normal = c.unit_vec3("normal");
    } else if (type == "plate") {
      c.allow_only({"name", "type", "material", "center", "u", "v", "half_extents", "motion"});
      w.type = WallType::kPlate;
      w.point = c.vec3("center");
      w.u = c.unit_vec3("u");
      w.v = c.unit_vec3("v");
      if (std::abs(w.u.dot(w.v)) > 1e-9) c.fail("v", "must be perpendicular to u");
      const auto& he = c.at("half_extents").json();
      if (!he.is_array() || he.size() != 2 || !he[0].is_number() || !he[1].is_number())
        c.fail("half_extents", "must be two numbers (along u, along v)");
      w.half_u = he[0].get<double>();
      w.half_v = he[1].get<double>();
      if (!(w.half_u > 0 && w.half_v > 0)) c.fail("half_extents", "must be > 0");
      w.normal = w.u.cross(w.v);
    } else if (type == "cylinder") {
      c.allow_only({"name", "type", "material", "base", "axis", "radius", "height", "motion"});
      w.type = WallType::kCylinder;
      w.point = c.vec3("base");
      w.axis = c.unit_vec3("axis");
      w.radius = c.positive("radius");
      w.height = c.positive("height");
    } else {
      c.fail("type", "unknown wall type '" + type + "' (plane, plate, cylinder)");
    }
    w.material = material_index(c, "material", spec);
    if (c.has("motion")) w.motion = parse_motion(c.at("motion"));
    spec.walls.push_back(w);
  }
}

Region parse_region(const JsonCursor& r) {
  Region g;
  const std::string type = r.string("type");
  if (type == "box") {
    r.allow_only({"type", "min", "max"});
    g.type = Region::Type::kBox;
    g.lo = r.vec3("min");
    g.hi = r.vec3("max");
    if ((g.hi - g.lo).minCoeff() <= 0) r.fail("max", "must be above min in x, y and z");
  } else if (type == "cylinder") {
    r.allow_only({"type", "center", "radius", "z_min", "z_max"});
    g.type = Region::Type::kCylinder;
    const auto& c = r.at("center").json();
    if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
      r.fail("center", "must be [x, y]");
    g.cx = c[0].get<double>();
    g.cy = c[1].get<double>();
    g.radius = r.positive("radius");
    g.lo = Vec3(g.cx - g.radius, g.cy - g.radius, r.number("z_min"));
    g.hi = Vec3(g.cx + g.radius, g.cy + g.radius, r.number("z_max"));
    if (g.hi.z() <= g.lo.z()) r.fail("z_max", "must be above z_min");
  } else {
    r.fail("type", "unknown region type '" + type + "' (box, cylinder)");
  }
  return g;
}

}  // namespace repose::io
