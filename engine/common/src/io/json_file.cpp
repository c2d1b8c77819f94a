#include "repose/io/json_file.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::io {

namespace {

using nlohmann::json;

// A SAX pass that builds nothing and keeps the path of the value being read, so that a
// parse error can say which field it stands in, and that stops at a key given twice in one
// object: a plain parse keeps the last of them silently, so a hand-edited file could hold two
// values of one field and use the one its author did not look at.
class PathTracker : public nlohmann::json_sax<json> {
 public:
  std::string where;  // set by parse_error and by a repeated key
  std::string message;
  std::string repeated;  // the key given twice, if any

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    stack_.push_back({true, "", 0, {}});
    return true;
  }
  bool key(string_t& k) override {
    stack_.back().key = k;
    if (stack_.back().keys.insert(k).second) return true;
    where = path(stack_.size());
    repeated = k;
    return false;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    stack_.push_back({false, "", 0, {}});
    return true;
  }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    // The value that failed has not been counted yet: the innermost array's next index is it.
    where = path(stack_.size(), true);
    message = ex.what();
    return false;
  }

 private:
  struct Frame {
    bool object;
    std::string key;
    size_t next;
    std::set<std::string> keys;  // of an object, those read so far
  };
  // The field of the value being read, through the first `depth` frames. An array's last
  // index is its next one while that value is still being read (`pending`).
  std::string path(size_t depth, bool pending = false) const {
    std::string out;
    for (size_t k = 0; k < depth; ++k) {
      const Frame& f = stack_[k];
      // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "." + key here.
      if (f.object) {
        if (!out.empty()) out += '.';
        out += f.key;
      } else {
        const size_t index = pending && k + 1 == stack_.size() ? f.next : f.next - 1;
        out += '[';
        out += std::to_string(index);
        out += ']';
      }
    }
    return out;
  }
  bool value() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().next;
    return true;
  }
  std::vector<Frame> stack_;
};

}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  try {
    json j = json::parse(text);
    PathTracker tracker;
    json::sax_parse(text, &tracker);
    if (!tracker.repeated.empty())
      throw InputError(
          file, tracker.where,
          "key '" + tracker.repeated + "' is given twice in one object: give each key once");
    return j;
  } catch (const json::exception& e) {
    if (e.id == 406) {  // out_of_range: a number beyond a double, e.g. 1e999
      PathTracker tracker;
      json::sax_parse(text, &tracker);
      throw InputError(file, tracker.where,
                       "number out of range of a double (" + std::string(e.what()) + ")");
    }
    throw InputError(file, "", std::string("malformed JSON: ") + e.what());
  }
}

json read_json_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string(), "", "is a directory, expected the " + what);
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot open the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "", "cannot read the " + what);
  return parse_json_text(ss.str(), path.string());
}

void allow_only(const nlohmann::json& j, std::initializer_list<const char*> allowed,
                const std::string& file, const std::string& at) {
  if (!j.is_object()) return;
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw InputError(file, at.empty() ? key : at + "." + key,
                     fmt::format("unknown key (allowed: {})", list));
  }
}

}  // namespace repose::io
