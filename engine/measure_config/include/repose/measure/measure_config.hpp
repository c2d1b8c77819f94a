// How a container's heap is measured: the "measure" block of a container data file, or a file of
// its own (docs/measurement.md lists every field).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

namespace repose::measure {

using Vec2 = Eigen::Vector2d;

// Horizontal region filled before release: a rectangle [x0,x1] x [y0,y1] or a disc.
struct FillRegion {
  bool disc = false;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // rectangle
  Vec2 centre{0, 0};
  double radius = 0;  // disc
  double area() const;
};


enum class Method { slope, cone };

struct MeasureConfig {
  Method method = Method::cone;
  double floor_z = 0;
  double slice_thickness = 0.02;
  double bin_width = 0.002;
  double band_low = 0.25, band_high = 0.75;  // fit_band
  double smoothing = 0.008;
  // A heap lower than this many kernel sizes is a flat bed. One, not two: full-scale cylinder heaps
  // at mu_s 0.1 are 21-25 mm high, 1.9-2.2 kernel sizes, with flanks of 6-19 bins (a single layer
  // of kernels lying flat is about half a kernel size).
  double min_heap_kernels = 1;
  int min_points = 6;
  double band_limit_low = 0.10, band_limit_high = 0.90;  // fit_band_limit
  double band_step = 0.05;                               // fit_band_step
  // slope (box)
  int slope_sign = +1;  // slope_direction "+x" (+1) or "-x" (-1)
  double slice_y = 0;
  double baffle_x = 0;
  bool has_profile_range = false;
  std::pair<double, double> profile_range{0, 0};
  double wall_margin = 0;
  // [y0, y1] across which the profile is averaged for averaged_angle (needs profile_range)
  bool has_width_range = false;
  std::pair<double, double> width_range{0, 0};
  // cone (cylinder)
  Vec2 axis{0, 0};
  double cone_cell_arc = 0.02;
  std::optional<double> base_height;  // default: the median sphere diameter
  // fill height and bulk density from /release, when given
  std::optional<FillRegion> fill_region;

  nlohmann::json to_json() const;
};

// `source` names the file in errors. Unknown fields are errors, so a misspelt field is not
// silently replaced by its default.
MeasureConfig parse_measure_config(const nlohmann::json& j, const std::string& source);
// A file holding the block itself or an object with a "measure" member (a container file).
MeasureConfig read_measure_config(const std::filesystem::path& path);

}  // namespace repose::measure
