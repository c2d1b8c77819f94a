// The command line of one subcommand, parsed by CLI11: "--name value" and "--name=value" in any
// order around the positionals, generated help (--help, -h) on stdout, and usage errors on stderr
// with exit code 2. An unknown option is refused by name with the closest known one suggested,
// and a single-valued option given twice is an error, so a typo never silently falls back to a
// default. CLI11 stays behind this header: the commands only declare and read their options.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace repose::app {

class CommandLine {
 public:
  // `command` as the user types it ("repose simulate"); `about` is printed under the options.
  CommandLine(const std::string& command, const std::string& about);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  // Declarations. Names are given without dashes; a positional's name is its placeholder
  // ("RUN.json") and is read back with get() under that name.
  void positional(const std::string& name, const std::string& help, bool required = true);
  void option(const std::string& name, const std::string& value_name, const std::string& help,
              bool required = false);
  void repeatable(const std::string& name, const std::string& value_name, const std::string& help);
  void flag(const std::string& name, const std::string& help);

  // Parses `args` (the words after the subcommand). Returns the exit code the command should
  // return at once (0 after printing help, 2 after a usage error), or nothing to go on.
  std::optional<int> parse(const std::vector<std::string>& args);

  std::string help() const;
  std::optional<std::string> get(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  std::string required(const std::string& name) const;
  double number_or(const std::string& name, double fallback) const;
  std::vector<std::string> all(const std::string& name) const;
  bool has(const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Splits "NAME=VALUE" as given to `option`; both parts must be non-empty.
std::pair<std::string, std::string> split_assignment(const std::string& text,
                                                     const std::string& option);
// A finite number, the whole text (no trailing characters, no 1e999).
double parse_number(const std::string& text, const std::string& option);
// An integer in [lo, hi], checked before any cast (4294967297 would wrap to 1 as an int).
long long parse_integer(const std::string& text, const std::string& option, long long lo,
                        long long hi);

// The known name closest to `word` within a small edit distance, for "did you mean" hints.
std::optional<std::string> closest_name(const std::string& word,
                                        const std::vector<std::string>& known);

}  // namespace repose::app
