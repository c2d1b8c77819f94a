// The wide tables of simulated runs that the discrepancy analysis reads: one row per run, the
// identifying columns first, then one column per observable. A blank cell means "not measured
// for this run" (a box has no cone angle), which is different from a value of zero.
//
//   verify.csv: container, replicate, seed, <observables...>
//   sens.csv:   parameter, delta, container, replicate, seed, <observables...>
#pragma once
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "repose/analysis/csv_table.hpp"

namespace repose::discrepancy {

struct RunRow {
  std::string parameter;  // empty in a verification table
  double delta = 0;
  std::string container;
  long replicate = 0;
  long seed = 0;
  std::size_t line = 0;                  // line in the file, for messages
  std::map<std::string, double> values;  // observable -> value; blank cells are absent
};

struct RunTable {
  std::string source;                    // the file, for messages
  std::vector<std::string> observables;  // observable columns in header order
  std::vector<RunRow> rows;

  // The values of one (container, observable) over the rows that have it, in file order.
  std::vector<double> values(const std::string& container, const std::string& observable) const;
};

// Every column that is not an identifying column is an observable. Throws InputError naming
// the file, the column and the line for a missing identifying column, a non-numeric cell, or a
// table with no observable columns.
RunTable verification_runs(const analysis::CsvTable& table);
RunTable sensitivity_runs(const analysis::CsvTable& table);

}  // namespace repose::discrepancy
