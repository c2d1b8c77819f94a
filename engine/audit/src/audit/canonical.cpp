// The canonical JSON of the manifests' hash chain: the bytes Python's
// json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False) writes
// (workflow/scripts/repose_workflow/provenance.py, canonical_json), so that a digest taken there
// is re-taken here from the parsed manifest.
#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "repose/audit/audit.hpp"

using nlohmann::json;

namespace repose::audit {

namespace {

// Python's repr of a float: the shortest digits that read back as the same double, in fixed
// notation when the decimal exponent is in [-4, 16), else as d.ddde±XX.
void put_float(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "NaN" : (v > 0 ? "Infinity" : "-Infinity");
    return;
  }
  if (v == 0) {
    out += std::signbit(v) ? "-0.0" : "0.0";
    return;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (r.ec != std::errc()) throw std::runtime_error("canonical_json: cannot format a float");
  std::string s(buf, r.ptr);
  if (s[0] == '-') {
    out += '-';
    s.erase(0, 1);
  }
  const auto e = s.find('e');
  std::string digits = s.substr(0, e);
  if (digits.size() > 1) digits.erase(1, 1);  // the '.'
  const int exp = std::atoi(s.c_str() + e + 1);
  const int n = static_cast<int>(digits.size());
  if (exp >= -4 && exp < 16) {
    const int point = exp + 1;  // digits before the decimal point
    if (point <= 0) {
      out += "0.";
      out.append(static_cast<std::size_t>(-point), '0');
      out += digits;
    } else if (point >= n) {
      out += digits;
      out.append(static_cast<std::size_t>(point - n), '0');
      out += ".0";
    } else {
      out.append(digits, 0, static_cast<std::size_t>(point));
      out += '.';
      out.append(digits, static_cast<std::size_t>(point));
    }
  } else {
    out += digits[0];
    if (n > 1) {
      out += '.';
      out.append(digits, 1);
    }
    out += fmt::format("e{}{:02d}", exp < 0 ? '-' : '+', std::abs(exp));
  }
}

void put_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += ch;
    }
  }
  out += '"';
}

void put(std::string& out, const json& v) {
  switch (v.type()) {
    case json::value_t::null: out += "null"; break;
    case json::value_t::boolean: out += v.get<bool>() ? "true" : "false"; break;
    case json::value_t::number_integer: out += std::to_string(v.get<std::int64_t>()); break;
    case json::value_t::number_unsigned: out += std::to_string(v.get<std::uint64_t>()); break;
    case json::value_t::number_float: put_float(out, v.get<double>()); break;
    case json::value_t::string: put_string(out, v.get_ref<const std::string&>()); break;
    case json::value_t::array: {
      out += '[';
      bool first = true;
      for (const auto& x : v) {
        if (!first) out += ',';
        first = false;
        put(out, x);
      }
      out += ']';
      break;
    }
    case json::value_t::object: {
      // nlohmann's object is a std::map: keys in byte order, which for UTF-8 is code-point
      // order, Python's sort_keys.
      out += '{';
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out += ',';
        first = false;
        put_string(out, it.key());
        out += ':';
        put(out, it.value());
      }
      out += '}';
      break;
    }
    default: throw std::runtime_error("canonical_json: a value JSON has no text for");
  }
}

}  // namespace

std::string canonical_json(const json& value) {
  std::string out;
  put(out, value);
  return out;
}

json manifest_digest(const json& manifest) {
  json body = json::object(), fields = json::object();
  for (auto it = manifest.begin(); it != manifest.end(); ++it) {
    if (it.key() == "digest") continue;
    body[it.key()] = it.value();
    fields[it.key()] = sha256_bytes(canonical_json(it.value())).substr(0, 16);
  }
  return {{"sha256", sha256_bytes(canonical_json(body))}, {"fields", fields}};
}

}  // namespace repose::audit
