#include "repose/analysis/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::analysis {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

// Fields may be quoted so that a label can hold a comma; "" inside quotes is one quote.
std::vector<std::string> split_record(std::string_view line, const std::string& source,
                                      std::size_t line_number) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  bool was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"' && trim(field).empty()) {
      quoted = was_quoted = true;
      field.clear();
    } else if (c == ',') {
      fields.push_back(was_quoted ? field : trim(field));
      field.clear();
      was_quoted = false;
    } else if (was_quoted) {
      if (c != ' ' && c != '\t' && c != '\r') {
        throw InputError(source, "",
                         fmt::format("line {}: text after a closing quote", line_number));
      }
    } else {
      field += c;
    }
  }
  if (quoted) {
    throw InputError(source, "", fmt::format("line {}: unterminated quoted field", line_number));
  }
  fields.push_back(was_quoted ? field : trim(field));
  return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

CsvTable CsvTable::parse(std::string_view text, std::string source) {
  CsvTable table;
  table.source_ = std::move(source);
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (trim(line).empty()) continue;
    auto fields = split_record(line, table.source_, line_number);
    if (table.header_.empty()) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty()) {
          throw InputError(table.source_, "", fmt::format("header column {} is empty", i + 1));
        }
        for (std::size_t j = 0; j < i; ++j) {
          if (fields[j] == fields[i]) {
            throw InputError(table.source_, fields[i], "column appears twice in the header");
          }
        }
      }
      table.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != table.header_.size()) {
      throw InputError(table.source_, "",
                       fmt::format("line {} has {} fields, the header has {}", line_number,
                                   fields.size(), table.header_.size()));
    }
    table.cells_.push_back(std::move(fields));
    table.lines_.push_back(line_number);
  }
  if (table.header_.empty()) throw InputError(table.source_, "", "no header row");
  return table;
}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header_) {
    if (h == name) return true;
  }
  return false;
}

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  std::string existing;
  for (const auto& h : header_) existing += (existing.empty() ? "" : ", ") + h;
  throw InputError(source_, name, fmt::format("missing column (the header has: {})", existing));
}

void CsvTable::require_columns(const std::vector<std::string>& names) const {
  for (const auto& n : names) column_index(n);
}

const std::string& CsvTable::text(std::size_t row, std::size_t column) const {
  return cells_.at(row).at(column);
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  return text(row, column_index(column));
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  const std::string& s = text(row, column);
  double value = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && *begin == '+') ++begin;  // from_chars does not take a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (s.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(source_, column,
                     fmt::format("line {}: '{}' is not a finite number", lines_[row], s));
  }
  return value;
}

long CsvTable::integer(std::size_t row, const std::string& column) const {
  const std::string& s = text(row, column);
  long value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
    throw InputError(source_, column,
                     fmt::format("line {}: '{}' is not an integer", lines_[row], s));
  }
  return value;
}

}  // namespace repose::analysis
