#include "repose/measure/state_file.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "repose/io/h5_io.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/error.hpp"

namespace repose::measure {

double ParticleState::clump_mass(std::size_t i) const {
  const double s = scale.at(i);
  return template_mass.at(static_cast<std::size_t>(template_id.at(i))) * s * s * s;
}

namespace {

using io::QuietHdf5;

std::vector<hsize_t> dims_of(const H5::DataSet& ds) {
  H5::DataSpace sp = ds.getSpace();
  std::vector<hsize_t> d(static_cast<std::size_t>(sp.getSimpleExtentNdims()));
  sp.getSimpleExtentDims(d.data());
  return d;
}

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path.string()), file_(open(path_)) {}

  bool has(const std::string& name) const {
    // Link-by-link, because H5Lexists on "a/b" fails when "a" is missing; it throws when "a"
    // is a dataset, not a group: then "a/b" is not there either.
    std::string prefix;
    std::size_t start = 1;  // names are absolute
    try {
      while (start <= name.size()) {
        auto end = name.find('/', start);
        if (end == std::string::npos) end = name.size();
        prefix = name.substr(0, end);
        if (!file_.nameExists(prefix)) return false;
        start = end + 1;
      }
    } catch (const H5::Exception&) {
      return false;
    }
    return true;
  }

  bool is_group(const std::string& name) const {
    try {
      return file_.childObjType(name) == H5O_TYPE_GROUP;
    } catch (const H5::Exception&) {
      return false;
    }
  }

  H5::DataSet dataset(const std::string& name, std::size_t rank, hsize_t rows, hsize_t cols) const {
    if (!has(name)) throw InputError(path_, name, "dataset missing");
    H5::DataSet ds;
    try {
      ds = file_.openDataSet(name);
    } catch (const H5::Exception&) {
      throw InputError(path_, name, "is not a dataset");
    }
    const auto d = dims_of(ds);
    const bool ok = d.size() == rank && (rows == 0 || d[0] == rows) && (rank < 2 || d[1] == cols);
    if (!ok) {
      std::string want = rows ? std::to_string(rows) : "N";
      if (rank == 2) want += " x " + std::to_string(cols);
      throw InputError(path_, name, "has the wrong shape (expected " + want + ")");
    }
    return ds;
  }

  std::vector<double> doubles(const std::string& name, hsize_t rows, hsize_t cols = 0) const {
    auto ds = dataset(name, cols ? 2 : 1, rows, cols);
    const auto d = dims_of(ds);
    std::vector<double> v(d[0] * (cols ? cols : 1));
    if (!v.empty()) read(ds, v.data(), H5::PredType::NATIVE_DOUBLE, name);
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(path_, name, "contains a non-finite value");
    return v;
  }

  std::vector<int> ints(const std::string& name, hsize_t rows) const {
    auto ds = dataset(name, 1, rows, 0);
    std::vector<int> v(dims_of(ds)[0]);
    if (!v.empty()) read(ds, v.data(), H5::PredType::NATIVE_INT, name);
    return v;
  }

  std::vector<Vec3> vectors(const std::string& name, hsize_t rows) const {
    auto flat = doubles(name, rows, 3);
    std::vector<Vec3> v(flat.size() / 3);
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    return v;
  }

  double double_attribute(const std::string& object, const std::string& attr) const {
    const std::string field = object + "@" + attr;
    if (!has(object)) throw InputError(path_, object, "group missing");
    try {
      H5::Group g = file_.openGroup(object);
      if (!g.attrExists(attr)) throw InputError(path_, field, "attribute missing");
      double x = 0;
      g.openAttribute(attr).read(H5::PredType::NATIVE_DOUBLE, &x);
      return x;
    } catch (const H5::Exception&) {
      throw InputError(path_, field, "cannot be read as a number");
    }
  }

  const std::string& path() const { return path_; }

 private:
  // HDF5 converts between number types but refuses strings (and other classes); its C++
  // exceptions do not derive from std::exception, so one let through would abort the command.
  void read(const H5::DataSet& ds, void* buffer, const H5::PredType& type,
            const std::string& name) const {
    try {
      ds.read(buffer, type);
    } catch (const H5::Exception&) {
      throw InputError(path_, name, "cannot be read as numbers");
    }
  }

  static H5::H5File open(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path, "", "file does not exist");
    try {
      return H5::H5File(path, H5F_ACC_RDONLY);
    } catch (const H5::Exception&) {
      throw InputError(path, "", "not an HDF5 file or cannot be opened");
    }
  }

  QuietHdf5 quiet_;
  std::string path_;
  H5::H5File file_;
};

}  // namespace

ParticleState read_state(const std::filesystem::path& path, const std::string& group) {
  Reader r(path);
  const std::string g = "/" + group;
  // A group below the root (final, release, snapshots/3): "", "." or ".." as any part of the
  // name would name the root or climb out of it.
  for (std::size_t start = 0;;) {
    const std::size_t end = std::min(group.find('/', start), group.size());
    const std::string part = group.substr(start, end - start);
    if (part.empty() || part == "." || part == "..")
      throw InputError(r.path(), "--group",
                       "'" + group + "' is not a state group (final, release, snapshots/<i>)");
    if (end == group.size()) break;
    start = end + 1;
  }
  if (!r.has(g)) throw InputError(r.path(), g, "group missing");
  if (!r.is_group(g)) throw InputError(r.path(), g, "is not a group");
  ParticleState s;
  s.sphere_radius = r.doubles(g + "/sphere_radius", 0);
  const hsize_t m = s.sphere_radius.size();
  s.sphere_position = r.vectors(g + "/sphere_position", m);
  s.sphere_clump = r.ints(g + "/sphere_clump", m);
  s.position = r.vectors(g + "/position", 0);
  const hsize_t n = s.position.size();
  s.template_id = r.ints(g + "/template", n);
  s.scale = r.doubles(g + "/scale", n);
  try {
    s.time = r.double_attribute(g, "time");
  } catch (const InputError&) {
    s.time = std::nan("");  // the time is informative only; a hand-made state may lack it
  }

  // Every template a clump refers to must be there; the file may hold more.
  int max_id = -1;
  for (int t : s.template_id) {
    if (t < 0) throw InputError(r.path(), g + "/template", "negative template index");
    max_id = std::max(max_id, t);
  }
  if (!r.has("/templates")) throw InputError(r.path(), "/templates", "group missing");
  for (int t = 0; t <= max_id; ++t) {
    const std::string name = "/templates/" + std::to_string(t);
    const double mass = r.double_attribute(name, "mass");
    // NaN or a negative mass would pass into the bulk density as a number.
    if (!(mass > 0) || !std::isfinite(mass))
      throw InputError(r.path(), name + "@mass", "must be a positive finite mass (kg)");
    s.template_mass.push_back(mass);
  }

  for (double rad : s.sphere_radius)
    if (!(rad > 0)) throw InputError(r.path(), g + "/sphere_radius", "radius <= 0");
  for (int c : s.sphere_clump)
    if (c < 0 || static_cast<hsize_t>(c) >= n)
      throw InputError(r.path(), g + "/sphere_clump", "clump index out of range");
  for (double sc : s.scale)
    if (!(sc > 0)) throw InputError(r.path(), g + "/scale", "scale <= 0");
  return s;
}

namespace {

using io::flatten;
using io::write_double_attribute;
using io::write_doubles;
using io::write_ints;
using io::write_string_attribute;

void write_group(H5::H5File& f, const std::string& name, const ParticleState& s) {
  H5::Group g = f.createGroup(name);
  write_double_attribute(g, "time", std::isfinite(s.time) ? s.time : 0.0);
  const std::size_t n = s.clump_count();
  write_doubles(g, "position", flatten(s.position), 3);
  std::vector<double> q;
  for (std::size_t i = 0; i < n; ++i) q.insert(q.end(), {1.0, 0.0, 0.0, 0.0});
  write_doubles(g, "orientation", q, 4);
  write_doubles(g, "velocity", std::vector<double>(3 * n, 0.0), 3);
  write_doubles(g, "angular_velocity", std::vector<double>(3 * n, 0.0), 3);
  write_ints(g, "template", s.template_id);
  write_doubles(g, "scale", s.scale, 0);
  write_doubles(g, "sphere_position", flatten(s.sphere_position), 3);
  write_doubles(g, "sphere_radius", s.sphere_radius, 0);
  write_ints(g, "sphere_clump", s.sphere_clump);
}

}  // namespace

void write_state_file(const std::filesystem::path& path, const StateFileContents& c) {
  QuietHdf5 quiet;
  make_output_folder(path.parent_path());
  const auto tmp = temporary_path_for(path);
  {
    H5::H5File f(tmp.string(), H5F_ACC_TRUNC);
    write_string_attribute(f, "format", "repose-result");
    H5::DataSpace scalar;
    const long long version = 1;
    f.createAttribute("format_version", H5::PredType::NATIVE_INT64, scalar)
        .write(H5::PredType::NATIVE_LLONG, &version);
    H5::Group templates = f.createGroup("/templates");
    for (std::size_t k = 0; k < c.templates.size(); ++k) {
      const auto& t = c.templates[k];
      H5::Group g = templates.createGroup(std::to_string(k));
      write_string_attribute(g, "name", t.name);
      write_double_attribute(g, "mass", t.mass);
      std::vector<double> sp;
      for (const auto& s : t.spheres) sp.insert(sp.end(), {s[0], s[1], s[2], s[3]});
      write_doubles(g, "spheres", sp, 4);
    }
    write_group(f, "/final", c.final_state);
    if (c.release_state) write_group(f, "/release", *c.release_state);
    for (const auto& name : c.omit) {
      if (!f.nameExists(name))
        throw std::invalid_argument("write_state_file: no " + name + " to omit");
      f.unlink(name);
    }
  }
  commit_file(tmp, path);
}

StateFileContents single_sphere_contents(const std::vector<Vec3>& centres,
                                         const std::vector<double>& radii, double density) {
  constexpr double reference_radius = 0.004;
  StateFileContents c;
  ClumpTemplate t;
  t.name = "sphere";
  t.mass = density * 4.0 / 3.0 * M_PI * std::pow(reference_radius, 3);
  t.spheres.push_back(Eigen::Vector4d(0, 0, 0, reference_radius));
  c.templates.push_back(t);
  ParticleState& s = c.final_state;
  s.template_mass = {t.mass};
  for (std::size_t i = 0; i < centres.size(); ++i) {
    s.sphere_position.push_back(centres[i]);
    s.sphere_radius.push_back(radii.at(i));
    s.sphere_clump.push_back(static_cast<int>(i));
    s.position.push_back(centres[i]);
    s.template_id.push_back(0);
    s.scale.push_back(radii[i] / reference_radius);
  }
  return c;
}

}  // namespace repose::measure
