// Small writing primitives over the HDF5 C++ API, shared by every writer of the result layout
// (docs/hdf5-layout.md).
#pragma once
#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

#include "repose/types.hpp"

namespace repose::io {

// HDF5 prints its own error stack to stderr on every failed call; our messages replace it.
struct QuietHdf5 {
  QuietHdf5() { H5::Exception::dontPrint(); }
};

// cols = 0 writes a 1-D dataset; otherwise v.size()/cols rows of cols columns.
void write_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v,
                   hsize_t cols);
void write_ints(H5::Group& g, const std::string& name, const std::vector<int>& v);
void write_int64s(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v,
                  hsize_t cols);
std::vector<double> flatten(const std::vector<Vec3>& v);

void write_double_attribute(H5::H5Object& o, const std::string& name, double x);
void write_int64_attribute(H5::H5Object& o, const std::string& name, std::int64_t x);
void write_string_attribute(H5::H5Object& o, const std::string& name, const std::string& x);
void write_string_list_attribute(H5::H5Object& o, const std::string& name,
                                 const std::vector<std::string>& x);

}  // namespace repose::io
