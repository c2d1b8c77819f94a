// The measurement of one simulation result: the slice angles as the paper measures them, the
// angle of an averaged surface (cylinder: over all azimuths; box: across the width), heap and fill
// observables, and what each fit used.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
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

// A part of the heap that could not be measured, kept when the caller asks for a partial
// measurement (Unmeasurable::leave_out): its observables are left out, not guessed.
struct Unmeasured {
  std::string field;                               // "y-", "x slice", "cone", "/release", ...
  std::vector<std::string> observables;            // what it takes out of the measurement
  std::string reason;                              // the MeasurementError's detail
  std::vector<std::pair<double, double>> profile;  // (u, height) of the profile not fitted, if any
};

// What a state that cannot be measured in part does: stop (an error, the default) or leave out
// the observables of that part. A sensitivity probe of a candidate effect (a cohesive heap of a
// few hundred kernels) can leave one flank flat; the other observables still carry its
// signature, and a missing cell is something the discrepancy can account for.
enum class Unmeasurable { stop, leave_out };

struct Measurement {
  std::vector<Observable> observables;  // in report order; "angle" first
  std::vector<FlankFit> flanks;         // box: x+ (or x-); cylinder: x-, x+, y-, y+
  // Fit on the averaged profile: cylinder "cone" (azimuth-averaged), box "width" (averaged across
  // width_range, when given). The steadier observable, averaged_angle.
  std::optional<FlankFit> averaged;
  std::vector<Unmeasured> unmeasured;  // only with Unmeasurable::leave_out
  double kernel_size = 0, sphere_diameter = 0;
  const Observable& at(const std::string& name) const;  // throws std::out_of_range
};

// `release` is needed only when the config asks for fill observables.
Measurement measure_state(const ParticleState& final_state, const ParticleState* release,
                          const MeasureConfig& c, Unmeasurable unmeasurable = Unmeasurable::stop);

// Reads `group` (normally "final"; /release when fill observables are asked for) and measures;
// every error names the file.
Measurement measure_file(const std::filesystem::path& result, const MeasureConfig& c,
                         const std::string& group = "final",
                         Unmeasurable unmeasurable = Unmeasurable::stop);

nlohmann::json to_json(const Measurement& m);

}  // namespace repose::measure
