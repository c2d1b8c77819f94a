// Writes the result file while a run goes on: /release and snapshots as they happen, the rest at
// the end. Everything goes to a temporary name; finish() renames it, so a killed run leaves no
// file that looks complete.
#pragma once
#include <H5Cpp.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/xdmf.hpp"
#include "repose/run/run.hpp"
#include "repose/solver/solver.hpp"

namespace repose::io {

struct TimeSeries {
  std::vector<double> time, ke_translational, ke_rotational, max_velocity;
  std::vector<std::int64_t> contacts_particle;
  std::vector<std::int64_t> contacts_wall;  // row-major [T][W]
  std::vector<double> wall_displacement;    // row-major [T][W][3]
  void sample(const Solver& s);
  size_t size() const { return time.size(); }
};

class ResultWriter {
 public:
  ResultWriter(const std::filesystem::path& final_path, const SimulationSpec& spec);
  ~ResultWriter();  // removes the temporary file if finish() was never reached
  // "/release", "/snapshots/3"; viewer_arrays adds the per-sphere copies of the clump state
  // (sphere_velocity, sphere_orientation, ...) that snapshots.xdmf shows in ParaView.
  void write_state(const std::string& group, const Solver& s, bool viewer_arrays = false);
  void write_snapshot(const Solver& s);
  void finish(const Solver& s, const TimeSeries& ts, const RunSummary& summary,
              const std::string& start_utc, const std::string& end_utc);
  int snapshot_count() const { return static_cast<int>(snapshot_times_.size()); }
  const std::vector<double>& snapshot_times() const { return snapshot_times_; }
  const std::vector<int>& snapshot_spheres() const { return snapshot_spheres_; }
  const std::vector<std::vector<Vec3>>& snapshot_wall_displacements() const {
    return snapshot_walls_;
  }

 private:
  std::filesystem::path final_, tmp_;
  const SimulationSpec& spec_;
  std::unique_ptr<H5::H5File> file_;
  std::vector<double> snapshot_times_;
  std::vector<int> snapshot_spheres_;
  std::vector<std::vector<Vec3>> snapshot_walls_;  // [snapshot][wall]
  bool finished_ = false;
};

}  // namespace repose::io
