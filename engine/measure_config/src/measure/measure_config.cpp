#include "repose/measure/measure_config.hpp"

#include <cmath>
#include <fstream>
#include <set>

#include "repose/io/json_file.hpp"
#include "repose/error.hpp"

namespace repose::measure {

double FillRegion::area() const {
  return disc ? M_PI * radius * radius : (x1 - x0) * (y1 - y0);
}

namespace {

class Fields {
 public:
  // `where`: the field this object is (empty for the config itself), named in every error.
  Fields(const nlohmann::json& j, std::string source, std::string where = "")
      : j_(j), source_(std::move(source)), where_(std::move(where)) {
    if (!j_.is_object())
      throw InputError(source_, where_,
                       where_.empty() ? "the measurement config must be an object"
                                      : "must be an object");
  }

  std::string name(const std::string& k) const { return where_.empty() ? k : where_ + "." + k; }

  bool has(const std::string& k) {
    seen_.insert(k);
    return j_.contains(k);
  }

  double number(const std::string& k, double fallback, bool positive = false) {
    if (!has(k)) return fallback;
    const auto& v = j_.at(k);
    if (!v.is_number()) throw InputError(source_, name(k), "must be a number");
    const double x = v.get<double>();
    if (positive && !(x > 0)) throw InputError(source_, name(k), "must be > 0");
    return x;
  }

  double required_number(const std::string& k) {
    if (!has(k)) throw InputError(source_, name(k), "required for this method");
    return number(k, 0);
  }

  std::pair<double, double> pair(const std::string& k) {
    seen_.insert(k);
    const auto& v = j_.at(k);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(source_, name(k), "must be an array of two numbers");
    return {v[0].get<double>(), v[1].get<double>()};
  }

  std::string string(const std::string& k) {
    if (!has(k)) throw InputError(source_, name(k), "required");
    if (!j_.at(k).is_string()) throw InputError(source_, name(k), "must be a string");
    return j_.at(k).get<std::string>();
  }

  void reject_unknown() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) throw InputError(source_, name(it.key()), "unknown field");
  }

  const nlohmann::json& at(const std::string& k) const { return j_.at(k); }
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json& j_;
  std::string source_, where_;
  std::set<std::string> seen_;
};

FillRegion parse_fill_region(const nlohmann::json& j, const std::string& source) {
  Fields f(j, source, "fill_region");
  FillRegion r;
  if (f.has("radius")) {
    r.disc = true;
    r.radius = f.number("radius", 0, true);
    if (f.has("center")) {
      auto c = f.pair("center");
      r.centre = Vec2(c.first, c.second);
    }
  } else {
    if (!f.has("x") || !f.has("y"))
      throw InputError(source, "fill_region", "needs either radius (disc) or x and y (rectangle)");
    std::tie(r.x0, r.x1) = f.pair("x");
    std::tie(r.y0, r.y1) = f.pair("y");
    if (!(r.x1 > r.x0) || !(r.y1 > r.y0))
      throw InputError(source, "fill_region", "x and y must be increasing ranges");
  }
  f.reject_unknown();
  return r;
}

}  // namespace

MeasureConfig parse_measure_config(const nlohmann::json& j, const std::string& source) {
  Fields f(j, source);
  MeasureConfig c;
  const std::string method = f.string("method");
  if (method == "slope")
    c.method = Method::slope;
  else if (method == "cone")
    c.method = Method::cone;
  else
    throw InputError(source, "method", "must be \"slope\" (box) or \"cone\" (cylinder)");
  c.floor_z = f.number("floor_z", 0);
  c.slice_thickness = f.number("slice_thickness", c.slice_thickness, true);
  c.bin_width = f.number("bin_width", c.bin_width, true);
  if (f.has("fit_band")) {
    std::tie(c.band_low, c.band_high) = f.pair("fit_band");
    if (!(0 <= c.band_low && c.band_low < c.band_high && c.band_high <= 1))
      throw InputError(source, "fit_band", "must be [low, high] with 0 <= low < high <= 1");
  }
  if (f.has("fit_band_limit")) {
    std::tie(c.band_limit_low, c.band_limit_high) = f.pair("fit_band_limit");
    if (!(0 <= c.band_limit_low && c.band_limit_low < c.band_limit_high && c.band_limit_high <= 1))
      throw InputError(source, "fit_band_limit", "must be [low, high] with 0 <= low < high <= 1");
  }
  c.band_step = f.number("fit_band_step", c.band_step);
  if (c.band_step < 0) throw InputError(source, "fit_band_step", "must be >= 0 (0: never widen)");
  c.smoothing = f.number("smoothing", c.smoothing, true);
  c.min_heap_kernels = f.number("min_heap_kernels", c.min_heap_kernels);
  const double min_points = f.number("min_points", c.min_points);
  // Checked before the cast to int, which would wrap a large value (undefined for 1e300).
  if (!(min_points >= 3 && min_points <= 1e6) || min_points != std::floor(min_points))
    throw InputError(source, "min_points", "must be an integer in 3..1000000");
  c.min_points = static_cast<int>(min_points);

  if (c.method == Method::slope) {
    const std::string dir = f.string("slope_direction");
    if (dir != "+x" && dir != "-x")
      throw InputError(source, "slope_direction", "must be \"+x\" or \"-x\"");
    c.slope_sign = dir == "+x" ? +1 : -1;
    c.slice_y = f.required_number("slice_y");
    c.baffle_x = f.required_number("baffle_x");
    if (f.has("profile_range")) {
      c.has_profile_range = true;
      c.profile_range = f.pair("profile_range");
      if (!(c.profile_range.second > c.profile_range.first))
        throw InputError(source, "profile_range", "must be an increasing range");
    }
    c.wall_margin = f.number("wall_margin", 0);
    if (f.has("width_range")) {
      c.has_width_range = true;
      c.width_range = f.pair("width_range");
      if (!(c.width_range.second > c.width_range.first))
        throw InputError(source, "width_range", "must be an increasing range");
      if (!c.has_profile_range)
        throw InputError(source, "width_range",
                         "needs profile_range: the averaged slabs must share their bins");
    }
  } else {
    if (f.has("axis")) {
      auto a = f.pair("axis");
      c.axis = Vec2(a.first, a.second);
    }
    c.cone_cell_arc = f.number("cone_cell_arc", c.slice_thickness, true);
    if (f.has("base_height")) c.base_height = f.number("base_height", 0, true);
  }
  if (f.has("fill_region")) c.fill_region = parse_fill_region(f.at("fill_region"), source);
  f.reject_unknown();
  return c;
}

MeasureConfig read_measure_config(const std::filesystem::path& path) {
  const nlohmann::json j = io::read_json_file(path, "measurement config");
  if (j.is_object() && j.contains("measure"))
    return parse_measure_config(j.at("measure"), path.string());
  return parse_measure_config(j, path.string());
}

nlohmann::json MeasureConfig::to_json() const {
  nlohmann::json j;
  j["method"] = method == Method::slope ? "slope" : "cone";
  j["floor_z"] = floor_z;
  j["slice_thickness"] = slice_thickness;
  j["bin_width"] = bin_width;
  j["fit_band"] = {band_low, band_high};
  j["smoothing"] = smoothing;
  j["min_heap_kernels"] = min_heap_kernels;
  j["min_points"] = min_points;
  j["fit_band_limit"] = {band_limit_low, band_limit_high};
  j["fit_band_step"] = band_step;
  if (method == Method::slope) {
    j["slope_direction"] = slope_sign > 0 ? "+x" : "-x";
    j["slice_y"] = slice_y;
    j["baffle_x"] = baffle_x;
    if (has_profile_range) j["profile_range"] = {profile_range.first, profile_range.second};
    j["wall_margin"] = wall_margin;
    if (has_width_range) j["width_range"] = {width_range.first, width_range.second};
  } else {
    j["axis"] = {axis.x(), axis.y()};
    j["cone_cell_arc"] = cone_cell_arc;
    if (base_height) j["base_height"] = *base_height;
  }
  if (fill_region) {
    const auto& r = *fill_region;
    if (r.disc)
      j["fill_region"] = {{"center", {r.centre.x(), r.centre.y()}}, {"radius", r.radius}};
    else
      j["fill_region"] = {{"x", {r.x0, r.x1}}, {"y", {r.y0, r.y1}}};
  }
  return j;
}

}  // namespace repose::measure
