// The `repose` binary run as a user would run it, its stdout and stderr kept: shared by every
// test of a command line.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli {

struct Run {
  int exit_code;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `repose ARGS` with stdout and stderr written to `dir`/stdout and `dir`/stderr.
inline Run run_repose(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout", err = dir / "stderr";
  const std::string cmd = std::string("'") + REPOSE_BINARY + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// A temporary folder, removed at the end, in which the binary is run.
class Workdir {
 public:
  explicit Workdir(const std::string& tag)
      : dir_(std::filesystem::temp_directory_path() /
             ("repose_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~Workdir() { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  std::string read(const std::string& name) const { return slurp(dir_ / name); }
  Run repose(const std::string& args) const { return run_repose(args, dir_); }

 private:
  std::filesystem::path dir_;
};

}  // namespace cli
