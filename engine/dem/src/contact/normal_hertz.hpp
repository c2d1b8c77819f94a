// Hertz elastic normal force: Fn = 4/3 E* sqrt(R*) d^(3/2), stiffness Sn = 2 E* sqrt(R* d).
// a = sqrt(R* d) (the contact radius) is returned too: the tangential stiffness and both damping
// coefficients are multiples of it (see PairConstants), so one square root serves them all.
#pragma once
#include <cmath>

#include "contact/sub_model.hpp"

namespace repose::contact {

struct HertzNormal {
  static constexpr const char* kName = "hertz";
  static constexpr const char* kSummary = "Hertz elastic sphere contact, Fn = 4/3 E* sqrt(R*) d^3/2";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 0;
  static constexpr std::array<const char*, 0> kPairProperties{};
  explicit HertzNormal(const ContactSelection&) {}

  static NormalResult evaluate(double e_star, double r_star, double overlap) {
    const double a = std::sqrt(r_star * overlap);
    return {4.0 / 3.0 * e_star * a * overlap, 2.0 * e_star * a, a};
  }
  NormalResult evaluate(const PairConstants& pk, const ContactInput& c, Vec3* /*history*/) const {
    return evaluate(pk.k.e_star, c.r_star, c.overlap);
  }
};

}  // namespace repose::contact
