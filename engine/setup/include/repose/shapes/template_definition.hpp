// The clump template file the engine reads: {"name", "material", "spheres": [[x, y, z, r], ...]}
// in metres, body frame, plus optional provenance ("source", "build"). The engine moves a
// template to its centre of mass and principal axes itself.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/clump/mass_properties.hpp"
#include "repose/shapes/sphere_fill.hpp"

namespace repose::shapes {

struct TemplateDefinition {
  std::string name;
  std::string material;
  std::vector<Sphere> spheres;
  nlohmann::json provenance = nlohmann::json::object();  // "source", "build", ... kept verbatim
};

nlohmann::json to_json(const TemplateDefinition& t);

// Validates and reads one template; `file` and `where` (e.g. "templates[2]") make the field
// names in InputError messages point at the offending value.
TemplateDefinition template_from_json(const nlohmann::json& j, const std::string& file,
                                 const std::string& where = "");

// What a fill measured, for the "build" record of a template.
nlohmann::json to_json(const FillReport& r);

}  // namespace repose::shapes
