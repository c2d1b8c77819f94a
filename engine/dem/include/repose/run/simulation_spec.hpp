// Everything a simulation needs, resolved from the run file (see docs/run-file.md).
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "repose/clump/clump_template.hpp"
#include "repose/contact/contact_choice.hpp"
#include "repose/materials/material.hpp"
#include "repose/types.hpp"
#include "repose/walls/wall.hpp"

namespace repose {

struct ParticleInit {
  int template_id = 0;
  Vec3 position{0, 0, 0};
  Quat orientation = Quat::Identity();
  Vec3 velocity{0, 0, 0};
  Vec3 angular_velocity{0, 0, 0};
  double scale = 1.0;
};

// Where an insertion places clump centres (the clump must lie fully inside).
struct Region {
  enum class Type { kBox, kCylinder } type = Type::kBox;
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};      // box
  double cx = 0, cy = 0, radius = 0;  // vertical cylinder, z from lo.z() to hi.z()
};

// Size factor of inserted clumps: normal(mean, std) truncated to mean +- 3 std.
struct ScaleDistribution {
  double mean = 1.0;
  double std = 0.0;
  double min() const { return mean - 3 * std; }
  double max() const { return mean + 3 * std; }
};

struct InsertionSpec {
  Region region;
  int count = 0;
  double start = 0;
  double duration = 0;
  int batches = 1;
  Vec3 velocity{0, 0, 0};
  std::vector<std::pair<int, double>> mix;  // template id, share by number
  ScaleDistribution scale;
  int attempts_per_particle = 200;
};

struct OutputSpec {
  double timeseries_interval = 0.005;  // s of simulated time
  double snapshot_interval = 0;        // 0: no snapshots
  double progress_interval = 5;        // s of wall time between progress lines
};

struct StopSpec {
  double max_time = 1.0;
  double min_time = 0;             // never stop for rest before this
  std::vector<int> clear_walls;    // walls whose lowest point must be above the heap top
  double rest_kinetic_energy = 0;  // mean KE per clump (J) below which the heap is at rest; 0: off
  double rest_hold = 0.1;          // s the heap must stay at rest
};

struct SimulationSpec {
  std::string name = "run";
  std::string input_file;
  nlohmann::json input;  // the resolved input, recorded in every artefact
  std::uint64_t seed = 1;
  int threads = 1;
  Vec3 gravity{0, 0, -9.81};
  double time_step = 0;      // s
  double step_fraction = 0;  // time_step / rayleigh_time
  double rayleigh_time = 0;
  double stiffness_scale = 1.0;
  double skin = 0;  // Verlet skin (m); 0: chosen from the smallest sphere
  ContactChoice contact = default_contact_choice();  // the contact law's sub-models
  MaterialTable materials;
  std::vector<ClumpTemplate> templates;
  std::vector<Wall> walls;
  std::vector<ParticleInit> particles;
  std::vector<InsertionSpec> insertions;
  OutputSpec output;
  StopSpec stop;
};

// The largest step, as a fraction of the Rayleigh time, that a run may use.
inline constexpr double kMaxRayleighFraction = 0.5;

}  // namespace repose
