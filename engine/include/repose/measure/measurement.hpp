// The measurement of one simulation result: the slice angles as the paper measures them, the
// angle of an averaged surface (cylinder: over all azimuths; box: across the width), heap and fill
// observables, and what each fit used.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/measure/flank_fit.hpp"
#include "repose/measure/measure_config.hpp"
#include "repose/measure/state_file.hpp"

namespace repose::measure {

struct Observable {
  std::string name;
  double value;
  std::string unit;
};

struct Measurement {
  std::vector<Observable> observables;  // in report order; "angle" first
  std::vector<FlankFit> flanks;         // box: x+ (or x-); cylinder: x-, x+, y-, y+
  // Fit on the averaged profile: cylinder "cone" (azimuth-averaged), box "width" (averaged across
  // width_range, when given). The steadier observable, averaged_angle.
  std::optional<FlankFit> averaged;
  double kernel_size = 0, sphere_diameter = 0;
  const Observable& at(const std::string& name) const;  // throws std::out_of_range
};

// `release` is needed only when the config asks for fill observables.
Measurement measure_state(const ParticleState& final_state, const ParticleState* release,
                          const MeasureConfig& c);

// Reads `group` (normally "final"; /release when fill observables are asked for) and measures;
// every error names the file.
Measurement measure_file(const std::filesystem::path& result, const MeasureConfig& c,
                         const std::string& group = "final");

nlohmann::json to_json(const Measurement& m);

}  // namespace repose::measure
