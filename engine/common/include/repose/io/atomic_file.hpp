// Files are written under a temporary name in the same folder and renamed when complete, so an
// interrupted run never leaves a file that looks finished.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace repose {

// Path to write to while working: "<dir>/.<name>.tmp.<pid>".
std::filesystem::path temporary_path_for(const std::filesystem::path& final_path);

// The folder an output goes to, created if missing. A path that is a file, or a folder that
// cannot be made, is the caller's input: an InputError naming the path (exit 2), before
// anything is written.
void make_output_folder(const std::filesystem::path& dir);

// Renames tmp onto final_path (atomic on POSIX within one file system); on failure removes tmp,
// which would otherwise stay beside final_path for ever.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& final_path);

// Removes the temporaries "<dir>/.<name>.tmp.<pid>" of final_path whose process is no longer
// running (a run killed by SIGKILL or a lost node leaves them; SIGTERM and SIGINT clean up).
// A temporary of a live process, this one included, is kept. Returns the removed paths.
std::vector<std::filesystem::path> remove_stale_temporaries(
    const std::filesystem::path& final_path);

// Writes text atomically (removing stale temporaries of final_path first). A final_path that
// is a folder is an InputError; a failed write leaves no temporary.
void write_text_atomically(const std::filesystem::path& final_path, const std::string& text);

}  // namespace repose
