// A path under the system's temporary folder that is this test process's own, so that two test
// runs on one machine (two clones' CI, or ctest -j) never write into each other's files.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

namespace scratch {

inline std::filesystem::path path(const std::string& tag) {
  return std::filesystem::temp_directory_path() /
         ("repose_" + tag + "_" + std::to_string(::getpid()));
}

}  // namespace scratch
