#include "repose/shapes/template_definition.hpp"

#include <cmath>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::shapes {

nlohmann::json to_json(const TemplateDefinition& t) {
  nlohmann::json j = t.provenance.is_object() ? t.provenance : nlohmann::json::object();
  j["name"] = t.name;
  j["material"] = t.material;
  auto& s = j["spheres"] = nlohmann::json::array();
  for (const auto& sp : t.spheres)
    s.push_back({sp.center.x(), sp.center.y(), sp.center.z(), sp.radius});
  return j;
}

TemplateDefinition template_from_json(const nlohmann::json& j, const std::string& file,
                                 const std::string& where) {
  const std::string pre = where.empty() ? "" : where + ".";
  if (!j.is_object()) throw InputError(file, where, "a template must be a JSON object");
  TemplateDefinition t;
  for (const char* key : {"name", "material"}) {
    if (!j.contains(key) || !j[key].is_string() || j[key].get<std::string>().empty())
      throw InputError(file, pre + key, "missing or not a non-empty string");
  }
  t.name = j["name"];
  t.material = j["material"];
  if (!j.contains("spheres") || !j["spheres"].is_array() || j["spheres"].empty())
    throw InputError(file, pre + "spheres", "missing or empty: expected [[x, y, z, r], ...] in m");
  const auto& arr = j["spheres"];
  for (size_t n = 0; n < arr.size(); ++n) {
    const std::string field = fmt::format("{}spheres[{}]", pre, n);
    if (!arr[n].is_array() || arr[n].size() != 4)
      throw InputError(file, field, "expected [x, y, z, r] in m");
    double v[4];
    for (int k = 0; k < 4; ++k) {
      if (!arr[n][k].is_number())
        throw InputError(file, fmt::format("{}[{}]", field, k), "not a number");
      v[k] = arr[n][k].get<double>();
      if (!std::isfinite(v[k]))
        throw InputError(file, fmt::format("{}[{}]", field, k), "not finite");
    }
    if (!(v[3] > 0))
      throw InputError(file, field + "[3]", fmt::format("radius {} must be positive (m)", v[3]));
    t.spheres.push_back({Vec3(v[0], v[1], v[2]), v[3]});
  }
  t.provenance = j;
  for (const char* key : {"name", "material", "spheres"}) t.provenance.erase(key);
  return t;
}

nlohmann::json to_json(const FillReport& r) {
  return {{"solid_volume_m3", r.solid_volume},
          {"solid_volume_exact", r.solid_volume_exact},
          {"solid_voxel_volume_m3", r.solid_voxel_volume},
          {"union_volume_m3", r.union_volume},
          {"volume_error", r.volume_error},
          {"covered_fraction", r.covered_fraction},
          {"outside_fraction", r.outside_fraction},
          {"extent_m", {r.extent.x(), r.extent.y(), r.extent.z()}},
          {"fill_voxel_m", r.fill_spacing},
          {"eval_voxel_m", r.eval_spacing}};
}

}  // namespace repose::shapes
