#include "io/result_writer.hpp"

#include "repose/io/h5_io.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/version.hpp"

namespace repose::io {

void TimeSeries::sample(const Solver& s) {
  const auto e = s.energies();
  const auto c = s.contacts();
  time.push_back(s.time());
  ke_translational.push_back(e.translational);
  ke_rotational.push_back(e.rotational);
  max_velocity.push_back(e.max_speed);
  contacts_particle.push_back(c.particle);
  for (long n : c.per_wall) contacts_wall.push_back(n);
  for (int w = 0; w < static_cast<int>(s.spec().walls.size()); ++w) {
    const Vec3 d = s.wall_displacement(w);
    wall_displacement.insert(wall_displacement.end(), {d.x(), d.y(), d.z()});
  }
}

ResultWriter::ResultWriter(const std::filesystem::path& final_path, const SimulationSpec& spec)
    : final_(final_path), tmp_(temporary_path_for(final_path)), spec_(spec) {
  QuietHdf5 quiet;
  file_ = std::make_unique<H5::H5File>(tmp_.string(), H5F_ACC_TRUNC);
  file_->createGroup("/snapshots");
}

ResultWriter::~ResultWriter() {
  if (finished_) return;
  file_.reset();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void ResultWriter::write_state(const std::string& name, const Solver& s, bool viewer_arrays) {
  H5::Group g = file_->createGroup(name);
  write_double_attribute(g, "time", s.time());
  const int n = s.clump_count(), m = s.sphere_count();
  std::vector<Vec3> x(n), v(n), w(n), sp(m);
  std::vector<double> q, scale(n), rad(m);
  std::vector<int> tmpl(n), owner(m);
  for (int i = 0; i < n; ++i) {
    x[i] = s.position(i);
    v[i] = s.velocity(i);
    w[i] = s.angular_velocity(i);
    const Quat o = s.orientation(i);
    q.insert(q.end(), {o.w(), o.x(), o.y(), o.z()});
    scale[i] = s.scale(i);
    tmpl[i] = s.template_id(i);
  }
  for (int k = 0; k < m; ++k) {
    sp[k] = s.sphere_position(k);
    rad[k] = s.sphere_radius(k);
    owner[k] = s.sphere_clump(k);
  }
  write_doubles(g, "position", flatten(x), 3);
  write_doubles(g, "orientation", q, 4);
  write_doubles(g, "velocity", flatten(v), 3);
  write_doubles(g, "angular_velocity", flatten(w), 3);
  write_ints(g, "template", tmpl);
  write_doubles(g, "scale", scale, 0);
  write_doubles(g, "sphere_position", flatten(sp), 3);
  write_doubles(g, "sphere_radius", rad, 0);
  write_ints(g, "sphere_clump", owner);
  std::vector<Vec3> wd;
  for (int k = 0; k < static_cast<int>(spec_.walls.size()); ++k)
    wd.push_back(s.wall_displacement(k));
  write_doubles(g, "wall_displacement", flatten(wd), 3);
  if (!viewer_arrays) return;
  // Per-sphere copies of the clump state, so that a viewer colours each sphere by them.
  std::vector<Vec3> sv(m), sw(m);
  std::vector<double> sq;
  std::vector<int> stmpl(m), index(m);
  sq.reserve(4 * static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    const int c = owner[k];
    sv[k] = v[c] + w[c].cross(sp[k] - x[c]);  // the sphere centre's velocity in the rigid clump
    sw[k] = w[c];
    sq.insert(sq.end(), {q[4 * c], q[4 * c + 1], q[4 * c + 2], q[4 * c + 3]});
    stmpl[k] = tmpl[c];
    index[k] = k;
  }
  write_doubles(g, "sphere_velocity", flatten(sv), 3);
  write_doubles(g, "sphere_angular_velocity", flatten(sw), 3);
  write_doubles(g, "sphere_orientation", sq, 4);
  write_ints(g, "sphere_template", stmpl);
  write_ints(g, "sphere_vertex", index);
}

void ResultWriter::write_snapshot(const Solver& s) {
  write_state("/snapshots/" + std::to_string(snapshot_times_.size()), s, true);
  snapshot_times_.push_back(s.time());
  snapshot_spheres_.push_back(s.sphere_count());
  std::vector<Vec3> wd;
  for (int k = 0; k < static_cast<int>(spec_.walls.size()); ++k)
    wd.push_back(s.wall_displacement(k));
  snapshot_walls_.push_back(std::move(wd));
}

void ResultWriter::finish(const Solver& s, const TimeSeries& ts, const RunSummary& sum,
                          const std::string& start_utc, const std::string& end_utc) {
  H5::H5File& f = *file_;
  write_string_attribute(f, "format", "repose-result");
  write_int64_attribute(f, "format_version", 1);

  H5::Group meta = f.createGroup("/meta");
  write_string_attribute(meta, "engine_version", engine_version());
  write_string_attribute(meta, "git_commit", git_commit());
  write_string_attribute(meta, "engine_source_hash", engine_source_hash());
  write_string_attribute(meta, "engine_simulation_hash", engine_simulation_hash());
  write_string_attribute(meta, "run_name", spec_.name);
  write_string_attribute(meta, "input_file", spec_.input_file);
  write_string_attribute(meta, "input_json", spec_.input.dump());
  write_int64_attribute(meta, "seed", static_cast<std::int64_t>(spec_.seed));
  write_int64_attribute(meta, "threads", spec_.threads);
  write_double_attribute(meta, "time_step", spec_.time_step);
  write_double_attribute(meta, "rayleigh_time", spec_.rayleigh_time);
  write_double_attribute(meta, "step_fraction", spec_.step_fraction);
  write_double_attribute(meta, "stiffness_scale", spec_.stiffness_scale);
  write_string_attribute(meta, "rolling_model", spec_.contact[ContactKind::kRolling].model);
  write_string_attribute(meta, "contact_json", spec_.contact.to_json().dump());
  write_string_attribute(meta, "start_utc", start_utc);
  write_string_attribute(meta, "end_utc", end_utc);
  write_double_attribute(meta, "wall_time_s", sum.wall_time);
  write_int64_attribute(meta, "steps", sum.steps);
  write_double_attribute(meta, "end_time", sum.end_time);
  write_string_attribute(meta, "stop_reason", sum.stop_reason);
  write_int64_attribute(meta, "particles_inserted", sum.inserted);
  write_int64_attribute(meta, "particles_requested", sum.requested);
  write_int64_attribute(meta, "neighbor_rebuilds", sum.neighbor_rebuilds);

  H5::Group templates = f.createGroup("/templates");
  for (size_t k = 0; k < spec_.templates.size(); ++k) {
    const auto& t = spec_.templates[k];
    H5::Group g = templates.createGroup(std::to_string(k));
    write_string_attribute(g, "name", t.name);
    write_string_attribute(g, "material", spec_.materials[t.material].name);
    write_double_attribute(g, "mass", t.mass);
    write_double_attribute(g, "volume", t.volume);
    H5::DataSpace three(1, std::array<hsize_t, 1>{3}.data());
    g.createAttribute("inertia", H5::PredType::NATIVE_DOUBLE, three)
        .write(H5::PredType::NATIVE_DOUBLE, t.inertia.data());
    std::vector<double> sp;
    for (const auto& s4 : t.spheres)
      sp.insert(sp.end(), {s4.center.x(), s4.center.y(), s4.center.z(), s4.radius});
    write_doubles(g, "spheres", sp, 4);
  }

  H5::Group walls = f.createGroup("/walls");
  std::vector<std::string> names;
  const size_t nw = spec_.walls.size();
  for (size_t w = 0; w < nw; ++w) {
    const auto& wall = spec_.walls[w];
    names.push_back(wall.name);
    H5::Group g = walls.createGroup(wall.name);
    write_string_attribute(g, "type", to_string(wall.type));
    write_string_attribute(g, "material", spec_.materials[wall.material].name);
    std::vector<double> d;
    for (size_t t = 0; t < ts.size(); ++t)
      for (int c = 0; c < 3; ++c) d.push_back(ts.wall_displacement[(t * nw + w) * 3 + c]);
    write_doubles(g, "displacement", d, 3);
  }
  write_string_list_attribute(walls, "names", names);

  H5::Group series = f.createGroup("/timeseries");
  write_doubles(series, "time", ts.time, 0);
  write_doubles(series, "ke_translational", ts.ke_translational, 0);
  write_doubles(series, "ke_rotational", ts.ke_rotational, 0);
  write_doubles(series, "max_velocity", ts.max_velocity, 0);
  write_int64s(series, "contacts_particle", ts.contacts_particle, 0);
  write_int64s(series, "contacts_wall", ts.contacts_wall, nw > 0 ? nw : 1);

  write_state("/final", s, true);  // with the viewer arrays that final.xdmf shows
  f.close();
  file_.reset();
  commit_file(tmp_, final_);
  finished_ = true;
}

}  // namespace repose::io
