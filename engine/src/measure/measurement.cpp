#include "repose/measure/measurement.hpp"

#include <numeric>
#include <stdexcept>

#include "repose/measure/heap_statistics.hpp"
#include "repose/measure/measurement_error.hpp"

namespace repose::measure {

const Observable& Measurement::at(const std::string& name) const {
  for (const auto& o : observables)
    if (o.name == name) return o;
  throw std::out_of_range("no observable " + name);
}

namespace {

FlankOptions flank_options(const MeasureConfig& c, double kernel_size) {
  FlankOptions o;
  o.band_low = c.band_low;
  o.band_high = c.band_high;
  o.smoothing = c.smoothing;
  o.min_height = c.min_heap_kernels * kernel_size;
  o.min_points = c.min_points;
  o.band_step = c.band_step;
  o.band_limit_low = c.band_limit_low;
  o.band_limit_high = c.band_limit_high;
  return o;
}

void measure_box(const ParticleState& s, const MeasureConfig& c, Measurement& m) {
  SliceGeometry g;
  g.origin = Vec2(0, c.slice_y);
  g.direction = Vec2(1, 0);
  g.thickness = c.slice_thickness;
  g.bin_width = c.bin_width;
  g.floor_z = c.floor_z;
  g.has_u_range = c.has_profile_range;
  g.u_range = c.profile_range;
  auto o = flank_options(c, m.kernel_size);
  o.edge_margin = c.wall_margin;
  Profile profile;
  try {
    profile = slice_profile(s, g);
  } catch (const MeasurementError& e) {
    throw MeasurementError("", "slice", e.detail());
  }
  m.flanks.push_back(fit_flank(profile, c.slope_sign, o, c.slope_sign > 0 ? "x+" : "x-"));
  m.observables.push_back({"angle", m.flanks[0].angle_deg, "deg"});
  m.observables.push_back({"angle_se", m.flanks[0].angle_se_deg, "deg"});
  if (c.has_width_range) {
    SliceGeometry across = g;
    across.origin = Vec2(0, 0);
    const auto averaged =
        width_averaged_profile(s, across, c.width_range.first, c.width_range.second);
    m.averaged = fit_flank(averaged, c.slope_sign, o, "width");
    m.observables.push_back({"averaged_angle", m.averaged->angle_deg, "deg"});
    m.observables.push_back({"averaged_angle_se", m.averaged->angle_se_deg, "deg"});
  }
  m.observables.push_back({"heap_height", heap_height(s, c.floor_z), "m"});
  m.observables.push_back(
      {"discharged_fraction", discharged_fraction(s, c.baffle_x, c.slope_sign), "1"});
}

void measure_cylinder(const ParticleState& s, const MeasureConfig& c, Measurement& m) {
  const auto o = flank_options(c, m.kernel_size);
  // x then y, each minus then plus flank: the order of the paper's Table 4.
  for (int axis = 0; axis < 2; ++axis) {
    SliceGeometry g;
    g.origin = c.axis;
    g.direction = axis == 0 ? Vec2(1, 0) : Vec2(0, 1);
    g.thickness = c.slice_thickness;
    g.bin_width = c.bin_width;
    g.floor_z = c.floor_z;
    const std::string a = axis == 0 ? "x" : "y";
    Profile profile;
    try {
      profile = slice_profile(s, g);
    } catch (const MeasurementError& e) {
      throw MeasurementError("", a + " slice", e.detail());
    }
    m.flanks.push_back(fit_flank(profile, -1, o, a + "-"));
    m.flanks.push_back(fit_flank(profile, +1, o, a + "+"));
  }
  double sum = 0;
  for (const auto& f : m.flanks) sum += f.angle_deg;
  m.observables.push_back({"angle", sum / 4, "deg"});
  const char* names[] = {"angle_x1", "angle_x2", "angle_y1", "angle_y2"};
  for (int i = 0; i < 4; ++i)
    m.observables.push_back({names[i], m.flanks[static_cast<std::size_t>(i)].angle_deg, "deg"});

  RadialGeometry rg;
  rg.axis = c.axis;
  rg.bin_width = c.bin_width;
  rg.cell_arc = c.cone_cell_arc;
  rg.floor_z = c.floor_z;
  const auto radial = radial_profile(s, rg);
  m.averaged = fit_flank(radial, +1, o, "cone");
  m.observables.push_back({"cone_angle", m.averaged->angle_deg, "deg"});
  m.observables.push_back({"cone_angle_se", m.averaged->angle_se_deg, "deg"});
  // The same value under the name both containers share, so one response serves both.
  m.observables.push_back({"averaged_angle", m.averaged->angle_deg, "deg"});
  m.observables.push_back({"averaged_angle_se", m.averaged->angle_se_deg, "deg"});
  m.observables.push_back({"heap_height", heap_height(s, c.floor_z), "m"});
  const double base = c.base_height.value_or(m.sphere_diameter);
  m.observables.push_back({"heap_base_radius", base_radius(radial, base, c.smoothing), "m"});
}

}  // namespace

Measurement measure_state(const ParticleState& s, const ParticleState* release,
                          const MeasureConfig& c) {
  Measurement m;
  m.kernel_size = median_kernel_size(s);
  m.sphere_diameter = median_sphere_diameter(s);
  if (c.method == Method::slope)
    measure_box(s, c, m);
  else
    measure_cylinder(s, c, m);
  if (c.fill_region) {
    if (!release) throw MeasurementError("", "/release", "fill observables need the release state");
    const double h = mean_surface_height(*release, *c.fill_region, c.floor_z, c.bin_width);
    if (!(h > 0)) throw MeasurementError("", "/release", "no kernels above the fill region");
    m.observables.push_back({"fill_height", h, "m"});
    m.observables.push_back(
        {"bulk_density", total_mass(*release) / (c.fill_region->area() * h), "kg/m^3"});
  }
  return m;
}

Measurement measure_file(const std::filesystem::path& result, const MeasureConfig& c,
                         const std::string& group) {
  const auto final_state = read_state(result, group);
  std::optional<ParticleState> release;
  if (c.fill_region) release = read_state(result, "release");
  try {
    return measure_state(final_state, release ? &*release : nullptr, c);
  } catch (const MeasurementError& e) {
    throw MeasurementError(result.string(), e.field(), e.detail());
  }
}

nlohmann::json to_json(const Measurement& m) {
  nlohmann::json j;
  j["format"] = "repose-measurement";
  j["format_version"] = 1;
  auto& obs = j["observables"];
  obs = nlohmann::json::object();
  for (const auto& o : m.observables) obs[o.name] = {{"value", o.value}, {"unit", o.unit}};
  auto fit_json = [](const FlankFit& f) {
    nlohmann::json p = nlohmann::json::array();
    for (const auto& [u, z] : f.profile) p.push_back({u, z});
    return nlohmann::json{{"name", f.name},
                          {"fitted", true},
                          {"angle", f.angle_deg},
                          {"angle_se", f.angle_se_deg},
                          {"slope", f.slope},
                          {"slope_se", f.slope_se},
                          {"intercept", f.intercept},
                          {"r2", f.r2},
                          {"residual_rms", f.residual_rms},
                          {"points", f.points},
                          {"crest_u", f.crest_u},
                          {"heap_height", f.heap_height},
                          {"fit_u_range", {f.fit_u_range.first, f.fit_u_range.second}},
                          {"fit_z_range", {f.fit_z_range.first, f.fit_z_range.second}},
                          {"fit_band", {f.fit_band.first, f.fit_band.second}},
                          {"band_widened", f.band_widened},
                          {"profile", p}};
  };
  j["flanks"] = nlohmann::json::array();
  for (const auto& f : m.flanks) j["flanks"].push_back(fit_json(f));
  if (m.averaged) j["averaged"] = fit_json(*m.averaged);
  j["kernel_size"] = {{"value", m.kernel_size}, {"unit", "m"}};
  j["sphere_diameter"] = {{"value", m.sphere_diameter}, {"unit", "m"}};
  return j;
}

}  // namespace repose::measure
