// A test container of the paper as data (data/containers/*.json, docs/scenarios.md): its
// geometry and wall materials, how it is filled, when and how fast its wall is lifted, when the
// run ends, and how the heap is measured. Reading validates all of it, so that a run is never
// assembled from a container that would put kernels outside it or lift a wall downwards; every
// problem is an InputError naming the file and the field.
#pragma once
#include <array>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "repose/measure/measure_config.hpp"

namespace repose::scenario {

enum class ContainerType { kBox, kCylinder };

struct BoxGeometry {
  double length = 0, width = 0, height = 0;  // x from 0, y from 0, z from the floor at 0
  double baffle_x = 0;                       // baffle plane; kernels are generated at x < baffle_x
};

struct CylinderGeometry {
  double inner_diameter = 0, height = 0;
  std::array<double, 2> axis{0, 0};  // x, y of the vertical axis; the shell stands on z = 0
};

struct FillSpec {
  int count = 0;               // kernels generated
  double generation_time = 0;  // s over which they are generated (from t = 0)
  int batches = 1;
  std::array<double, 2> z_range{0, 0};  // generation region, m above the floor
  std::array<double, 3> velocity{0, 0, 0};
};

struct LiftSpec {
  double start = 0;   // s: the release (the fill has settled)
  double speed = 0;   // m/s upward
  double travel = 0;  // m the wall rises before it stops
};

struct StopSettings {
  double max_time = 0, min_time = 0, rest_kinetic_energy = 0, rest_hold = 0;
};

struct Container {
  std::filesystem::path file;
  std::string name;
  ContainerType type = ContainerType::kBox;
  BoxGeometry box;
  CylinderGeometry cylinder;
  std::string wall_material, floor_material;
  FillSpec fill;
  LiftSpec lift;
  StopSettings stop;
  nlohmann::json measure;  // the "measure" block, verbatim (validated by repose measure's parser)
  measure::MeasureConfig measure_config;
  nlohmann::json json;  // the whole file, for provenance
};

Container load_container(const std::filesystem::path& file);
Container parse_container(const nlohmann::json& j, const std::string& file);

// The container's walls, generation region and stop rule as run-file JSON members.
nlohmann::json container_walls(const Container& c);
nlohmann::json container_insertion_region(const Container& c);
// Name of the wall that is lifted ("baffle" or "cylinder") and of the bottom plate ("floor").
std::string lifted_wall_name(const Container& c);

}  // namespace repose::scenario
