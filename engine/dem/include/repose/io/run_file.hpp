// The run file: one JSON document describing one simulation (format in docs/run-file.md).
#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "repose/error.hpp"
#include "repose/run/simulation_spec.hpp"

namespace repose {

// Reads, validates and resolves a run file. Any problem is an InputError naming the file and
// the field.
SimulationSpec load_run_file(const std::filesystem::path& path);
SimulationSpec parse_run(const nlohmann::json& doc, const std::string& file);

}  // namespace repose
