// The registry as the rest of the engine sees it: names, parameters and history of every model.
#include "repose/contact/contact_choice.hpp"

#include <stdexcept>

#include "contact/registry.hpp"

namespace repose {

const char* to_string(ContactKind kind) {
  switch (kind) {
    case ContactKind::kNormal:
      return "normal";
    case ContactKind::kDamping:
      return "damping";
    case ContactKind::kTangential:
      return "tangential";
    case ContactKind::kRolling:
      return "rolling";
    case ContactKind::kCohesion:
      return "cohesion";
  }
  return "?";
}

const std::vector<ContactModelInfo>& contact_models(ContactKind kind) {
  using namespace contact;
  static const std::array<std::vector<ContactModelInfo>, 5> table{
      NormalModels::describe(ContactKind::kNormal),
      DampingModels::describe(ContactKind::kDamping),
      TangentialModels::describe(ContactKind::kTangential),
      RollingModels::describe(ContactKind::kRolling),
      CohesionModels::describe(ContactKind::kCohesion)};
  return table[static_cast<int>(kind)];
}

double ContactSelection::parameter(const std::string& name) const {
  for (const auto& [key, value] : parameters)
    if (key == name) return value;
  throw std::out_of_range("contact model '" + model + "' has no parameter '" + name + "'");
}

ContactSelection default_selection(ContactKind kind, const std::string& model) {
  for (const auto& info : contact_models(kind)) {
    if (info.name != model) continue;
    ContactSelection s{model, {}};
    for (const auto& p : info.parameters) s.parameters.emplace_back(p.name, p.default_value);
    return s;
  }
  throw std::invalid_argument(std::string("no ") + to_string(kind) + " contact model '" + model +
                              "'");
}

ContactChoice default_contact_choice() {
  ContactChoice c;
  for (const ContactKind kind : kContactKinds)
    c[kind] = default_selection(kind, contact_models(kind).front().name);
  return c;
}

nlohmann::json to_json(const ContactSelection& s) {
  if (s.parameters.empty()) return s.model;
  nlohmann::json m{{"model", s.model}};
  for (const auto& [key, value] : s.parameters) m[key] = value;
  return m;
}

nlohmann::json ContactChoice::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const ContactKind kind : kContactKinds) j[to_string(kind)] = repose::to_json((*this)[kind]);
  return j;
}

}  // namespace repose
