// Reads a JSON document field by field and reports any problem as an InputError that names the
// file and the full path of the field (e.g. "walls[2].radius").
#pragma once
#include <initializer_list>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "repose/error.hpp"
#include "repose/types.hpp"

namespace repose::io {

class JsonCursor {
 public:
  JsonCursor(const nlohmann::json& j, std::string file, std::string path = "")
      : j_(&j), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& json() const { return *j_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string path_of(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  bool has(const std::string& key) const { return j_->is_object() && j_->contains(key); }
  JsonCursor at(const std::string& key) const;  // required
  JsonCursor at(size_t index) const;            // array element
  size_t size() const { return j_->size(); }

  // Every key of this object must be one of these.
  void allow_only(std::initializer_list<const char*> keys) const;
  void require_object() const;
  void require_array(const std::string& key) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;
  double positive(const std::string& key, double fallback) const;
  double non_negative(const std::string& key, double fallback) const;
  long integer(const std::string& key, long fallback) const;
  // An integer in [lo, hi]; anything else (a fraction, a value that would wrap) names the field.
  long integer(const std::string& key, long fallback, long lo, long hi) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  Vec3 vec3(const std::string& key) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  Vec3 unit_vec3(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(file_, key.empty() ? path_ : path_of(key), message);
  }

 private:
  const nlohmann::json* j_;
  std::string file_, path_;
};

}  // namespace repose::io
