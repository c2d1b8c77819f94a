// `--set PATH=VALUE` on an assembled run file. Only existing fields can be set: the assembled
// file spells out every field (defaults included), so a path that is not there is a typo, and a
// typo must not silently add a key that nothing reads.
#include <string>

#include "repose/error.hpp"
#include "repose/scenario/prepare.hpp"

namespace repose::scenario {

namespace {

constexpr const char* kCommandLine = "command line";

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

const char* kind(const nlohmann::json& v) {
  if (v.is_number()) return "number";
  return v.type_name();
}

}  // namespace

void apply_override(nlohmann::json& doc, const std::string& path, const std::string& text) {
  const std::string field = "--set " + path;
  if (path.empty()) throw InputError(kCommandLine, field, "empty path");
  nlohmann::json* node = &doc;
  std::string walked;
  size_t begin = 0;
  while (true) {
    const size_t dot = path.find('.', begin);
    const std::string key =
        path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (key.empty()) throw InputError(kCommandLine, field, "empty path component");
    walked += (walked.empty() ? "" : ".") + key;
    if (node->is_array() && is_index(key)) {
      // An index of more digits than any array has entries is out of range, not a stoul overflow.
      const size_t i = key.size() > 9 ? node->size() : std::stoul(key);
      if (i >= node->size())
        throw InputError(
            kCommandLine, field,
            "'" + walked + "': index out of range (" + std::to_string(node->size()) + " entries)");
      node = &(*node)[i];
    } else if (node->is_object() && node->contains(key)) {
      node = &(*node)[key];
    } else {
      throw InputError(kCommandLine, field,
                       "unknown path: the assembled run file has no field '" + walked + "'");
    }
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError(kCommandLine, field, "'" + text + "' is out of range of a double");
  } catch (const nlohmann::json::parse_error&) {
    // A bare word is a string where a string is expected (e.g. --set name=trial).
    if (!node->is_string())
      throw InputError(kCommandLine, field, "'" + text + "' is not a JSON value");
    value = text;
  }
  if (std::string(kind(value)) != kind(*node))
    throw InputError(kCommandLine, field,
                     std::string("expected a ") + kind(*node) + ", got a " + kind(value));
  *node = std::move(value);
}

}  // namespace repose::scenario
