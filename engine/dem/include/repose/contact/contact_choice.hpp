// Which contact sub-model a run uses for each part of the contact law, and their parameters: the
// run file's "contact" block, resolved against the registry (contact/registry.hpp).
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose {

// The parts of the contact law, each filled by one sub-model.
enum class ContactKind { kNormal, kDamping, kTangential, kRolling, kCohesion };
inline constexpr std::array<ContactKind, 5> kContactKinds{
    ContactKind::kNormal, ContactKind::kDamping, ContactKind::kTangential, ContactKind::kRolling,
    ContactKind::kCohesion};
const char* to_string(ContactKind kind);  // "normal", "damping", ...

// One model-level constant of a sub-model (not a material-pair property, which the
// "interactions" give).
struct ContactParameter {
  const char* name;
  double default_value;
  double min, max;  // inclusive
  const char* meaning;
};

// What the registry says of one sub-model, for the parser, `repose contact-models` and effects.
struct ContactModelInfo {
  ContactKind kind;
  std::string name;
  std::string summary;
  std::vector<ContactParameter> parameters;
  int history_slots = 0;                     // Vec3 slots of per-contact memory
  std::vector<std::string> pair_properties;  // interaction fields it reads
  bool is_default = false;                   // the model a run file that names none gets
};

// The registered models of one kind, the default first.
const std::vector<ContactModelInfo>& contact_models(ContactKind kind);

struct ContactSelection {
  std::string model;
  std::vector<std::pair<std::string, double>> parameters;  // in the declaration's order
  double parameter(const std::string& name) const;         // throws std::out_of_range
};

struct ContactChoice {
  std::array<ContactSelection, 5> selection;  // indexed by ContactKind
  const ContactSelection& operator[](ContactKind k) const {
    return selection[static_cast<int>(k)];
  }
  ContactSelection& operator[](ContactKind k) { return selection[static_cast<int>(k)]; }
  // Every kind as a model name, or as {"model": name, parameters...} where it has parameters:
  // the form an assembled run file spells out.
  nlohmann::json to_json() const;
};

// A selection as the run file spells it: the model's name, or {"model": name, parameters...}.
nlohmann::json to_json(const ContactSelection& selection);

// The default model of every kind with its default parameters.
ContactChoice default_contact_choice();
// `model` with its parameters at their defaults; throws std::invalid_argument if unknown.
ContactSelection default_selection(ContactKind kind, const std::string& model);

}  // namespace repose
