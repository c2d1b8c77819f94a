// The engine's identity at run time: the checkout's commit (the source digests are generated at
// build time, cmake/source_identity.cmake).
#include <cstdio>
#include <string>

#include "repose/version.hpp"

namespace repose {

namespace {
std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) out += buf;
  if (pclose(p) != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}
}  // namespace

const std::string& git_commit() {
  static const std::string commit = [] {
    const std::string dir = REPOSE_SOURCE_DIR;
    std::string c = run("git -C '" + dir + "' rev-parse HEAD 2>/dev/null");
    if (c.empty()) return std::string("unknown");
    const std::string dirty =
        run("git -C '" + dir +
            "' status --porcelain --untracked-files=no -- engine CMakeLists.txt cmake "
            "2>/dev/null");
    return dirty.empty() ? c : c + "-dirty";
  }();
  return commit;
}

}  // namespace repose
