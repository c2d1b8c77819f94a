// No cohesion: the default, as for the paper's dry corn. An interaction that gives a cohesion
// energy density needs another cohesion model (the run-file parser says which).
#pragma once
#include "contact/sub_model.hpp"

namespace repose::contact {

struct NoCohesion {
  static constexpr const char* kName = "none";
  static constexpr const char* kSummary = "no attraction";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 0;
  static constexpr std::array<const char*, 0> kPairProperties{};
  explicit NoCohesion(const ContactSelection&) {}

  // The attraction subtracted from the normal force: exactly 0, which the compiler folds away.
  double force(const PairConstants&, const ContactInput&, const NormalResult&, Vec3*) const {
    return 0.0;
  }
};

}  // namespace repose::contact
