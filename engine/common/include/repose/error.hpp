// Errors caused by what the user gave us. They name the file and the field so that the message
// alone is enough to fix the input; the command line turns them into exit code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace repose {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, const std::string& message)
      : std::runtime_error(compose(file, field, message)),
        file_(std::move(file)),
        field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string compose(const std::string& file, const std::string& field,
                             const std::string& message) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!field.empty()) s += ": field '" + field + "'";
    return s + ": " + message;
  }
  std::string file_, field_;
};

}  // namespace repose
