#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>

#include "repose/error.hpp"
#include "repose/variety/variety.hpp"

namespace repose::variety {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The unit an observable must carry. Names follow docs/varieties.md (measured.csv); an observable not covered by a
// rule may use any of the SI units the pipeline knows.
std::string required_unit(const std::string& observable) {
  if (observable.rfind("angle", 0) == 0) return "deg";
  for (const char* len : {"height", "radius", "length", "width", "diameter", "depth"})
    if (observable.find(len) != std::string::npos) return "m";
  if (observable.find("fraction") != std::string::npos) return "1";
  if (observable.find("density") != std::string::npos) return "kg/m3";
  return "";
}

// An angle of repose lies strictly between flat and vertical; "" if the value is possible. Other
// observables are not bounded here: a synthetic variety adds noise to simulated values, which
// may carry a fraction or a height a little past its physical range.
std::string implausible(const Measurement& m) {
  if (m.observable.rfind("angle", 0) == 0 && !(m.value > 0 && m.value < 90))
    return fmt::format("angle {} deg is not an angle of repose: it must lie in (0, 90) deg",
                       m.value);
  return "";
}

}  // namespace

std::vector<Measurement> read_measured_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(file, "", "is a directory, expected the measured-data CSV file");
  std::ifstream in(path);
  if (!in) throw InputError(file, "", "missing or unreadable");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file, "", "empty file: expected a header line");
  const auto header = split(line);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i)
    // A column named twice would leave the value read to the order of the columns.
    if (!col.emplace(header[i], i).second)
      throw InputError(file, header[i],
                       fmt::format("line 1: column '{}' is named twice in the header", header[i]));
  for (const char* need : {"container", "observable", "replicate", "value", "unit"})
    if (!col.count(need)) throw InputError(file, need, "column missing from the header");
  std::vector<Measurement> out;
  std::vector<int> line_of;  // line of each kept measurement
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto c = split(line);
    if (c.size() != header.size())
      throw InputError(
          file, "", fmt::format("line {}: {} cells, header has {}", ln, c.size(), header.size()));
    Measurement m;
    m.container = c[col["container"]];
    m.observable = c[col["observable"]];
    m.unit = c[col["unit"]];
    if (m.container.empty()) throw InputError(file, "container", fmt::format("line {}: empty", ln));
    if (m.observable.empty())
      throw InputError(file, "observable", fmt::format("line {}: empty", ln));
    try {
      size_t used = 0;
      const std::string& v = c[col["value"]];
      m.value = std::stod(v, &used);
      if (used != v.size() || !std::isfinite(m.value)) throw std::invalid_argument(v);
    } catch (const std::exception&) {
      throw InputError(file, "value",
                       fmt::format("line {}: '{}' is not a number", ln, c[col["value"]]));
    }
    try {
      size_t used = 0;
      const std::string& r = c[col["replicate"]];
      m.replicate = std::stoi(r, &used);
      if (used != r.size() || m.replicate < 1) throw std::invalid_argument(r);
    } catch (const std::exception&) {
      throw InputError(file, "replicate",
                       fmt::format("line {}: '{}' is not a replicate number (1, 2, ...)", ln,
                                   c[col["replicate"]]));
    }
    const std::string need = required_unit(m.observable);
    if (!need.empty() && m.unit != need)
      throw InputError(file, "unit",
                       fmt::format("line {}: observable '{}' must be in {}, not '{}'", ln,
                                   m.observable, need, m.unit));
    if (need.empty() && m.unit != "deg" && m.unit != "m" && m.unit != "1" && m.unit != "s" &&
        m.unit != "kg" && m.unit != "kg/m3")
      throw InputError(
          file, "unit",
          fmt::format("line {}: unknown unit '{}' (deg, m, 1, s, kg, kg/m3)", ln, m.unit));
    for (const auto& o : out)
      if (o.container == m.container && o.observable == m.observable && o.unit != m.unit)
        throw InputError(file, "unit",
                         fmt::format("line {}: '{}' in {} was given in '{}' before", ln,
                                     m.observable, m.unit, o.unit));
    if (const std::string why = implausible(m); !why.empty())
      throw InputError(file, "value", fmt::format("line {}: {}", ln, why));
    for (size_t k = 0; k < out.size(); ++k) {
      const auto& o = out[k];
      if (o.container != m.container || o.observable != m.observable ||
          o.replicate != m.replicate)
        continue;
      if (o.value == m.value)
        throw InputError(file, "replicate",
                         fmt::format("line {}: duplicated row, the same as line {} ({} {} "
                                     "replicate {})",
                                     ln, line_of[k], m.container, m.observable, m.replicate));
      throw InputError(file, "replicate",
                       fmt::format("line {}: replicate {} of {} {} is given twice (line {}: {}, "
                                   "line {}: {})",
                                   ln, m.replicate, m.container, m.observable, line_of[k],
                                   o.value, ln, m.value));
    }
    out.push_back(std::move(m));
    line_of.push_back(ln);
  }
  if (out.empty()) throw InputError(file, "", "no measurements");
  return out;
}

std::vector<ObservableSummary> Variety::summarise_measured() const {
  std::vector<ObservableSummary> out;
  for (const auto& m : measured) {
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) {
      return s.container == m.container && s.observable == m.observable;
    });
    if (it == out.end())
      it = out.insert(out.end(), ObservableSummary{m.container, m.observable, m.unit});
    it->n += 1;
    it->mean += m.value;
  }
  for (auto& s : out) {
    s.mean /= s.n;
    double ss = 0;
    for (const auto& m : measured)
      if (m.container == s.container && m.observable == s.observable)
        ss += (m.value - s.mean) * (m.value - s.mean);
    s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0;
  }
  return out;
}

}  // namespace repose::variety
