// The run file's "contact" block: one model per kind, by name or as {"model": name, parameters},
// each checked against the model's own declaration in the registry.
#include <cmath>

#include <fmt/core.h>

#include "repose/io/run_file_sections.hpp"

namespace repose::io {

namespace {

std::string model_names(ContactKind kind) {
  std::string s;
  for (const auto& m : contact_models(kind)) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

const ContactModelInfo* find_model(ContactKind kind, const std::string& name) {
  for (const auto& m : contact_models(kind))
    if (m.name == name) return &m;
  return nullptr;
}

ContactSelection parse_selection(const JsonCursor& block, ContactKind kind) {
  const std::string key = to_string(kind);
  const JsonCursor entry = block.at(key);
  const bool is_object = entry.json().is_object();
  if (!is_object && !entry.json().is_string())
    block.fail(key, "must be a model name or {\"model\": name, parameters...}");
  const std::string name = is_object ? entry.string("model") : entry.json().get<std::string>();
  const ContactModelInfo* info = find_model(kind, name);
  if (!info)
    block.fail(is_object ? key + ".model" : key,
               "unknown " + key + " model '" + name + "' (" + model_names(kind) + ")");
  ContactSelection s{name, {}};
  if (is_object) {
    for (const auto& [k, v] : entry.json().items()) {
      if (k == "model") continue;
      bool declared = false;
      for (const auto& p : info->parameters) declared = declared || k == p.name;
      if (!declared) {
        std::string known;
        for (const auto& p : info->parameters) known += (known.empty() ? "" : ", ") + std::string(p.name);
        entry.fail(k, "'" + name + "' has no parameter '" + k + "'" +
                          (known.empty() ? " (it takes none)" : " (" + known + ")"));
      }
    }
  }
  for (const auto& p : info->parameters) {
    const double v = is_object ? entry.number(p.name, p.default_value) : p.default_value;
    if (!(v >= p.min && v <= p.max))
      entry.fail(p.name, fmt::format("must be in [{}, {}] ({}), got {}", p.min, p.max, p.meaning, v));
    s.parameters.emplace_back(p.name, v);
  }
  return s;
}

}  // namespace

ContactChoice parse_contact(const JsonCursor& doc) {
  ContactChoice choice = default_contact_choice();
  if (doc.has("rolling_model"))
    doc.fail("rolling_model",
             "is replaced by the contact block: write \"contact\": {\"rolling\": \"" +
                 (doc.at("rolling_model").json().is_string()
                      ? doc.at("rolling_model").json().get<std::string>()
                      : std::string("constant_torque")) +
                 "\"}");
  if (!doc.has("contact")) return choice;
  const JsonCursor block = doc.at("contact");
  block.require_object();
  block.allow_only({"normal", "damping", "tangential", "rolling", "cohesion", "source"});
  for (const ContactKind kind : kContactKinds)
    if (block.has(to_string(kind))) choice[kind] = parse_selection(block, kind);
  return choice;
}

void check_pair_properties(const JsonCursor& doc, const ContactChoice& choice) {
  // A pair property that no selected model reads would be silently ignored.
  const JsonCursor list = doc.at("interactions");
  for (size_t k = 0; k < list.size(); ++k) {
    const JsonCursor in = list.at(k);
    for (const char* property : {"rolling_friction", "cohesion_energy_density"}) {
      if (!in.has(property) || in.number(property) == 0) continue;
      bool read = false;
      for (const ContactKind kind : kContactKinds)
        for (const auto& m : contact_models(kind))
          if (m.name == choice[kind].model)
            for (const auto& p : m.pair_properties) read = read || p == property;
      if (!read)
        in.fail(property, std::string("no selected contact model reads it") +
                              (std::string(property) == "cohesion_energy_density"
                                   ? ": give \"contact\": {\"cohesion\": \"linear\"}"
                                   : ""));
    }
  }
}

}  // namespace repose::io
