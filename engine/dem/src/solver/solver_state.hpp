// The solver's data, as plain arrays (structure of arrays) so that the hot loops stream through
// memory. Clump arrays are indexed by clump, sphere arrays by sphere; a clump's spheres are
// contiguous.
#pragma once
#include <vector>

#include "contact/contact_law.hpp"
#include "repose/solver/solver.hpp"
#include "solver/neighbor_list.hpp"

namespace repose {

struct ClumpArrays {
  std::vector<Vec3> x, v, L, omega;  // position, velocity, angular momentum, angular velocity
  std::vector<Vec3> spin_dir;        // omega / |omega|, zero without spin (rolling friction)
  std::vector<Quat> q;
  std::vector<Mat3> rot;  // rotation matrix of q (body -> world)
  std::vector<double> mass, inv_mass, scale;
  std::vector<Vec3> inertia;    // principal moments, scaled
  std::vector<char> isotropic;  // all three moments equal: rotation is exact
  std::vector<int> tmpl, material, first_sphere, sphere_count;
  std::vector<Vec3> force, torque, resisting;
  std::vector<Vec3> weight;  // m g, kept so that adding it is one rounding (no fused multiply-add)
  size_t size() const { return x.size(); }
};

struct SphereArrays {
  std::vector<Vec3> pos, offset;  // world centre, body-frame offset (scaled)
  std::vector<double> radius;
  std::vector<int> clump, material;
  std::vector<Vec3> pos_at_build;  // for the Verlet-skin rebuild test
  size_t size() const { return pos.size(); }
};

// Per-thread force accumulators, summed in thread order so results do not depend on timing.
// Thread 0 writes into the clump arrays directly; its force/torque/resisting stay empty.
struct ThreadAccumulators {
  std::vector<Vec3> force, torque, resisting;
  long particle_contacts = 0;
  std::vector<long> wall_contacts;
};

struct Solver::State {
  SimulationSpec spec;
  contact::AnyContactLaw law;  // the run's models, resolved once
  std::vector<contact::PairConstants> coeff;  // material pair a * n_materials + b
  int n_materials = 0;
  double t = 0, dt = 0;
  long steps = 0;
  ClumpArrays c;
  SphereArrays s;
  NeighborList pairs;
  std::vector<contact::ContactHistory> wall_history;  // sphere * n_walls + wall
  std::vector<std::vector<int>> wall_candidates;      // spheres near each wall at the last build
  std::vector<Vec3> wall_disp_at_build;
  std::vector<Vec3> wall_disp, wall_vel;
  double skin = 0, max_radius = 0;
  bool need_rebuild = true;
  bool sphere_left_skin = false;  // a sphere moved over skin/2 since the build (set by the drift)
  bool forces_ready = false;
  long rebuilds = 0;
  std::vector<ThreadAccumulators> acc;
  ContactCounts counts;

  const contact::PairConstants& k(int ma, int mb) const { return coeff[ma * n_materials + mb]; }
  void rebuild_neighbors();
  bool rebuild_needed() const;
  void compute_forces();
  template <class Law>
  void contact_pass(const Law& law);  // sphere-sphere and sphere-wall contacts
  void kick_and_drift();  // first half of the step
  void kick();            // second half
};

}  // namespace repose
