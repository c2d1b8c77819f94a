// Compile-time lists of sub-models (contact/registry.hpp) and what is derived from them: the
// per-contact history each kind may need, a model's description for the parser, and the call of
// a function with the model a run selected.
#pragma once
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "repose/contact/contact_choice.hpp"

namespace repose::contact {

template <class... Models>
struct ModelList {
  static constexpr int size = sizeof...(Models);
  // The most history slots any model of the list keeps: the room its kind gets per contact.
  static constexpr int history_slots = std::max({0, Models::kHistorySlots...});

  static std::vector<ContactModelInfo> describe(ContactKind kind) {
    std::vector<ContactModelInfo> out;
    (out.push_back(info<Models>(kind, out.empty())), ...);
    return out;
  }

  // Calls f(Model(selection)) for the model the selection names.
  template <class F>
  static void with(const ContactSelection& selection, F&& f) {
    bool found = false;
    (try_one<Models>(selection, f, found), ...);
    if (!found) throw std::invalid_argument("unknown contact model '" + selection.model + "'");
  }

 private:
  template <class M>
  static ContactModelInfo info(ContactKind kind, bool first) {
    ContactModelInfo i{kind, M::kName, M::kSummary, {}, M::kHistorySlots, {}, first};
    for (const auto& p : M::kParameters) i.parameters.push_back(p);
    for (const char* p : M::kPairProperties) i.pair_properties.emplace_back(p);
    return i;
  }
  template <class M, class F>
  static void try_one(const ContactSelection& selection, F& f, bool& found) {
    if (found || selection.model != M::kName) return;
    found = true;
    f(M(selection));
  }
};

}  // namespace repose::contact
