// Force evaluation: gravity, sphere–sphere contacts from the neighbour list, sphere–wall
// contacts from each wall's candidate list. Threads other than the first accumulate into their
// own arrays, which are then summed in thread order.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "solver/solver_state.hpp"

namespace repose {

bool Solver::State::rebuild_needed() const {
  if (need_rebuild || sphere_left_skin) return true;
  const double limit2 = 0.25 * skin * skin;
  for (size_t w = 0; w < wall_disp.size(); ++w)
    if ((wall_disp[w] - wall_disp_at_build[w]).squaredNorm() > limit2) return true;
  return false;
}

void Solver::State::rebuild_neighbors() {
  pairs.build(s.pos, s.radius, s.clump, skin, spec.threads);
  s.pos_at_build = s.pos;
  wall_disp_at_build = wall_disp;
  sphere_left_skin = false;
  const int nw = static_cast<int>(spec.walls.size());
  for (int w = 0; w < nw; ++w) {
    auto& list = wall_candidates[w];
    list.clear();
    for (int k = 0; k < static_cast<int>(s.size()); ++k) {
      Vec3 p;
      const double d = spec.walls[w].closest_point(s.pos[k], wall_disp[w], p);
      if (d < s.radius[k] + skin) {
        list.push_back(k);
      } else {
        wall_history[k * nw + w] = {};
      }
    }
  }
  need_rebuild = false;
  ++rebuilds;
}

// Compiled once per combination of contact models, so each model's code is inlined here.
template <class Law>
void Solver::State::contact_pass(const Law& law) {
  const int nc = static_cast<int>(c.size());
  const int nw = static_cast<int>(spec.walls.size());
  const int nt = spec.threads;
  const int ns = static_cast<int>(s.size());

  // One parallel region per force evaluation. Thread 0 accumulates straight into the clump
  // arrays, the others into their own; they are summed in thread order (gravity first), so the
  // result does not depend on timing and a single thread does no extra pass at all.
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    ThreadAccumulators& a = acc[t];
    if (t > 0) {
      a.force.assign(nc, Vec3::Zero());
      a.torque.assign(nc, Vec3::Zero());
      a.resisting.assign(nc, Vec3::Zero());
    } else {
      std::fill(c.force.begin(), c.force.end(), Vec3::Zero());
      std::fill(c.torque.begin(), c.torque.end(), Vec3::Zero());
      std::fill(c.resisting.begin(), c.resisting.end(), Vec3::Zero());
    }
    Vec3* const force = t > 0 ? a.force.data() : c.force.data();
    Vec3* const torque = t > 0 ? a.torque.data() : c.torque.data();
    Vec3* const resisting = t > 0 ? a.resisting.data() : c.resisting.data();
    a.particle_contacts = 0;
    a.wall_contacts.assign(nw, 0);
    contact::ContactInput in;
    in.dt = dt;
    constexpr bool need_spin_dir = Law::kNeedsSpinDirection;
#pragma omp for schedule(static) nowait
    for (int i = 0; i < ns; ++i) {
      const int p0 = pairs.start[i], p1 = pairs.start[i + 1];
      if (p0 == p1) continue;
      // What belongs to sphere i and its clump is loaded once; the clump's force and torques
      // from this sphere's pairs are summed here and added once.
      const int ci = s.clump[i];
      const Vec3 pi = s.pos[i];
      const double ri = s.radius[i];
      const Vec3 xi = c.x[ci], vi = c.v[ci], wi = c.omega[ci];
      const double mi = c.mass[ci];
      const contact::PairConstants* const krow = &coeff[s.material[i] * n_materials];
      in.omega_i = wi;
      if constexpr (need_spin_dir) in.spin_dir_i = c.spin_dir[ci];
      Vec3 fi = Vec3::Zero(), ti = Vec3::Zero(), resi = Vec3::Zero();
      for (int p = p0; p < p1; ++p) {
        const int j = pairs.j[p];
        const Vec3 d = pi - s.pos[j];
        const double rj = s.radius[j];
        const double rsum = ri + rj;
        const double dist2 = d.squaredNorm();
        if (dist2 >= rsum * rsum) {
          pairs.history[p] = {};
          continue;
        }
        const int cj = s.clump[j];
        const double dist = std::sqrt(dist2);
        in.normal = d * (1.0 / dist);
        in.overlap = rsum - dist;
        in.r_star = ri * rj / rsum;
        const double mj = c.mass[cj];
        in.m_star = mi * mj / (mi + mj);
        const Vec3 cp = pi - (ri - 0.5 * in.overlap) * in.normal;
        in.arm_i = cp - xi;
        in.arm_j = cp - c.x[cj];
        in.omega_j = c.omega[cj];
        in.v_rel = (vi + wi.cross(in.arm_i)) - (c.v[cj] + in.omega_j.cross(in.arm_j));
        if constexpr (need_spin_dir) in.spin_dir_j = c.spin_dir[cj];
        const auto out = law.evaluate(krow[s.material[j]], in, pairs.history[p], true);
        fi += out.force_on_i;
        force[cj] -= out.force_on_i;
        ti += in.arm_i.cross(out.force_on_i) + out.torque_i;
        torque[cj] -= in.arm_j.cross(out.force_on_i) - out.torque_j;
        resi += out.resisting_torque_i;
        resisting[cj] += out.resisting_torque_j;
        ++a.particle_contacts;
      }
      force[ci] += fi;
      torque[ci] += ti;
      resisting[ci] += resi;
    }
    in.omega_j = Vec3::Zero();
    in.spin_dir_j = Vec3::Zero();
    in.arm_j = Vec3::Zero();
    for (int w = 0; w < nw; ++w) {
      const Wall& wall = spec.walls[w];
      const auto& list = wall_candidates[w];
      const int nl = static_cast<int>(list.size());
#pragma omp for schedule(static) nowait
      for (int idx = 0; idx < nl; ++idx) {
        const int i = list[idx];
        const int ci = s.clump[i];
        const double ri = s.radius[i];
        Vec3 closest;
        const double dist = wall.closest_point(s.pos[i], wall_disp[w], closest);
        auto& hist = wall_history[i * nw + w];
        // A plane pushes whatever is behind it; a plate or shell touched exactly on its surface
        // has no normal and is skipped for that step.
        const bool touching = dist < ri && (wall.type == WallType::kPlane || dist > 0);
        if (!touching) {
          hist = {};
          continue;
        }
        in.normal =
            wall.type == WallType::kPlane ? wall.normal : Vec3((s.pos[i] - closest) * (1.0 / dist));
        in.overlap = ri - dist;
        in.r_star = ri;
        in.m_star = c.mass[ci];
        const Vec3 cp = s.pos[i] - (ri - 0.5 * in.overlap) * in.normal;
        in.arm_i = cp - c.x[ci];
        in.omega_i = c.omega[ci];
        if constexpr (need_spin_dir) in.spin_dir_i = c.spin_dir[ci];
        in.v_rel = c.v[ci] + in.omega_i.cross(in.arm_i) - wall_vel[w];
        const auto out = law.evaluate(k(s.material[i], wall.material), in, hist, false);
        force[ci] += out.force_on_i;
        torque[ci] += in.arm_i.cross(out.force_on_i) + out.torque_i;
        resisting[ci] += out.resisting_torque_i;
        ++a.wall_contacts[w];
      }
    }
#pragma omp barrier
    // Gravity, then the threads' contributions in thread order.
#pragma omp for schedule(static)
    for (int i = 0; i < nc; ++i) {
      Vec3 f = c.weight[i] + c.force[i];
      for (int u = 1; u < nt; ++u) {
        f += acc[u].force[i];
        c.torque[i] += acc[u].torque[i];
        c.resisting[i] += acc[u].resisting[i];
      }
      c.force[i] = f;
    }
  }
  counts.particle = 0;
  counts.per_wall.assign(nw, 0);
  for (const auto& a : acc) {
    counts.particle += a.particle_contacts;
    for (int w = 0; w < nw; ++w) counts.per_wall[w] += a.wall_contacts[w];
  }
}

void Solver::State::compute_forces() {
  if (rebuild_needed()) rebuild_neighbors();
  std::visit(
      [this](const auto& l) {
        if constexpr (std::is_same_v<std::decay_t<decltype(l)>, std::monostate>)
          throw std::logic_error("Solver: no contact law");
        else
          contact_pass(l);
      },
      law);
}

}  // namespace repose
