#include "json_input.hpp"

#include <fstream>

#include <fmt/core.h>

#include "repose/io/json_file.hpp"
#include "repose/error.hpp"

namespace repose::app {

nlohmann::json read_json_file(const std::string& path) {
  return io::read_json_file(path, "file");
}

}  // namespace repose::app
