#include "repose/io/json_cursor.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace repose::io {

JsonCursor JsonCursor::at(const std::string& key) const {
  require_object();
  if (!j_->contains(key)) fail(key, "missing");
  return JsonCursor((*j_)[key], file_, path_of(key));
}

JsonCursor JsonCursor::at(size_t index) const {
  return JsonCursor((*j_)[index], file_, path_ + "[" + std::to_string(index) + "]");
}

void JsonCursor::require_object() const {
  if (!j_->is_object()) fail("", "must be an object");
}

void JsonCursor::require_array(const std::string& key) const {
  if (!at(key).json().is_array()) fail(key, "must be an array");
}

void JsonCursor::allow_only(std::initializer_list<const char*> keys) const {
  require_object();
  for (const auto& [k, v] : j_->items()) {
    bool known = false;
    for (const char* a : keys) known = known || k == a;
    if (!known) {
      std::string list;
      for (const char* a : keys) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(k, "unknown key (allowed: " + list + ")");
    }
  }
}

double JsonCursor::number(const std::string& key) const {
  const auto& v = at(key).json();
  if (!v.is_number()) fail(key, "must be a number, got " + std::string(v.type_name()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double JsonCursor::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double JsonCursor::positive(const std::string& key) const {
  const double x = number(key);
  if (!(x > 0)) fail(key, "must be > 0, got " + std::to_string(x));
  return x;
}

double JsonCursor::positive(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}

double JsonCursor::non_negative(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const double x = number(key);
  if (x < 0) fail(key, "must be >= 0, got " + std::to_string(x));
  return x;
}

long JsonCursor::integer(const std::string& key, long fallback) const {
  return integer(key, fallback, std::numeric_limits<long>::min(),
                 std::numeric_limits<long>::max());
}

long JsonCursor::integer(const std::string& key, long fallback, long lo, long hi) const {
  if (!has(key)) return fallback;
  const auto& v = at(key).json();
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  if (!v.is_number_integer()) fail(key, "must be an integer in " + range + ", got " + v.dump());
  // Read without wrapping: an unsigned value past the range of a long would turn negative.
  if (v.is_number_unsigned() &&
      v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long>::max()))
    fail(key, "must be an integer in " + range + ", got " + v.dump());
  const long x = v.get<long>();
  if (x < lo || x > hi) fail(key, "must be an integer in " + range + ", got " + v.dump());
  return x;
}

std::string JsonCursor::string(const std::string& key) const {
  const auto& v = at(key).json();
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string JsonCursor::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

Vec3 JsonCursor::vec3(const std::string& key) const {
  const auto& v = at(key).json();
  if (!v.is_array() || v.size() != 3) fail(key, "must be an array of 3 numbers");
  Vec3 out;
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number()) fail(key, "must be an array of 3 numbers");
    out[k] = v[k].get<double>();
  }
  if (!out.allFinite()) fail(key, "must be finite");
  return out;
}

Vec3 JsonCursor::vec3(const std::string& key, const Vec3& fallback) const {
  return has(key) ? vec3(key) : fallback;
}

Vec3 JsonCursor::unit_vec3(const std::string& key) const {
  const Vec3 v = vec3(key);
  if (v.norm() < 1e-12) fail(key, "must not be the zero vector");
  return v.normalized();
}

}  // namespace repose::io
