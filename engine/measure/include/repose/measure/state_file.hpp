// The particle state that `repose measure` reads from a result file (docs/hdf5-layout.md), and a
// writer of the same layout, so heaps made by other means (synthetic heaps in tests, states
// converted from other codes) can be measured exactly like the engine's output.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "repose/types.hpp"

namespace repose::measure {

struct ClumpTemplate {
  std::string name;
  double mass = 0;                       // kg, at scale 1
  std::vector<Eigen::Vector4d> spheres;  // body frame (x, y, z, radius), unscaled
};

// One group of a result file (/final, /release, /snapshots/<i>). Spheres are in clump order.
struct ParticleState {
  std::vector<Vec3> sphere_position;  // m, world
  std::vector<double> sphere_radius;  // m, scaled
  std::vector<int> sphere_clump;      // owning clump index
  std::vector<Vec3> position;         // clump centres of mass
  std::vector<int> template_id;       // per clump, index into template_mass
  std::vector<double> scale;          // per clump size factor
  std::vector<double> template_mass;  // kg at scale 1, per template (from /templates/<k>)
  double time = 0;                    // s, the group's `time` attribute

  std::size_t clump_count() const { return position.size(); }
  std::size_t sphere_count() const { return sphere_radius.size(); }
  double clump_mass(std::size_t i) const;  // template mass * scale^3
};

// Reads `group` ("final", "release", ...) and the template masses. Throws InputError naming the
// file and the missing or inconsistent dataset.
ParticleState read_state(const std::filesystem::path& path, const std::string& group);

// What a minimal result file holds; the engine writes much more (meta, walls, time series) but
// only this is needed to measure.
struct StateFileContents {
  std::vector<ClumpTemplate> templates;
  ParticleState final_state;                   // written as /final
  std::optional<ParticleState> release_state;  // written as /release when present
  // Objects left out ("/final/scale", "/templates/0", "/release"): incomplete files, so that the
  // error paths of every reader of this layout can be tested without an HDF5 library of its own.
  std::vector<std::string> omit;
};

// Writes the layout of docs/hdf5-layout.md (format attributes, /templates, /final and /release
// with every dataset the layout lists: orientations identity, velocities zero). Atomic: written
// under a temporary name and renamed.
void write_state_file(const std::filesystem::path& path, const StateFileContents& contents);

// A state of single-sphere clumps, the building block of synthetic heaps: one template (a sphere
// of 4 mm at the origin) and each clump's scale = its radius / 4 mm, so that a clump's mass is
// density * 4/3 pi radius^3 as for a real sphere.
StateFileContents single_sphere_contents(const std::vector<Vec3>& centres,
                                         const std::vector<double>& radii, double density);

}  // namespace repose::measure
