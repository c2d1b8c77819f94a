// Rigid-body rotation. Angular momentum L is kept in the world frame; omega = R I^-1 R^T L.
// A free rotation over h is split into exact rotations about the body's principal axes
// (x h/2, y h/2, z h, y h/2, x h/2; Dullweber, Leimkuhler & McLachlan 1997): symplectic, time
// reversible, and it keeps L exactly, which the plain "integrate omega" schemes do not.
#pragma once
#include <cmath>

#include "repose/types.hpp"

namespace repose::solver {

inline Vec3 world_omega(const Mat3& rot, const Vec3& inertia, const Vec3& L) {
  const Vec3 lb = rot.transpose() * L;
  return rot * lb.cwiseQuotient(inertia);
}

// The same for a body whose three moments are equal (a sphere): R I^-1 R^T = I^-1, so the two
// rotations, which only add rounding, are skipped.
inline Vec3 world_omega(const Mat3& rot, const Vec3& inertia, bool isotropic, const Vec3& L) {
  return isotropic ? Vec3(L / inertia[0]) : world_omega(rot, inertia, L);
}

// sin and cos of x together. Rotations per step are small (|x| is the spin times half a step,
// typically below 1e-2), so a short Taylor series is used where it is exact to double precision:
// for |x| <= 1/32 the first omitted terms, x^9/9! and x^10/10!, are below 1e-19 relative, well
// under half an ulp. Larger angles go to the library. Same input, same output: deterministic.
inline void small_sincos(double x, double& s, double& c) {
  if (std::abs(x) <= 0.03125) {
    const double x2 = x * x;
    s = x + x * x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040)));
    c = 1 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320))));
    return;
  }
  s = std::sin(x);
  c = std::cos(x);
}

// omega / |omega|, or zero for a body at rest (what the constant-torque rolling model needs per
// contact, computed once per clump and step).
inline Vec3 spin_direction(const Vec3& omega) {
  const double n2 = omega.squaredNorm();
  return n2 > 0 ? Vec3(omega * (1.0 / std::sqrt(n2))) : Vec3::Zero();
}

// Exact rotation about body axis k by the spin L_b[k]/I[k] over time h. The half-angle sine and
// cosine give the quaternion; the full-angle ones follow from them (double-angle formulas), so
// one sincos per axis instead of two; the quaternion product with dq = (cos, sin e_k) is written
// out, skipping its zero components.
template <int k>
inline void rotate_about_body_axis(double h, const Vec3& inertia, Quat& q, Vec3& lb) {
  const double phi = h * lb[k] / inertia[k];
  double sh, ch;
  small_sincos(0.5 * phi, sh, ch);
  const double c = ch * ch - sh * sh, s = 2 * sh * ch;
  // q = q * dq
  const double w = q.w();
  const Vec3 v = q.vec();
  constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
  q.w() = w * ch - v[k] * sh;
  q.vec()[k] = v[k] * ch + w * sh;
  // (v x sh e_k)_a = v_b sh, (v x sh e_k)_b = -v_a sh
  q.vec()[a] = v[a] * ch + v[b] * sh;
  q.vec()[b] = v[b] * ch - v[a] * sh;
  // L_b' = R_k(phi)^T L_b
  const double la = lb[a], lbb = lb[b];
  lb[a] = c * la + s * lbb;
  lb[b] = -s * la + c * lbb;
}

// Advances orientation q over h for angular momentum L (world, constant during a free step).
// rot is q's rotation matrix at the start of the step (the solver keeps it), so that it need not
// be recomputed from q here.
inline void free_rotation(double h, const Vec3& inertia, bool isotropic, const Vec3& L,
                          const Mat3& rot, Quat& q) {
  if (isotropic) {
    // A sphere-like body spins about a fixed axis at omega = L/I: the rotation is exact.
    const Vec3 w = L / inertia[0];
    const double angle = w.norm() * h;
    if (angle > 0) q = Quat(Eigen::AngleAxisd(angle, w.normalized())) * q;
    q.normalize();
    return;
  }
  Vec3 lb = rot.transpose() * L;
  rotate_about_body_axis<0>(0.5 * h, inertia, q, lb);
  rotate_about_body_axis<1>(0.5 * h, inertia, q, lb);
  rotate_about_body_axis<2>(h, inertia, q, lb);
  rotate_about_body_axis<1>(0.5 * h, inertia, q, lb);
  rotate_about_body_axis<0>(0.5 * h, inertia, q, lb);
  q.normalize();
}

// Half kick of angular momentum by torque over h, plus a resisting torque (rolling friction)
// that may stop the spin but never reverse it: its effect along the spin direction is clamped.
inline void angular_kick(double h, const Mat3& rot, const Vec3& inertia, const Vec3& torque,
                         const Vec3& resisting, Vec3& L) {
  L += h * torque;
  if (resisting.squaredNorm() == 0) return;
  const Vec3 w = world_omega(rot, inertia, L);
  const double wn = w.norm();
  if (wn == 0) return;
  const Vec3 dw = world_omega(rot, inertia, h * resisting);
  const double against = -dw.dot(w) / wn;  // how much the resisting torque slows the spin
  const double s = against > wn ? wn / against : 1.0;
  L += s * h * resisting;
}

}  // namespace repose::solver
