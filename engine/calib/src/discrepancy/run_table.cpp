#include "repose/discrepancy/run_table.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::discrepancy {
namespace {

RunTable read_runs(const analysis::CsvTable& table, const std::vector<std::string>& id_columns) {
  table.require_columns(id_columns);
  RunTable runs;
  runs.source = table.source();
  for (const auto& h : table.header()) {
    if (std::find(id_columns.begin(), id_columns.end(), h) == id_columns.end()) {
      runs.observables.push_back(h);
    }
  }
  if (runs.observables.empty()) {
    throw InputError(table.source(), "", "no observable columns after the identifying columns");
  }
  const bool with_parameter = table.has_column("parameter");
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    RunRow row;
    row.line = table.line_of(r);
    if (with_parameter) {
      row.parameter = table.text(r, "parameter");
      if (row.parameter.empty()) {
        throw InputError(table.source(), "parameter", fmt::format("line {}: empty", row.line));
      }
      row.delta = table.number(r, "delta");
    }
    row.container = table.text(r, "container");
    if (row.container.empty()) {
      throw InputError(table.source(), "container", fmt::format("line {}: empty", row.line));
    }
    row.replicate = table.integer(r, "replicate");
    row.seed = table.integer(r, "seed");
    for (const auto& o : runs.observables) {
      if (!table.text(r, o).empty()) row.values[o] = table.number(r, o);
    }
    runs.rows.push_back(std::move(row));
  }
  return runs;
}

}  // namespace

std::vector<double> RunTable::values(const std::string& container,
                                     const std::string& observable) const {
  std::vector<double> v;
  for (const auto& row : rows) {
    if (row.container != container) continue;
    const auto it = row.values.find(observable);
    if (it != row.values.end()) v.push_back(it->second);
  }
  return v;
}

RunTable verification_runs(const analysis::CsvTable& table) {
  return read_runs(table, {"container", "replicate", "seed"});
}

RunTable sensitivity_runs(const analysis::CsvTable& table) {
  return read_runs(table, {"parameter", "delta", "container", "replicate", "seed"});
}

}  // namespace repose::discrepancy
