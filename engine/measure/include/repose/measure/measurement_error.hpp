// A state that cannot be measured: an empty slice, a bed with no flank, a slope that cannot be
// told from flat. It is an InputError (the result file is the input of `repose measure`, exit 2)
// so the message names the file and what was missing; it never becomes an angle.
#pragma once
#include <string>

#include "repose/error.hpp"

namespace repose::measure {

class MeasurementError : public InputError {
 public:
  MeasurementError(std::string file, std::string field, const std::string& detail)
      : InputError(std::move(file), std::move(field), "cannot measure: " + detail),
        detail_(detail) {}
  // The reason without file and field, so a caller that knows the file can re-issue it.
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

}  // namespace repose::measure
