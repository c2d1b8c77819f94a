#include "repose/io/run_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "repose/io/json_cursor.hpp"
#include "repose/io/json_file.hpp"
#include "repose/io/run_file_sections.hpp"
#include "repose/input_limits.hpp"

namespace repose {

namespace {

using io::JsonCursor;

int template_index(const JsonCursor& c, const std::string& name, const std::string& key,
                   const SimulationSpec& spec) {
  for (size_t t = 0; t < spec.templates.size(); ++t)
    if (spec.templates[t].name == name) return static_cast<int>(t);
  c.fail(key, "unknown template '" + name + "'");
}

void parse_particles(const JsonCursor& doc, SimulationSpec& spec) {
  if (!doc.has("particles")) return;
  doc.require_array("particles");
  const JsonCursor list = doc.at("particles");
  for (size_t k = 0; k < list.size(); ++k) {
    JsonCursor p = list.at(k);
    p.allow_only({"template", "position", "orientation", "velocity", "angular_velocity", "scale"});
    ParticleInit init;
    init.template_id = template_index(p, p.string("template"), "template", spec);
    init.position = p.vec3("position");
    if (p.has("orientation")) {
      const auto& q = p.at("orientation").json();
      if (!q.is_array() || q.size() != 4)
        p.fail("orientation", "must be a quaternion [w, x, y, z]");
      for (int c = 0; c < 4; ++c)
        if (!q[c].is_number()) p.fail("orientation", "must be a quaternion [w, x, y, z]");
      init.orientation =
          Quat(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
      if (init.orientation.norm() < 1e-12) p.fail("orientation", "must not be zero");
      init.orientation.normalize();
    }
    init.velocity = p.vec3("velocity", Vec3::Zero());
    init.angular_velocity = p.vec3("angular_velocity", Vec3::Zero());
    init.scale = p.positive("scale", 1.0);
    spec.particles.push_back(init);
  }
}

void parse_insertions(const JsonCursor& doc, SimulationSpec& spec) {
  if (!doc.has("insertions")) return;
  doc.require_array("insertions");
  const JsonCursor list = doc.at("insertions");
  for (size_t k = 0; k < list.size(); ++k) {
    JsonCursor c = list.at(k);
    c.allow_only({"region", "count", "start", "duration", "batches", "velocity", "mix", "scale",
                  "attempts_per_particle"});
    InsertionSpec in;
    in.region = io::parse_region(c.at("region"));
    if (!c.has("count")) c.fail("count", "missing");
    in.count = static_cast<int>(c.integer("count", 0, 1, kMaxClumpCount));
    in.start = c.non_negative("start", 0.0);
    in.duration = c.non_negative("duration", 0.0);
    in.batches =
        static_cast<int>(c.integer("batches", std::max(1, in.count / 50), 1, in.count));
    in.velocity = c.vec3("velocity", Vec3::Zero());
    in.attempts_per_particle =
        static_cast<int>(c.integer("attempts_per_particle", 200, 1, kMaxInsertionAttempts));
    const JsonCursor mix = c.at("mix");
    mix.require_object();
    double total = 0;
    for (const auto& [name, w] : mix.json().items()) {
      const int t = template_index(mix, name, name, spec);
      const double share = mix.number(name);
      if (!(share > 0)) mix.fail(name, "share must be > 0");
      in.mix.emplace_back(t, share);
      total += share;
    }
    if (in.mix.empty() || !(total > 0)) c.fail("mix", "must name at least one template");
    if (c.has("scale")) {
      JsonCursor s = c.at("scale");
      s.allow_only({"mean", "std"});
      in.scale.mean = s.positive("mean", 1.0);
      in.scale.std = s.non_negative("std", 0.0);
      if (in.scale.min() <= 0) s.fail("std", "mean - 3 std must stay > 0");
    }
    spec.insertions.push_back(in);
  }
}

void parse_time(const JsonCursor& doc, SimulationSpec& spec) {
  const JsonCursor t = doc.at("time");
  t.allow_only({"step", "step_fraction", "stiffness_scale"});
  spec.stiffness_scale = t.positive("stiffness_scale", 1.0);
  // The smallest sphere that can exist sets the Rayleigh time.
  double tr = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < spec.templates.size(); ++k) {
    double smin = 1.0;
    for (const auto& p : spec.particles)
      if (p.template_id == static_cast<int>(k)) smin = std::min(smin, p.scale);
    for (const auto& in : spec.insertions) smin = std::min(smin, in.scale.min());
    const auto& tp = spec.templates[k];
    tr = std::min(tr, rayleigh_time(tp.min_radius() * smin, spec.materials[tp.material],
                                    spec.stiffness_scale));
  }
  spec.rayleigh_time = tr;
  if (t.has("step") == t.has("step_fraction"))
    t.fail("step", "give exactly one of 'step' (s) and 'step_fraction' (of the Rayleigh time)");
  if (t.has("step")) {
    spec.time_step = t.positive("step");
    spec.step_fraction = spec.time_step / tr;
  } else {
    spec.step_fraction = t.positive("step_fraction");
    spec.time_step = spec.step_fraction * tr;
  }
  if (spec.step_fraction > kMaxRayleighFraction)
    t.fail(t.has("step") ? "step" : "step_fraction",
           "step is " + std::to_string(spec.step_fraction) + " of the Rayleigh time (" +
               std::to_string(tr) + " s); at most " + std::to_string(kMaxRayleighFraction) +
               " is stable");
}

void parse_output_and_stop(const JsonCursor& doc, SimulationSpec& spec) {
  if (doc.has("output")) {
    const JsonCursor o = doc.at("output");
    o.allow_only({"timeseries_interval", "snapshot_interval", "progress_interval"});
    spec.output.timeseries_interval = o.positive("timeseries_interval", 0.005);
    spec.output.snapshot_interval = o.non_negative("snapshot_interval", 0.0);
    spec.output.progress_interval = o.positive("progress_interval", 5.0);
  }
  const JsonCursor s = doc.at("stop");
  s.allow_only({"max_time", "min_time", "clear_walls", "rest_kinetic_energy", "rest_hold"});
  spec.stop.max_time = s.positive("max_time");
  spec.stop.min_time = s.non_negative("min_time", 0.0);
  spec.stop.rest_kinetic_energy = s.non_negative("rest_kinetic_energy", 0.0);
  spec.stop.rest_hold = s.non_negative("rest_hold", 0.1);
  if (s.has("clear_walls")) {
    s.require_array("clear_walls");
    const auto& list = s.at("clear_walls").json();
    for (size_t k = 0; k < list.size(); ++k) {
      const std::string field = "clear_walls[" + std::to_string(k) + "]";
      if (!list[k].is_string()) s.fail(field, "must be a wall name");
      const std::string name = list[k].get<std::string>();
      int found = -1;
      for (size_t w = 0; w < spec.walls.size(); ++w)
        if (spec.walls[w].name == name) found = static_cast<int>(w);
      if (found < 0) s.fail(field, "unknown wall '" + name + "'");
      if (!spec.walls[found].motion.moves()) s.fail(field, "wall '" + name + "' never moves");
      spec.stop.clear_walls.push_back(found);
    }
  }
}

// Particles and insertion regions must lie where the walls leave room for them.
void check_room(const JsonCursor& doc, const SimulationSpec& spec) {
  for (size_t k = 0; k < spec.insertions.size(); ++k) {
    const auto& in = spec.insertions[k];
    double rb = 0;
    for (const auto& [t, share] : in.mix)
      rb = std::max(rb, spec.templates[t].bounding_radius * in.scale.max());
    const std::string field = "insertions[" + std::to_string(k) + "].region";
    const Vec3 size = in.region.hi - in.region.lo;
    if (size.minCoeff() < 2 * rb)
      doc.fail(field, "is smaller than one particle (" + std::to_string(2 * rb) + " m across)");
    const Vec3 centre = 0.5 * (in.region.lo + in.region.hi);
    for (const auto& w : spec.walls) {
      if (w.type != WallType::kPlane) continue;
      Vec3 c;
      if (w.closest_point(centre, Vec3::Zero(), c) < rb)
        doc.fail(field, "lies behind wall '" + w.name + "': the walls leave no room there");
    }
  }
  for (size_t k = 0; k < spec.particles.size(); ++k) {
    const auto& p = spec.particles[k];
    for (const auto& w : spec.walls) {
      Vec3 c;
      if (w.type == WallType::kPlane && w.closest_point(p.position, Vec3::Zero(), c) < 0)
        doc.fail("particles[" + std::to_string(k) + "].position",
                 "is behind wall '" + w.name + "'");
    }
  }
}

}  // namespace

SimulationSpec parse_run(const nlohmann::json& j, const std::string& file) {
  JsonCursor doc(j, file);
  doc.allow_only({"name", "seed", "threads", "gravity", "time", "contact", "rolling_model", "materials",
                  "interactions", "templates", "walls", "particles", "insertions", "output", "stop",
                  "skin", "source"});
  SimulationSpec spec;
  spec.input_file = file;
  spec.input = j;
  spec.name = doc.string("name", "run");
  const long seed = doc.integer("seed", 1, 0, std::numeric_limits<long>::max());
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.threads = static_cast<int>(doc.integer("threads", 1, 1, kMaxThreads));
  spec.gravity = doc.vec3("gravity", Vec3(0, 0, -9.81));
  spec.skin = doc.non_negative("skin", 0.0);
  spec.contact = io::parse_contact(doc);
  io::parse_materials(doc, spec);
  io::check_pair_properties(doc, spec.contact);
  io::parse_templates(doc, spec);
  io::parse_walls(doc, spec);
  parse_particles(doc, spec);
  parse_insertions(doc, spec);
  if (spec.particles.empty() && spec.insertions.empty())
    doc.fail("particles", "no particles: give 'particles' or 'insertions'");
  parse_time(doc, spec);
  parse_output_and_stop(doc, spec);
  check_room(doc, spec);
  return spec;
}

SimulationSpec load_run_file(const std::filesystem::path& path) {
  return parse_run(io::read_json_file(path, "run file"), path.string());
}

}  // namespace repose
