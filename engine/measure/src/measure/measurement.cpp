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

// Measures one part of the heap. A MeasurementError stops the measurement (named by its own field,
// or the part's when it has none), or with leave_out is recorded against the observables the
// part would have given.
template <class Part>
bool measure_part(Measurement& m, Unmeasurable unmeasurable, const std::string& field,
                  std::vector<std::string> observables, Part&& part,
                  const Profile* profile = nullptr) {
  try {
    part();
    return true;
  } catch (const MeasurementError& e) {
    if (unmeasurable == Unmeasurable::stop)
      throw MeasurementError("", e.field().empty() ? field : e.field(), e.detail());
    Unmeasured u{field, std::move(observables), e.detail(), {}};
    if (profile) {
      for (std::size_t i = 0; i < profile->size(); ++i)
        u.profile.emplace_back(profile->centre(i), profile->height[i]);
    }
    m.unmeasured.push_back(std::move(u));
    return false;
  }
}

void measure_box(const ParticleState& s, const MeasureConfig& c, Measurement& m,
                 Unmeasurable unmeasurable) {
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
  const std::string flank = c.slope_sign > 0 ? "x+" : "x-";
  if (measure_part(m, unmeasurable, "slice", {"angle", "angle_se"},
                   [&] { profile = slice_profile(s, g); })) {
    measure_part(
        m, unmeasurable, flank, {"angle", "angle_se"},
        [&] {
          m.flanks.push_back(fit_flank(profile, c.slope_sign, o, flank));
          m.observables.push_back({"angle", m.flanks.back().angle_deg, "deg"});
          m.observables.push_back({"angle_se", m.flanks.back().angle_se_deg, "deg"});
        },
        &profile);
  }
  if (c.has_width_range) {
    SliceGeometry across = g;
    across.origin = Vec2(0, 0);
    Profile averaged;
    measure_part(
        m, unmeasurable, "width", {"averaged_angle", "averaged_angle_se"},
        [&] {
          averaged = width_averaged_profile(s, across, c.width_range.first, c.width_range.second);
          m.averaged = fit_flank(averaged, c.slope_sign, o, "width");
          m.observables.push_back({"averaged_angle", m.averaged->angle_deg, "deg"});
          m.observables.push_back({"averaged_angle_se", m.averaged->angle_se_deg, "deg"});
        },
        &averaged);
  }
  m.observables.push_back({"heap_height", heap_height(s, c.floor_z), "m"});
  m.observables.push_back(
      {"discharged_fraction", discharged_fraction(s, c.baffle_x, c.slope_sign), "1"});
}

void measure_cylinder(const ParticleState& s, const MeasureConfig& c, Measurement& m,
                      Unmeasurable unmeasurable) {
  const auto o = flank_options(c, m.kernel_size);
  // x then y, each minus then plus flank: the order of the paper's Table 4. The slice method's
  // angle is the mean of all four: with one missing it is left out, not averaged over three.
  const char* names[] = {"angle_x1", "angle_x2", "angle_y1", "angle_y2"};
  std::vector<std::optional<double>> angles;
  for (int axis = 0; axis < 2; ++axis) {
    SliceGeometry g;
    g.origin = c.axis;
    g.direction = axis == 0 ? Vec2(1, 0) : Vec2(0, 1);
    g.thickness = c.slice_thickness;
    g.bin_width = c.bin_width;
    g.floor_z = c.floor_z;
    const std::string a = axis == 0 ? "x" : "y";
    const std::string minus = names[2 * axis], plus = names[2 * axis + 1];
    Profile profile;
    if (!measure_part(m, unmeasurable, a + " slice", {"angle", minus, plus},
                      [&] { profile = slice_profile(s, g); })) {
      angles.resize(angles.size() + 2);
      continue;
    }
    for (const int direction : {-1, +1}) {
      const std::string flank = a + (direction < 0 ? "-" : "+");
      angles.emplace_back();
      measure_part(
          m, unmeasurable, flank, {"angle", direction < 0 ? minus : plus},
          [&] {
            m.flanks.push_back(fit_flank(profile, direction, o, flank));
            angles.back() = m.flanks.back().angle_deg;
          },
          &profile);
    }
  }
  double sum = 0;
  bool all_four = true;
  for (const auto& angle : angles) {
    all_four = all_four && angle.has_value();
    sum += angle.value_or(0);
  }
  if (all_four) m.observables.push_back({"angle", sum / 4, "deg"});
  for (std::size_t i = 0; i < 4; ++i)
    if (angles[i]) m.observables.push_back({names[i], *angles[i], "deg"});

  RadialGeometry rg;
  rg.axis = c.axis;
  rg.bin_width = c.bin_width;
  rg.cell_arc = c.cone_cell_arc;
  rg.floor_z = c.floor_z;
  Profile radial;
  measure_part(
      m, unmeasurable, "cone",
      {"cone_angle", "cone_angle_se", "averaged_angle", "averaged_angle_se", "heap_base_radius"},
      [&] {
        radial = radial_profile(s, rg);
        m.averaged = fit_flank(radial, +1, o, "cone");
      },
      &radial);
  if (m.averaged) {
    m.observables.push_back({"cone_angle", m.averaged->angle_deg, "deg"});
    m.observables.push_back({"cone_angle_se", m.averaged->angle_se_deg, "deg"});
    // The same value under the name both containers share, so one response serves both.
    m.observables.push_back({"averaged_angle", m.averaged->angle_deg, "deg"});
    m.observables.push_back({"averaged_angle_se", m.averaged->angle_se_deg, "deg"});
  }
  m.observables.push_back({"heap_height", heap_height(s, c.floor_z), "m"});
  if (m.averaged) {
    const double base = c.base_height.value_or(m.sphere_diameter);
    m.observables.push_back({"heap_base_radius", base_radius(radial, base, c.smoothing), "m"});
  }
}

}  // namespace

Measurement measure_state(const ParticleState& s, const ParticleState* release,
                          const MeasureConfig& c, Unmeasurable unmeasurable) {
  Measurement m;
  m.kernel_size = median_kernel_size(s);
  m.sphere_diameter = median_sphere_diameter(s);
  if (c.method == Method::slope)
    measure_box(s, c, m, unmeasurable);
  else
    measure_cylinder(s, c, m, unmeasurable);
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
                         const std::string& group, Unmeasurable unmeasurable) {
  const auto final_state = read_state(result, group);
  std::optional<ParticleState> release;
  if (c.fill_region) release = read_state(result, "release");
  try {
    return measure_state(final_state, release ? &*release : nullptr, c, unmeasurable);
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
  for (const auto& u : m.unmeasured) {
    if (u.profile.empty()) continue;  // a slice with nothing in it has no profile to show
    nlohmann::json p = nlohmann::json::array();
    for (const auto& [x, z] : u.profile) p.push_back({x, z});
    nlohmann::json f{{"name", u.field}, {"fitted", false}, {"reason", u.reason}, {"profile", p}};
    j["flanks"].push_back(f);
  }
  if (m.averaged) j["averaged"] = fit_json(*m.averaged);
  if (!m.unmeasured.empty()) {
    auto& list = j["unmeasured"];
    list = nlohmann::json::array();
    for (const auto& u : m.unmeasured)
      list.push_back({{"field", u.field}, {"observables", u.observables}, {"reason", u.reason}});
  }
  j["kernel_size"] = {{"value", m.kernel_size}, {"unit", "m"}};
  j["sphere_diameter"] = {{"value", m.sphere_diameter}, {"unit", "m"}};
  return j;
}

}  // namespace repose::measure
