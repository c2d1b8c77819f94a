// What every contact sub-model shares: the per-pair constants it reads, the normal model's result
// that the others build on, and the declaration each model makes of itself.
//
// A sub-model is a struct that declares
//   kName, kSummary        its name in the run file's "contact" block and one line on it
//   kParameters            its model-level constants (std::array<ContactParameter, N>), which
//                          the run-file parser checks against this declaration
//   kHistorySlots          how many Vec3 of per-contact memory it keeps
//   kPairProperties        the interaction fields (material-pair properties) it reads
// has a constructor from its ContactSelection (the parameters' values), and an evaluate() whose
// signature is that of its kind (see one model of the kind). It is registered by one line in
// contact/registry.hpp.
#pragma once
#include <array>
#include <cmath>

#include "contact/contact_input.hpp"
#include "repose/contact/contact_choice.hpp"
#include "repose/materials/material.hpp"

namespace repose::contact {

inline constexpr double kDampingFactor = 1.8257418583505538;  // 2 sqrt(5/6)

// A material pair's coefficients with the per-contact constant factors of Hertz–Mindlin folded
// in once: Sn = 2 E* a, St = 8 G* a, damping coefficient = damp * sqrt(a m*)
// (damping_viscoelastic.hpp).
struct PairConstants {
  PairCoefficients k;
  double st_per_a = 0;  // 8 G*
  double damp_n = 0;    // 2 sqrt(5/6) beta sqrt(2 E*)
  double damp_t = 0;    // 2 sqrt(5/6) beta sqrt(8 G*)
  PairConstants() = default;
  explicit PairConstants(const PairCoefficients& c)
      : k(c),
        st_per_a(8.0 * c.g_star),
        damp_n(kDampingFactor * c.beta * std::sqrt(2.0 * c.e_star)),
        damp_t(kDampingFactor * c.beta * std::sqrt(8.0 * c.g_star)) {}
};

// The normal model's result, which damping, tangential, rolling and cohesion models read.
struct NormalResult {
  double force;           // elastic normal force (>= 0)
  double stiffness;       // Sn = dFn/dd
  double contact_radius;  // a
};

// Damping coefficients (>= 0): the normal force gets -normal v_n, the tangential spring's
// model -tangential v_t.
struct DampingResult {
  double normal;
  double tangential;
};

using NoParameters = std::array<ContactParameter, 0>;

}  // namespace repose::contact
