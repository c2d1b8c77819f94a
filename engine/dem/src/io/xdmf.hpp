// The XDMF index that opens a run's snapshots in ParaView (docs/paraview.md). No HDF5 here: the
// index names datasets of result.h5 by path.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "repose/run/simulation_spec.hpp"
#include "repose/types.hpp"

namespace repose::io {

// ParaView/VisIt index of the snapshots in `h5_name` (a file name relative to the xdmf file):
// a temporal collection of the spheres (one vertex cell per sphere, with radius, clump, template,
// velocity, angular velocity and orientation) and one of the walls (quadrilaterals, at their
// position in each snapshot). `walls[i]` are the wall displacements of snapshot i.
void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const SimulationSpec& spec, const std::vector<double>& times,
                const std::vector<int>& spheres, const std::vector<std::vector<Vec3>>& walls);

// One state of result.h5 for the index: its group (written with the viewer arrays), time,
// sphere count and wall displacements.
struct XdmfFrame {
  std::string group;  // "/final", "/snapshots/3"
  double time = 0;
  int spheres = 0;
  std::vector<Vec3> walls;
};
// The same index over any states: final.xdmf is the one frame "/final".
void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const SimulationSpec& spec, const std::vector<XdmfFrame>& frames);

// The walls as quadrilaterals for viewing: a plate as itself, a cylinder as `segments` strips of
// its shell, a plane as a square around its point as wide as the rest of the scene. Points are
// appended to `points`, each quad's four point indices to `quads` and its wall index to `owner`.
void wall_quads(const SimulationSpec& spec, const std::vector<Vec3>& displacement,
                std::vector<Vec3>& points, std::vector<int>& quads, std::vector<int>& owner,
                int segments = 48);

}  // namespace repose::io
