#include "repose/io/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <fstream>
#include <stdexcept>

#include "repose/error.hpp"

namespace repose {

std::filesystem::path temporary_path_for(const std::filesystem::path& final_path) {
  auto dir = final_path.parent_path();
  auto name = "." + final_path.filename().string() + ".tmp." + std::to_string(::getpid());
  return dir / name;
}

namespace {

// kill(pid, 0) fails with ESRCH only when no such process exists; EPERM means another user's.
bool process_alive(long pid) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

}  // namespace

std::vector<std::filesystem::path> remove_stale_temporaries(
    const std::filesystem::path& final_path) {
  namespace fs = std::filesystem;
  std::vector<fs::path> removed;
  const fs::path dir = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  const std::string prefix = "." + final_path.filename().string() + ".tmp.";
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return removed;
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (process_alive(std::stol(digits))) continue;
    std::error_code rm;
    if (fs::remove(entry.path(), rm)) removed.push_back(entry.path());
  }
  return removed;
}

void make_output_folder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) return;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir.string(), "", "is a file, not a folder: give a folder to write into");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot create this output folder: " + ec.message());
}

void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& final_path) {
  std::error_code ec;
  std::filesystem::rename(tmp, final_path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + final_path.string() + ": " +
                             ec.message());
  }
}

void write_text_atomically(const std::filesystem::path& final_path, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(final_path, ec))
    throw InputError(final_path.string(), "", "is a folder: give the path of a file to write");
  make_output_folder(final_path.parent_path());
  remove_stale_temporaries(final_path);
  auto tmp = temporary_path_for(final_path);
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("error writing " + tmp.string());
    }
  }
  commit_file(tmp, final_path);
}

}  // namespace repose
