// The DEM solver: rigid multi-sphere clumps, walls with prescribed motion, Hertz–Mindlin contacts.
// One call to step() advances the state by one time step (velocity Verlet for translation, a
// symplectic splitting for rotation of bodies with anisotropic inertia).
#pragma once
#include <memory>
#include <vector>

#include "repose/run/simulation_spec.hpp"

namespace repose {

struct EnergySummary {
  double translational = 0;  // J
  double rotational = 0;     // J
  double max_speed = 0;      // m/s, fastest clump centre
};

struct ContactCounts {
  long particle = 0;           // sphere–sphere contacts between different clumps
  std::vector<long> per_wall;  // sphere–wall contacts, in wall order
};

class Solver {
 public:
  explicit Solver(const SimulationSpec& spec);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  int add_clump(const ParticleInit& p);  // returns the clump's index
  void step();

  double time() const;
  long steps() const;
  double dt() const;
  const SimulationSpec& spec() const;

  int clump_count() const;
  int sphere_count() const;
  Vec3 position(int clump) const;
  Vec3 velocity(int clump) const;
  Vec3 angular_velocity(int clump) const;  // world frame
  Vec3 angular_momentum(int clump) const;  // world frame, about the clump's centre of mass
  Quat orientation(int clump) const;
  double mass(int clump) const;
  double scale(int clump) const;
  int template_id(int clump) const;
  Vec3 sphere_position(int sphere) const;
  double sphere_radius(int sphere) const;
  int sphere_clump(int sphere) const;
  Vec3 wall_displacement(int wall) const;
  Vec3 wall_velocity(int wall) const;

  EnergySummary energies() const;
  ContactCounts contacts() const;  // counted during the last force evaluation
  long neighbor_rebuilds() const;

  struct State;  // private (engine/dem/src/solver/solver_state.hpp)

 private:
  std::unique_ptr<State> s_;
};

}  // namespace repose
