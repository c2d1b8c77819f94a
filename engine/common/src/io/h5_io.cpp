#include "repose/io/h5_io.hpp"

namespace repose::io {

void write_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v,
                   hsize_t cols) {
  hsize_t d[2] = {cols ? v.size() / cols : v.size(), cols};
  H5::DataSpace sp(cols ? 2 : 1, d);
  auto ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, sp);
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
}

void write_ints(H5::Group& g, const std::string& name, const std::vector<int>& v) {
  hsize_t d[1] = {v.size()};
  H5::DataSpace sp(1, d);
  auto ds = g.createDataSet(name, H5::PredType::STD_I32LE, sp);
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_INT);
}

void write_int64s(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v,
                  hsize_t cols) {
  hsize_t d[2] = {cols ? v.size() / cols : v.size(), cols};
  H5::DataSpace sp(cols ? 2 : 1, d);
  auto ds = g.createDataSet(name, H5::PredType::STD_I64LE, sp);
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_INT64);
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> f;
  f.reserve(3 * v.size());
  for (const auto& x : v) f.insert(f.end(), {x.x(), x.y(), x.z()});
  return f;
}

void write_double_attribute(H5::H5Object& o, const std::string& name, double x) {
  H5::DataSpace scalar;
  o.createAttribute(name, H5::PredType::NATIVE_DOUBLE, scalar)
      .write(H5::PredType::NATIVE_DOUBLE, &x);
}

void write_int64_attribute(H5::H5Object& o, const std::string& name, std::int64_t x) {
  H5::DataSpace scalar;
  o.createAttribute(name, H5::PredType::STD_I64LE, scalar).write(H5::PredType::NATIVE_INT64, &x);
}

void write_string_attribute(H5::H5Object& o, const std::string& name, const std::string& x) {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  H5::DataSpace scalar;
  o.createAttribute(name, t, scalar).write(t, x);
}

void write_string_list_attribute(H5::H5Object& o, const std::string& name,
                                 const std::vector<std::string>& x) {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  hsize_t d[1] = {x.size()};
  H5::DataSpace sp(1, d);
  std::vector<const char*> ptrs;
  for (const auto& s : x) ptrs.push_back(s.c_str());
  auto a = o.createAttribute(name, t, sp);
  if (!x.empty()) a.write(t, ptrs.data());
}

}  // namespace repose::io
