// A corn variety is a folder: variety.json (mix, size distribution, material, notes), a shapes
// file of clump templates, and measured.csv (long form). Loading validates all of it, so that a
// run never starts on a variety that would fail or mislead later; every problem is an
// InputError naming the file and the field. Adding a variety is adding a folder
// (docs/varieties.md).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "repose/clump/mass_properties.hpp"
#include "repose/shapes/template_definition.hpp"
#include "repose/shapes/kernel_shapes.hpp"

namespace repose::variety {

struct VarietyTemplate {
  shapes::TemplateDefinition clump;  // spheres already scaled by volume_scale
  double volume_scale = 1.0;    // model volume / built volume (paper §2.1.3 hook)
  MassProperties mass;          // of the union, with the material's density
};

struct MixEntry {
  std::string template_name;
  shapes::ShapeClass shape_class;
  double weight = 0;  // by number
  double share = 0;   // weight / total
  std::optional<double> measured_share_percent;
};

struct SizeDistribution {
  bool enabled = false;
  std::string distribution = "normal";
  double mean = 1.0, relative_sd = 0.0, truncate_at_sd = 3.0;
};

struct Measurement {
  std::string container, observable;
  int replicate = 0;
  double value = 0;
  std::string unit;
};

struct ObservableSummary {
  std::string container, observable, unit;
  int n = 0;
  double mean = 0, sd = 0;  // sd with n - 1 (0 when n = 1)
};

// A counted fill whose height the volume scales reproduce (docs/varieties.md, step 6).
struct FillCalibration {
  std::string container;  // container file stem, e.g. acrylic_box
  long count = 0;         // kernels poured
  double target_height = 0;  // m, what `count` real kernels reach at the variety's bulk density
};

struct Variety {
  std::filesystem::path dir;
  std::string name, description, material;
  double material_density = 0;  // kg/m^3, from the materials file
  std::vector<VarietyTemplate> templates;
  std::filesystem::path shapes_file;  // the one variety.json names
  // volume_scale is calibrated for one shapes file (the fill height of its models); its
  // shapes_sha256 names that file's bytes, so `repose variety check` can tell a stale scale.
  bool has_volume_scale = false;
  std::optional<std::string> volume_scale_shapes_sha256;
  std::optional<FillCalibration> fill;
  std::vector<MixEntry> mix;
  SizeDistribution size;
  std::vector<Measurement> measured;

  const VarietyTemplate* find_template(const std::string& name) const;
  std::vector<ObservableSummary> summarise_measured() const;
};

Variety load_variety(const std::filesystem::path& dir, const std::filesystem::path& materials);

// measured.csv alone: header container,observable,replicate,value,unit (any column order);
// units are checked against the observable (angles in deg, lengths in m, fractions in 1).
std::vector<Measurement> read_measured_csv(const std::filesystem::path& file);

}  // namespace repose::variety
