// `repose prepare`: variety + container + materials + engine defaults + factors -> run file.
#include <cmath>
#include <fstream>
#include <set>

#include <fmt/core.h>

#include "repose/io/json_cursor.hpp"
#include "repose/io/json_file.hpp"
#include "repose/io/run_file_sections.hpp"
#include "repose/error.hpp"
#include "repose/input_limits.hpp"
#include "repose/io/run_file.hpp"
#include "repose/scenario/container.hpp"
#include "repose/scenario/effects.hpp"
#include "repose/scenario/prepare.hpp"
#include "repose/variety/variety.hpp"
#include "repose/version.hpp"

namespace repose::scenario {

namespace {

using io::JsonCursor;
using nlohmann::json;

json read_json(const std::filesystem::path& path, const std::string& what) {
  return io::read_json_file(path, what);
}

// Materials used by the run (the kernels' and the walls') and their interactions with corn:
// Table 1 for the walls, e for corn–corn from the file, mu_s and mu_r from the command line.
// Every entry of the materials file is checked here, as a run file's would be, so that a bad
// value is named in the materials file and not in the run assembled from it.
void add_materials(json& run, const PrepareInputs& in, const variety::Variety& v,
                   const Container& c) {
  const json file = read_json(in.materials_file, "materials file");
  const std::string mf = in.materials_file.string();
  JsonCursor doc(file, mf);
  const JsonCursor mats = doc.at("materials");
  mats.require_object();
  for (const auto& [name, value] : mats.json().items()) io::parse_material(mats.at(name), name);
  if (!mats.has(v.material))
    throw InputError((v.dir / "variety.json").string(), "material",
                     "material '" + v.material + "' is not in " + mf);
  for (const auto& [field, name] : {std::pair{"geometry.wall_material", c.wall_material},
                                    std::pair{"geometry.floor_material", c.floor_material}})
    if (!mats.has(name))
      throw InputError(c.file.string(), field, "material '" + name + "' is not in " + mf);
  const std::set<std::string> used{v.material, c.wall_material, c.floor_material};
  json materials = json::object();
  for (const auto& name : used) materials[name] = mats.at(name).json();
  run["materials"] = materials;

  doc.require_array("interactions");
  const JsonCursor list = doc.at("interactions");
  std::vector<std::set<std::string>> pairs;  // of each entry
  for (size_t k = 0; k < list.size(); ++k) {
    const JsonCursor entry = list.at(k);
    entry.require_object();
    const json& it = entry.json();
    if (!it.contains("pair") || !it["pair"].is_array() || it["pair"].size() != 2 ||
        !it["pair"][0].is_string() || !it["pair"][1].is_string())
      entry.fail("pair", "must be two material names");
    const std::set<std::string> pair{it["pair"][0].get<std::string>(),
                                     it["pair"][1].get<std::string>()};
    for (const auto& name : pair)
      if (!mats.has(name)) entry.fail("pair", "names '" + name + "', not in 'materials'");
    for (size_t e = 0; e < pairs.size(); ++e)
      if (pairs[e] == pair)
        entry.fail("pair", "is defined twice (also interactions[" + std::to_string(e) + "])");
    pairs.push_back(pair);
    // The kernels' own pair takes its friction from the command line: check it with that.
    json values = it;
    if (pair == std::set<std::string>{v.material}) {
      values["static_friction"] = in.static_friction;
      values["rolling_friction"] = in.rolling_friction;
    }
    io::parse_interaction_values(JsonCursor(values, mf, entry.path()));
  }
  json interactions = json::array();
  for (const auto& other : used) {
    bool found = false;
    for (size_t k = 0; k < list.size() && !found; ++k) {
      if (pairs[k] != std::set<std::string>{v.material, other}) continue;
      found = true;
      const json& it = list.at(k).json();
      json entry = it;
      if (other == v.material) {
        // The calibration factors: never taken from the file, always from the caller.
        entry["static_friction"] = in.static_friction;
        entry["rolling_friction"] = in.rolling_friction;
        // Free text; a number or an object there is kept as written.
        const std::string source = !it.contains("source")   ? ""
                                   : it["source"].is_string() ? it["source"].get<std::string>()
                                                              : it["source"].dump();
        entry["source"] = source + "; static and rolling friction from repose prepare";
      }
      interactions.push_back(entry);
    }
    if (!found)
      throw InputError(mf, "interactions",
                       "no interaction between '" + v.material + "' and '" + other + "'");
  }
  run["interactions"] = interactions;
}

void add_templates(json& run, const variety::Variety& v) {
  json templates = json::array();
  for (const auto& t : v.templates) {
    json spheres = json::array();
    for (const auto& s : t.clump.spheres)
      spheres.push_back({s.center.x(), s.center.y(), s.center.z(), s.radius});
    json entry{{"name", t.clump.name},
               {"material", v.material},
               {"spheres", spheres},
               {"source", fmt::format("variety '{}' ({}), volume_scale {}", v.name, v.dir.string(),
                                      t.volume_scale)}};
    const json& build = t.clump.provenance.value("build", json::object());
    if (build.contains("fit") && build["fit"].contains("volume_error"))
      entry["volume_error"] = build["fit"]["volume_error"];
    templates.push_back(entry);
  }
  run["templates"] = templates;
}

json insertion(const variety::Variety& v, const Container& c) {
  json mix = json::object();
  for (const auto& e : v.mix) mix[e.template_name] = e.weight;
  json scale{{"mean", 1.0}, {"std", 0.0}};
  if (v.size.enabled) {
    // The engine truncates at 3 sd; a variety asking for another truncation is not served.
    if (std::abs(v.size.truncate_at_sd - 3.0) > 1e-12)
      throw InputError((v.dir / "variety.json").string(), "size_distribution.truncate_at_sd",
                       "the engine truncates the size factor at 3 sd");
    scale = {{"mean", v.size.mean}, {"std", v.size.relative_sd * v.size.mean}};
  }
  const auto& f = c.fill;
  return {{"region", container_insertion_region(c)},
          {"count", f.count},
          {"start", 0.0},
          {"duration", f.generation_time},
          {"batches", f.batches},
          {"velocity", {f.velocity[0], f.velocity[1], f.velocity[2]}},
          {"mix", mix},
          {"scale", scale}};
}

// Time step, contact models, output: data/engine_defaults.json (docs/scenarios.md says why).
void add_engine_defaults(json& run, const std::filesystem::path& path) {
  const json file = read_json(path, "engine defaults file");
  JsonCursor doc(file, path.string());
  doc.allow_only({"source", "notes", "time", "contact", "rolling_model", "threads", "output"});
  const JsonCursor t = doc.at("time");
  t.allow_only({"step_fraction", "stiffness_scale", "source"});
  run["time"] = {{"step_fraction", t.positive("step_fraction")},
                 {"stiffness_scale", t.positive("stiffness_scale")}};
  // The run file's own limits, checked here so that the message names this file.
  if (run["time"]["step_fraction"].get<double>() > kMaxRayleighFraction)
    t.fail("step_fraction", "must be at most " + std::to_string(kMaxRayleighFraction) +
                                " of the Rayleigh time (stability)");
  // Every kind spelled out, so that --set and the effects find each model's field.
  run["contact"] = io::parse_contact(doc).to_json();
  run["threads"] = doc.integer("threads", 1, 1, kMaxThreads);
  const JsonCursor o = doc.at("output");
  o.allow_only({"timeseries_interval", "snapshot_interval", "progress_interval", "source"});
  run["output"] = {{"timeseries_interval", o.positive("timeseries_interval")},
                   {"snapshot_interval", o.non_negative("snapshot_interval", 0.0)},
                   {"progress_interval", o.positive("progress_interval")}};
}

}  // namespace

json prepare_run(const PrepareInputs& in) {
  if (!(in.static_friction >= 0) || !std::isfinite(in.static_friction))
    throw InputError("command line", "--static-friction", "must be a finite number >= 0");
  if (!(in.rolling_friction >= 0) || !std::isfinite(in.rolling_friction))
    throw InputError("command line", "--rolling-friction", "must be a finite number >= 0");
  check_effects(in.effects);
  const variety::Variety v = variety::load_variety(in.variety_dir, in.materials_file);
  const Container c = load_container(in.container_file);

  json run = json::object();
  run["name"] = in.name.empty() ? fmt::format("{}_{}_mus{}_mur{}_seed{}", c.name, v.name,
                                              in.static_friction, in.rolling_friction, in.seed)
                                : in.name;
  run["seed"] = in.seed;
  add_engine_defaults(run, in.engine_defaults_file);
  add_materials(run, in, v, c);
  add_templates(run, v);
  run["walls"] = container_walls(c);
  run["insertions"] = json::array({insertion(v, c)});
  run["stop"] = {{"max_time", c.stop.max_time},
                 {"min_time", c.stop.min_time},
                 {"clear_walls", {lifted_wall_name(c)}},
                 {"rest_kinetic_energy", c.stop.rest_kinetic_energy},
                 {"rest_hold", c.stop.rest_hold}};
  // Before --set, so that an override is what the file says whatever the effects did.
  apply_effects(run, in.effects);
  json effects = json::object();
  for (const auto& [name, theta] : in.effects) effects[name] = theta == 0 ? 0.0 : theta;
  json overrides = json::array();
  for (const auto& [path, value] : in.overrides) {
    if (path == "source" || path.rfind("source.", 0) == 0)
      throw InputError("command line", "--set " + path, "the provenance block cannot be set");
    apply_override(run, path, value);
    overrides.push_back(path + "=" + value);
  }
  json volume_scale = json::object();
  for (const auto& t : v.templates) volume_scale[t.clump.name] = t.volume_scale;
  run["source"] = {
      {"prepared_by", fmt::format("repose prepare {} (git {})", engine_version(), git_commit())},
      {"variety", in.variety_dir.string()},
      {"variety_name", v.name},
      {"volume_scale", volume_scale},
      {"size_distribution_enabled", v.size.enabled},
      {"container", in.container_file.string()},
      {"container_name", c.name},
      {"materials", in.materials_file.string()},
      {"engine_defaults", in.engine_defaults_file.string()},
      {"static_friction", in.static_friction},
      {"rolling_friction", in.rolling_friction},
      {"effects", effects},
      {"overrides", overrides},
      {"measure", c.measure}};
  // The file must load exactly as written: validate it now, naming the overridden result.
  parse_run(run,
            "assembled run (" + in.container_file.string() + " + " + in.variety_dir.string() + ")");
  return run;
}

}  // namespace repose::scenario
