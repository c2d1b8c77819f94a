#include "repose/shapes/builder.hpp"

#include <cstdint>
#include <set>

#include <fmt/core.h>

#include "repose/io/json_file.hpp"
#include "repose/error.hpp"
#include "repose/shapes/mesh.hpp"
#include "repose/version.hpp"

namespace repose::shapes {

TemplateDefinition build_template(const BuildRequest& rq) {
  std::unique_ptr<Solid> solid;
  nlohmann::json build;
  if (rq.shape_class) {
    solid = make_kernel_solid(*rq.shape_class, rq.size);
    build["class"] = to_string(*rq.shape_class);
    build["size_m"] = {rq.size.x(), rq.size.y(), rq.size.z()};
  } else {
    solid = std::make_unique<MeshSolid>(read_stl(rq.stl), rq.stl);
    build["stl"] = rq.stl;
  }
  FillResult fill = fill_with_spheres(*solid, rq.fill);
  build["algorithm"] =
      "greedy voxel sphere fill: maximise newly covered inside volume minus outside volume "
      "(repose shapes, docs/shapes.md)";
  build["spheres_requested"] = rq.fill.spheres;
  build["spheres_used"] = fill.spheres.size();
  build["resolution"] = rq.fill.resolution;
  build["radius_growth"] = rq.fill.radius_growth;
  build["outside_weight"] = rq.fill.outside_weight;
  build["fit"] = to_json(fill.report);
  double length_scale = 1;
  if (rq.target_volume) {
    length_scale = scale_to_volume(fill.spheres, *rq.target_volume);
    build["target_volume_m3"] = *rq.target_volume;
  }
  // The fit numbers above describe the unscaled model against its solid; scaling is recorded
  // separately so the two are never confused.
  build["length_scale"] = length_scale;
  build["volume_scale"] = length_scale * length_scale * length_scale;
  build["model_volume_m3"] = union_mass_properties(fill.spheres, 1.0).volume;
  build["engine"] = fmt::format("repose {} (git {})", engine_version(), git_commit());

  TemplateDefinition t;
  t.name = rq.name;
  t.material = rq.material;
  t.spheres = std::move(fill.spheres);
  if (!rq.source.is_null()) t.provenance["source"] = rq.source;
  t.provenance["build"] = std::move(build);
  return t;
}

namespace {

using io::allow_only;

double positive_number(const nlohmann::json& j, const std::string& file, const std::string& field) {
  if (!j.is_number() || !(j.get<double>() > 0))
    throw InputError(file, field, "must be a positive number");
  return j.get<double>();
}
// A count given in a spec file: an integer in [lo, hi], checked before the cast to int.
int count_field(const nlohmann::json& j, const std::string& file, const std::string& field, int lo,
                int hi) {
  if (!j.is_number_integer() || (j.is_number_unsigned() && j.get<std::uint64_t>() > 1u << 30) ||
      j.get<long>() < lo || j.get<long>() > hi)
    throw InputError(file, field,
                     fmt::format("must be an integer in {}..{}, got {}", lo, hi, j.dump()));
  return static_cast<int>(j.get<long>());
}

std::string string_field(const nlohmann::json& j, const std::string& key,
                         const std::string& fallback, const std::string& file,
                         const std::string& field) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_string() || j[key].get<std::string>().empty())
    throw InputError(file, field, "must be a non-empty string");
  return j[key].get<std::string>();
}
}  // namespace

nlohmann::json build_shapes_file(const nlohmann::json& spec, const std::string& file) {
  if (!spec.is_object() || !spec.contains("templates") || !spec["templates"].is_array())
    throw InputError(file, "templates", "missing or not an array");
  allow_only(spec, {"templates", "fill", "material", "source", "notes", "literature"}, file, "");
  FillOptions defaults;
  if (spec.contains("fill")) {
    const auto& f = spec["fill"];
    if (!f.is_object()) throw InputError(file, "fill", "must be an object");
    allow_only(f, {"spheres", "resolution", "source"}, file, "fill");
    if (f.contains("spheres"))
      defaults.spheres = count_field(f["spheres"], file, "fill.spheres", 1, kMaxSpheres);
    if (f.contains("resolution"))
      defaults.resolution =
          count_field(f["resolution"], file, "fill.resolution", kMinResolution, kMaxResolution);
  }
  const std::string material = string_field(spec, "material", "corn", file, "material");
  nlohmann::json out{{"templates", nlohmann::json::array()}};
  if (spec.contains("source")) out["source"] = spec["source"];
  const auto& list = spec["templates"];
  std::set<std::string> names;
  for (size_t n = 0; n < list.size(); ++n) {
    const auto& e = list[n];
    const std::string at = fmt::format("templates[{}]", n);
    if (!e.is_object()) throw InputError(file, at, "must be an object");
    allow_only(e, {"name", "class", "size_m", "spheres", "target_volume_m3", "source", "notes"},
               file, at);
    BuildRequest rq;
    rq.fill = defaults;
    rq.material = material;
    if (!e.contains("name") || !e["name"].is_string())
      throw InputError(file, at + ".name", "missing or not a string");
    rq.name = e["name"];
    if (!names.insert(rq.name).second)
      throw InputError(file, at + ".name", fmt::format("template '{}' appears twice", rq.name));
    if (!e.contains("class") || !e["class"].is_string())
      throw InputError(file, at + ".class", "missing or not a string");
    const std::string cls = e["class"];
    rq.shape_class = parse_shape_class(cls);
    if (!rq.shape_class)
      throw InputError(file, at + ".class", fmt::format("unknown shape class '{}'", cls));
    if (!e.contains("size_m") || !e["size_m"].is_array() || e["size_m"].size() != 3)
      throw InputError(file, at + ".size_m", "expected [L, W, T] in m");
    for (int k = 0; k < 3; ++k)
      rq.size[k] = positive_number(e["size_m"][k], file, fmt::format("{}.size_m[{}]", at, k));
    if (e.contains("spheres"))
      rq.fill.spheres = count_field(e["spheres"], file, at + ".spheres", 1, kMaxSpheres);
    if (e.contains("target_volume_m3"))
      rq.target_volume = positive_number(e["target_volume_m3"], file, at + ".target_volume_m3");
    if (e.contains("source")) rq.source = e["source"];
    out["templates"].push_back(to_json(build_template(rq)));
  }
  return out;
}

}  // namespace repose::shapes
