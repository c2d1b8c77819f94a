// A contact's memory from step to step, laid out from what the registered models declare.
#pragma once
#include <array>
#include <utility>

#include "contact/registry.hpp"

namespace repose::contact {

// Where each kind's history lies in a contact's memory: the kinds one after another, each with
// the room of its most demanding model.
inline constexpr int kNormalSlot = 0;
inline constexpr int kDampingSlot = kNormalSlot + NormalModels::history_slots;
inline constexpr int kTangentialSlot = kDampingSlot + DampingModels::history_slots;
inline constexpr int kRollingSlot = kTangentialSlot + TangentialModels::history_slots;
inline constexpr int kCohesionSlot = kRollingSlot + RollingModels::history_slots;
inline constexpr int kHistorySlots = kCohesionSlot + CohesionModels::history_slots;

// Per-contact memory carried from step to step, zero for a new contact. The zeros are one
// initializer rather than a loop in a constructor, so that the neighbour build, which makes and
// copies one per pair, compiles them to plain stores.
struct ContactHistory {
  std::array<Vec3, kHistorySlots> slot = zeros(std::make_index_sequence<kHistorySlots>());

 private:
  template <size_t... I>
  static std::array<Vec3, sizeof...(I)> zeros(std::index_sequence<I...>) {
    return {((void)I, Vec3(0, 0, 0))...};
  }
};

}  // namespace repose::contact
