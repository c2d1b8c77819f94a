// repose contact-models [--json]: the contact sub-models the engine has, by kind, as the run
// file's "contact" block names them.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/contact/contact_choice.hpp"

namespace {

constexpr const char* kAbout =
    "Lists every contact sub-model registered in this engine, by kind (normal, damping,\n"
    "tangential, rolling, cohesion), the default first: its name in the run file's \"contact\"\n"
    "block, what it does, its parameters (default and range), how much per-contact history it\n"
    "keeps and which interaction fields it reads. docs/run-file.md shows the block.\n";

nlohmann::json as_json() {
  nlohmann::json out = nlohmann::json::object();
  for (const repose::ContactKind kind : repose::kContactKinds) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& m : repose::contact_models(kind)) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : m.parameters)
        params.push_back({{"name", p.name},
                          {"default", p.default_value},
                          {"min", p.min},
                          {"max", p.max},
                          {"meaning", p.meaning}});
      list.push_back({{"name", m.name},
                      {"summary", m.summary},
                      {"default", m.is_default},
                      {"parameters", params},
                      {"history_slots", m.history_slots},
                      {"pair_properties", m.pair_properties}});
    }
    out[repose::to_string(kind)] = list;
  }
  return out;
}

int contact_models(const std::vector<std::string>& args) {
  repose::app::CommandLine opt("repose contact-models", kAbout);
  opt.flag("json", "print the list as JSON");
  if (const auto rc = opt.parse(args)) return *rc;
  if (opt.has("json")) {
    fmt::print("{}\n", as_json().dump(2));
    return 0;
  }
  for (const repose::ContactKind kind : repose::kContactKinds) {
    fmt::print("{}:\n", repose::to_string(kind));
    for (const auto& m : repose::contact_models(kind)) {
      fmt::print("  {:<16} {}{}\n", m.name, m.summary, m.is_default ? " (default)" : "");
      for (const auto& p : m.parameters)
        fmt::print("  {:<16}   {} = {} in [{}, {}]: {}\n", "", p.name, p.default_value, p.min,
                   p.max, p.meaning);
    }
  }
  return 0;
}

const repose::app::CommandRegistration reg{
    "contact-models", "list the contact sub-models a run file's contact block can name",
    &contact_models};

}  // namespace
