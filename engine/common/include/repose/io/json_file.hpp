// Reads a JSON file as an InputError-raising loader: a missing file, a directory, malformed JSON
// and a number out of range of a double (1e999) each name the file, and the last also names the
// field where the number stands (e.g. "insertions[0].count").
#pragma once
#include <filesystem>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace repose::io {

// `what` describes the file in the messages ("run file", "shapes file").
nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what);

// Parses `text` read from `file`; the errors are those of read_json_file.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

// Keys of the object `j` (at field path `at`, "" for the top) not in `allowed` are an
// InputError naming the file and the key, as in run files: a misspelt key would otherwise be
// ignored (a misspelt size_distribution would silently turn the distribution off). A `j` that
// is not an object is left to the code that reads it, which checks its type.
void allow_only(const nlohmann::json& j, std::initializer_list<const char*> allowed,
                const std::string& file, const std::string& at);

}  // namespace repose::io
