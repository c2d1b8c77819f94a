// From a shape description (class and L x W x T) or a closed STL mesh to a clump template whose
// "build" record says how it was made and how well it reproduces its solid.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "repose/shapes/template_definition.hpp"
#include "repose/shapes/kernel_shapes.hpp"
#include "repose/shapes/sphere_fill.hpp"

namespace repose::shapes {

struct BuildRequest {
  std::string name;
  std::string material = "corn";
  std::optional<ShapeClass> shape_class;  // either this and size ...
  Vec3 size{0, 0, 0};                     // L, W, T in m
  std::string stl;                        // ... or a mesh file
  FillOptions fill;
  std::optional<double> target_volume;  // m^3: scale the model uniformly to this volume
  nlohmann::json source;                // provenance kept with the template (string or object)
};

TemplateDefinition build_template(const BuildRequest& request);

// Builds every template of a spec file:
// {"material": "corn", "source": ..., "fill": {"spheres": N, "resolution": R},
//  "templates": [{"name", "class", "size_m": [L, W, T], "spheres"?, "target_volume_m3"?,
//                 "source"}, ...]}
// and returns the shapes file {"source", "templates": [...]}. Field errors are InputErrors
// naming spec_file.
nlohmann::json build_shapes_file(const nlohmann::json& spec, const std::string& spec_file);

}  // namespace repose::shapes
