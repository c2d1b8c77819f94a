#include "repose/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/rigid_body_step.hpp"
#include "solver/solver_state.hpp"

namespace repose {

Solver::Solver(const SimulationSpec& spec) : s_(std::make_unique<State>()) {
  State& st = *s_;
  st.spec = spec;
  if (st.spec.threads < 1) st.spec.threads = 1;
  st.law = contact::make_contact_law(spec.contact);
  for (const auto& k : spec.materials.pair_coefficients(spec.stiffness_scale))
    st.coeff.emplace_back(k);
  st.n_materials = spec.materials.size();
  st.dt = spec.time_step;
  if (!(st.dt > 0)) throw std::invalid_argument("Solver: time step must be > 0");
  const size_t nw = spec.walls.size();
  st.wall_candidates.resize(nw);
  st.wall_disp.assign(nw, Vec3::Zero());
  st.wall_vel.assign(nw, Vec3::Zero());
  st.wall_disp_at_build.assign(nw, Vec3::Zero());
  st.acc.resize(st.spec.threads);
  double rmin = std::numeric_limits<double>::infinity();
  for (const auto& t : spec.templates) rmin = std::min(rmin, t.min_radius());
  // A skin of 30 % of the smallest radius: at one thread the skin changes only how often the
  // list is rebuilt, not the forces (pairs are evaluated in ascending order and a listed pair
  // that does not touch adds nothing); 0.3 took 26 % less CPU than 0.1 on a kernel fill
  // (studies/engine-speed/README.md).
  st.skin = spec.skin > 0 ? spec.skin : 0.3 * rmin;
  st.counts.per_wall.assign(nw, 0);
  for (const auto& p : spec.particles) add_clump(p);
}

Solver::~Solver() = default;

int Solver::add_clump(const ParticleInit& p) {
  State& st = *s_;
  if (p.template_id < 0 || p.template_id >= static_cast<int>(st.spec.templates.size()))
    throw std::out_of_range("add_clump: template id out of range");
  const ClumpTemplate& t = st.spec.templates[p.template_id];
  ClumpArrays& c = st.c;
  const double sc = p.scale;
  const double m = t.mass * sc * sc * sc;
  const Vec3 inertia = t.inertia * std::pow(sc, 5);
  const Quat q = p.orientation.normalized();
  const Mat3 R = q.toRotationMatrix();
  c.x.push_back(p.position);
  c.v.push_back(p.velocity);
  // L = R I R^T omega
  c.L.push_back(R * inertia.cwiseProduct(R.transpose() * p.angular_velocity));
  c.omega.push_back(p.angular_velocity);
  c.spin_dir.push_back(solver::spin_direction(p.angular_velocity));
  c.q.push_back(q);
  c.rot.push_back(R);
  c.mass.push_back(m);
  c.inv_mass.push_back(1.0 / m);
  c.scale.push_back(sc);
  c.inertia.push_back(inertia);
  const double spread = (inertia.maxCoeff() - inertia.minCoeff()) / inertia.maxCoeff();
  c.isotropic.push_back(spread < 1e-9 || t.spheres.size() == 1);
  if (c.isotropic.back()) c.inertia.back() = Vec3::Constant(inertia.mean());
  c.tmpl.push_back(p.template_id);
  c.material.push_back(t.material);
  c.first_sphere.push_back(static_cast<int>(st.s.size()));
  c.sphere_count.push_back(static_cast<int>(t.spheres.size()));
  c.weight.push_back(m * st.spec.gravity);
  c.force.push_back(c.weight.back());
  c.torque.push_back(Vec3::Zero());
  c.resisting.push_back(Vec3::Zero());
  const int ci = static_cast<int>(c.size()) - 1;
  const size_t nw = st.spec.walls.size();
  for (const auto& sp : t.spheres) {
    const Vec3 off = sc * sp.center;
    st.s.offset.push_back(off);
    st.s.pos.push_back(p.position + R * off);
    st.s.pos_at_build.push_back(st.s.pos.back());
    st.s.radius.push_back(sc * sp.radius);
    st.s.clump.push_back(ci);
    st.s.material.push_back(t.material);
    st.max_radius = std::max(st.max_radius, sc * sp.radius);
    for (size_t w = 0; w < nw; ++w) st.wall_history.emplace_back();
  }
  st.need_rebuild = true;
  return ci;
}

void Solver::step() {
  State& st = *s_;
  // Verlet needs the forces at the start of the first step.
  if (!st.forces_ready) st.compute_forces();
  st.forces_ready = true;
  st.kick_and_drift();
  st.compute_forces();
  st.kick();
  ++st.steps;
}

double Solver::time() const {
  return s_->t;
}
long Solver::steps() const {
  return s_->steps;
}
double Solver::dt() const {
  return s_->dt;
}
const SimulationSpec& Solver::spec() const {
  return s_->spec;
}
int Solver::clump_count() const {
  return static_cast<int>(s_->c.size());
}
int Solver::sphere_count() const {
  return static_cast<int>(s_->s.size());
}
Vec3 Solver::position(int i) const {
  return s_->c.x[i];
}
Vec3 Solver::velocity(int i) const {
  return s_->c.v[i];
}
Vec3 Solver::angular_velocity(int i) const {
  return s_->c.omega[i];
}
Vec3 Solver::angular_momentum(int i) const {
  return s_->c.L[i];
}
Quat Solver::orientation(int i) const {
  return s_->c.q[i];
}
double Solver::mass(int i) const {
  return s_->c.mass[i];
}
double Solver::scale(int i) const {
  return s_->c.scale[i];
}
int Solver::template_id(int i) const {
  return s_->c.tmpl[i];
}
Vec3 Solver::sphere_position(int k) const {
  return s_->s.pos[k];
}
double Solver::sphere_radius(int k) const {
  return s_->s.radius[k];
}
int Solver::sphere_clump(int k) const {
  return s_->s.clump[k];
}
Vec3 Solver::wall_displacement(int w) const {
  return s_->wall_disp[w];
}
Vec3 Solver::wall_velocity(int w) const {
  return s_->wall_vel[w];
}
ContactCounts Solver::contacts() const {
  return s_->counts;
}
long Solver::neighbor_rebuilds() const {
  return s_->rebuilds;
}

EnergySummary Solver::energies() const {
  const ClumpArrays& c = s_->c;
  EnergySummary e;
  for (size_t i = 0; i < c.size(); ++i) {
    e.translational += 0.5 * c.mass[i] * c.v[i].squaredNorm();
    e.rotational += 0.5 * c.omega[i].dot(c.L[i]);
    e.max_speed = std::max(e.max_speed, c.v[i].norm());
  }
  return e;
}

}  // namespace repose
