// A comma-separated table with a header row, read whole. Every accessor that can fail on user
// data throws InputError naming the file, the column and the line, so a bad value can be found
// and fixed from the message alone.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace repose::analysis {

class CsvTable {
 public:
  static CsvTable read(const std::filesystem::path& path);
  // `source` names the text in error messages (usually its file name).
  static CsvTable parse(std::string_view text, std::string source);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t row_count() const { return cells_.size(); }

  bool has_column(const std::string& name) const;
  // Throws InputError(source, name, ...) listing the columns that do exist.
  std::size_t column_index(const std::string& name) const;
  void require_columns(const std::vector<std::string>& names) const;

  const std::string& text(std::size_t row, std::size_t column) const;
  const std::string& text(std::size_t row, const std::string& column) const;
  // A finite decimal number; anything else (empty, "n/a", "1.2x", inf, nan) is an InputError
  // naming the column and the line in the file.
  double number(std::size_t row, const std::string& column) const;
  long integer(std::size_t row, const std::string& column) const;

  // 1-based line of the file a data row came from (blank lines are skipped, so rows and lines
  // drift apart).
  std::size_t line_of(std::size_t row) const { return lines_[row]; }

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::size_t> lines_;
};

}  // namespace repose::analysis
