#include "repose/analysis/measured_target.hpp"

#include <cmath>
#include <vector>

#include <fmt/core.h>

#include "repose/analysis/sample_stats.hpp"
#include "repose/error.hpp"

namespace repose::analysis {

MeasuredTarget measured_target(const CsvTable& table, const std::string& container,
                               const std::string& observable) {
  table.require_columns({"container", "observable", "replicate", "value", "unit"});
  std::vector<double> values;
  MeasuredTarget m;
  std::size_t first_row = 0;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    if (table.text(r, "container") != container || table.text(r, "observable") != observable) {
      continue;
    }
    const double v = table.number(r, "value");
    if (values.empty()) {
      m.unit = table.text(r, "unit");
      first_row = r;
    } else if (table.text(r, "unit") != m.unit) {
      throw InputError(table.source(), "unit",
                       fmt::format("line {}: '{}' differs from '{}' on line {} for {} {}",
                                   table.line_of(r), table.text(r, "unit"), m.unit,
                                   table.line_of(first_row), container, observable));
    }
    values.push_back(v);
  }
  if (values.empty()) {
    throw InputError(
        table.source(), "container",
        fmt::format("no rows with container '{}' and observable '{}'", container, observable));
  }
  if (values.size() < 2) {
    throw InputError(
        table.source(), "value",
        fmt::format("only one replicate for {} {}: no standard deviation", container, observable));
  }
  const auto stats = sample_stats(values);
  m.target = {stats.mean, stats.sd, stats.n};
  return m;
}

}  // namespace repose::analysis
