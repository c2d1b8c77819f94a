// A calibration target from the variety's measured data: the long-form table with columns
// container, observable, replicate, value, unit (one row per physical replicate).
#pragma once
#include <string>

#include "repose/analysis/csv_table.hpp"
#include "repose/analysis/root_solver.hpp"

namespace repose::analysis {

struct MeasuredTarget {
  Target target;     // mean, sample standard deviation (n - 1), count
  std::string unit;  // shared by every row used
};

// Throws InputError naming the table and column when a column is missing, when no row matches,
// when the rows disagree on the unit, or when fewer than two replicates leave the standard
// deviation undefined (a single value would silently claim zero measurement uncertainty).
MeasuredTarget measured_target(const CsvTable& table, const std::string& container,
                               const std::string& observable);

}  // namespace repose::analysis
