// A path under the system's temporary folder that is this test process's own, so that two test
// runs on one machine (two clones' CI, or ctest -j) never write into each other's files. Every
// path handed out is removed when the test process ends, whatever the test left there.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace support {

namespace detail {
struct Registry {
  std::vector<std::filesystem::path> paths;
  ~Registry() {
    std::error_code ignored;  // a path a test never created, or removed itself
    for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
  }
};
}  // namespace detail

inline std::filesystem::path scratch_path(const std::string& tag) {
  static detail::Registry registry;
  auto p =
      std::filesystem::temp_directory_path() / ("repose_" + tag + "_" + std::to_string(::getpid()));
  registry.paths.push_back(p);
  return p;
}

}  // namespace support
