#include "repose/scenario/container.hpp"

#include <cmath>
#include <fstream>

#include "repose/io/json_cursor.hpp"
#include "repose/io/json_file.hpp"
#include "repose/error.hpp"
#include "repose/input_limits.hpp"

namespace repose::scenario {

namespace {

using io::JsonCursor;
using nlohmann::json;

std::array<double, 2> pair(const JsonCursor& c, const std::string& key) {
  const auto& v = c.at(key).json();
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    c.fail(key, "must be an array of two numbers");
  return {v[0].get<double>(), v[1].get<double>()};
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9;
}

void parse_geometry(const JsonCursor& g, Container& c) {
  const std::string type = g.string("type");
  if (type == "box") {
    g.allow_only({"type", "length", "width", "height", "baffle_x", "wall_material",
                  "floor_material", "source"});
    c.type = ContainerType::kBox;
    c.box.length = g.positive("length");
    c.box.width = g.positive("width");
    c.box.height = g.positive("height");
    c.box.baffle_x = g.number("baffle_x");
    if (!(c.box.baffle_x > 0 && c.box.baffle_x < c.box.length))
      g.fail("baffle_x", "the baffle must stand inside the box, 0 < baffle_x < length (" +
                             std::to_string(c.box.length) + " m)");
  } else if (type == "cylinder") {
    g.allow_only(
        {"type", "inner_diameter", "height", "axis", "wall_material", "floor_material", "source"});
    c.type = ContainerType::kCylinder;
    c.cylinder.inner_diameter = g.positive("inner_diameter");
    c.cylinder.height = g.positive("height");
    c.cylinder.axis = pair(g, "axis");
  } else {
    g.fail("type", "unknown container type '" + type + "' (box, cylinder)");
  }
  c.wall_material = g.string("wall_material");
  c.floor_material = g.string("floor_material");
}

double container_height(const Container& c) {
  return c.type == ContainerType::kBox ? c.box.height : c.cylinder.height;
}

void parse_fill(const JsonCursor& f, Container& c) {
  f.allow_only({"count", "generation_time", "batches", "z_range", "velocity", "source"});
  if (!f.has("count")) f.fail("count", "missing");
  c.fill.count = static_cast<int>(f.integer("count", 0, 1, kMaxClumpCount));
  c.fill.generation_time = f.positive("generation_time");
  if (!f.has("batches")) f.fail("batches", "missing");
  c.fill.batches = static_cast<int>(f.integer("batches", 0, 1, c.fill.count));
  c.fill.z_range = pair(f, "z_range");
  const auto [z0, z1] = c.fill.z_range;
  if (!(z0 >= 0 && z1 > z0 && z1 <= container_height(c) + 1e-12))
    f.fail("z_range", "must satisfy 0 <= z0 < z1 <= the container height");
  const Vec3 v = f.vec3("velocity", Vec3::Zero());
  c.fill.velocity = {v.x(), v.y(), v.z()};
}

void parse_lift(const JsonCursor& l, Container& c) {
  l.allow_only({"start", "speed", "travel", "source"});
  c.lift.start = l.number("start");
  if (!(c.lift.start >= c.fill.generation_time))
    l.fail("start", "the wall cannot be lifted before the generation ends (" +
                        std::to_string(c.fill.generation_time) + " s)");
  c.lift.speed = l.number("speed");
  if (!(c.lift.speed > 0)) l.fail("speed", "must be > 0 (m/s upward)");
  c.lift.travel = l.positive("travel");
}

void parse_stop(const JsonCursor& s, Container& c) {
  s.allow_only({"max_time", "min_time", "rest_kinetic_energy", "rest_hold", "source"});
  c.stop.max_time = s.positive("max_time");
  if (!(c.stop.max_time > c.lift.start)) s.fail("max_time", "must be after the lift starts");
  c.stop.min_time = s.non_negative("min_time", c.lift.start);
  c.stop.rest_kinetic_energy = s.positive("rest_kinetic_energy");
  c.stop.rest_hold = s.non_negative("rest_hold", 0.1);
}

// The measure block must describe this container, or the angle would be taken somewhere else.
void check_measure(const JsonCursor& m, const Container& c) {
  const auto& cfg = c.measure_config;
  if (!cfg.fill_region) m.fail("fill_region", "missing: bulk density is measured on the fill");
  const auto& fr = *cfg.fill_region;
  if (c.type == ContainerType::kBox) {
    if (cfg.method != measure::Method::slope) m.fail("method", "a box is measured by 'slope'");
    if (!close(cfg.baffle_x, c.box.baffle_x)) m.fail("baffle_x", "differs from geometry.baffle_x");
    if (fr.disc || !close(fr.x0, 0) || !close(fr.x1, c.box.baffle_x) || !close(fr.y0, 0) ||
        !close(fr.y1, c.box.width))
      m.fail("fill_region", "must be the floor behind the baffle, x [0, baffle_x], y [0, width]");
  } else {
    if (cfg.method != measure::Method::cone) m.fail("method", "a cylinder is measured by 'cone'");
    if (!close(cfg.axis.x(), c.cylinder.axis[0]) || !close(cfg.axis.y(), c.cylinder.axis[1]))
      m.fail("axis", "differs from geometry.axis");
    if (!fr.disc || !close(fr.radius, c.cylinder.inner_diameter / 2) ||
        !close(fr.centre.x(), c.cylinder.axis[0]) || !close(fr.centre.y(), c.cylinder.axis[1]))
      m.fail("fill_region", "must be the cylinder's inside: centre = axis, radius = ID / 2");
  }
}

}  // namespace

Container parse_container(const json& j, const std::string& file) {
  JsonCursor doc(j, file);
  doc.allow_only(
      {"name", "description", "source", "notes", "geometry", "fill", "lift", "stop", "measure"});
  Container c;
  c.file = file;
  c.json = j;
  c.name = doc.string("name");
  parse_geometry(doc.at("geometry"), c);
  parse_fill(doc.at("fill"), c);
  parse_lift(doc.at("lift"), c);
  parse_stop(doc.at("stop"), c);
  const JsonCursor m = doc.at("measure");
  m.require_object();
  c.measure = m.json();
  try {
    c.measure_config = measure::parse_measure_config(c.measure, file);
  } catch (const InputError& e) {
    // Name the field inside the container file, not inside the bare block.
    std::string msg = e.what();
    const std::string prefix =
        e.file() + (e.field().empty() ? "" : ": field '" + e.field() + "'") + ": ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    throw InputError(file, e.field().empty() ? "measure" : "measure." + e.field(), msg);
  }
  check_measure(m, c);
  return c;
}

Container load_container(const std::filesystem::path& file) {
  return parse_container(io::read_json_file(file, "container file"), file.string());
}

}  // namespace repose::scenario
