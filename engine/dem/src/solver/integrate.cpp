// Velocity Verlet: v(t+h/2) = v + F/m h/2, x(t+h) = x + v h, forces at t+h, v(t+h) = v + F/m h/2
// (the contact forces see the half-step velocity, as in LIGGGHTS' nve/sphere).
#include "solver/rigid_body_step.hpp"
#include "solver/solver_state.hpp"

namespace repose {

void Solver::State::kick_and_drift() {
  const double h = dt;
  const int n = static_cast<int>(c.size());
  // The spheres move with their clump in the same pass, which also tells whether one of them
  // has left its Verlet skin (moved over skin/2 since the last neighbour build).
  const double limit2 = 0.25 * skin * skin;
  bool left = false;
#pragma omp parallel for schedule(static) num_threads(spec.threads) reduction(|| : left)
  for (int i = 0; i < n; ++i) {
    c.v[i] += (0.5 * h * c.inv_mass[i]) * c.force[i];
    solver::angular_kick(0.5 * h, c.rot[i], c.inertia[i], c.torque[i], c.resisting[i], c.L[i]);
    c.x[i] += h * c.v[i];
    solver::free_rotation(h, c.inertia[i], c.isotropic[i], c.L[i], c.rot[i], c.q[i]);
    c.rot[i] = c.q[i].toRotationMatrix();
    c.omega[i] = solver::world_omega(c.rot[i], c.inertia[i], c.isotropic[i], c.L[i]);
    c.spin_dir[i] = solver::spin_direction(c.omega[i]);
    const int s0 = c.first_sphere[i], s1 = s0 + c.sphere_count[i];
    for (int k = s0; k < s1; ++k) {
      s.pos[k] = c.x[i] + c.rot[i] * s.offset[k];
      if ((s.pos[k] - s.pos_at_build[k]).squaredNorm() > limit2) left = true;
    }
  }
  sphere_left_skin = sphere_left_skin || left;
  t += h;
  for (size_t w = 0; w < spec.walls.size(); ++w) {
    wall_disp[w] = spec.walls[w].motion.displacement(t);
    wall_vel[w] = spec.walls[w].motion.velocity_at(t);
  }
}

void Solver::State::kick() {
  const double h = dt;
  const int n = static_cast<int>(c.size());
#pragma omp parallel for schedule(static) num_threads(spec.threads)
  for (int i = 0; i < n; ++i) {
    c.v[i] += (0.5 * h * c.inv_mass[i]) * c.force[i];
    solver::angular_kick(0.5 * h, c.rot[i], c.inertia[i], c.torque[i], c.resisting[i], c.L[i]);
    c.omega[i] = solver::world_omega(c.rot[i], c.inertia[i], c.isotropic[i], c.L[i]);
    c.spin_dir[i] = solver::spin_direction(c.omega[i]);
  }
}

}  // namespace repose
