// repose shapes: build a multi-sphere clump template from a kernel shape class or a closed STL
// mesh, or a whole shapes file from a spec; prints how well the spheres reproduce the solid.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/io/json_file.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/error.hpp"
#include "repose/shapes/builder.hpp"

namespace {

constexpr const char* kAbout = R"(Three forms:
  repose shapes --class CLASS --size L,W,T --spheres N [--volume V] --out FILE
  repose shapes --stl MESH.stl --spheres N [--volume V] --out FILE
  repose shapes --spec SPEC.json --out SHAPES.json
CLASS is horse_tooth, spherical_cone, spheroid, oblate or irregular (docs/shapes.md). Prints how
well the spheres reproduce the solid (volume error, coverage, extent).
)";

using repose::InputError;

using repose::app::parse_number;

void print_fit(const repose::shapes::TemplateDefinition& t) {
  const auto& b = t.provenance["build"];
  const auto& f = b["fit"];
  fmt::print("{}: {} spheres (asked {})\n", t.name, b["spheres_used"].get<int>(),
             b["spheres_requested"].get<int>());
  fmt::print("  solid volume   {:.4e} m^3 ({})\n", f["solid_volume_m3"].get<double>(),
             f["solid_volume_exact"].get<bool>() ? "exact" : "voxel estimate");
  fmt::print("  union volume   {:.4e} m^3\n", f["union_volume_m3"].get<double>());
  fmt::print("  volume error   {:+.2f} %\n", 100 * f["volume_error"].get<double>());
  fmt::print("  covered        {:.1f} % of the solid; {:.1f} % of the union lies outside it\n",
             100 * f["covered_fraction"].get<double>(), 100 * f["outside_fraction"].get<double>());
  const auto& e = f["extent_m"];
  fmt::print("  extent         {:.3f} x {:.3f} x {:.3f} mm\n", 1e3 * e[0].get<double>(),
             1e3 * e[1].get<double>(), 1e3 * e[2].get<double>());
  if (b["length_scale"].get<double>() != 1.0)
    fmt::print("  scaled by {:.4f} in length to {:.4e} m^3\n", b["length_scale"].get<double>(),
               b["model_volume_m3"].get<double>());
}

int run_shapes(const std::vector<std::string>& args) {
  using namespace repose::shapes;
  BuildRequest rq;
  repose::app::CommandLine cl("repose shapes", kAbout);
  cl.option("class", "CLASS", "a kernel shape class (docs/shapes.md)");
  cl.option("size", "L,W,T", "kernel length, width, thickness in m (body x, y, z)");
  cl.option("stl", "MESH.stl", "a closed STL mesh instead of a class");
  cl.option("spec", "SPEC.json", "build a whole shapes file from a spec");
  cl.option("out", "FILE", "where the template or shapes file is written", true);
  cl.option("spheres", "N", "number of spheres (default 20)");
  cl.option("volume", "V", "scale the model uniformly to this volume, m^3 (recorded)");
  cl.option("name", "NAME", "template name (default: the class, or the mesh file's stem)");
  cl.option("material", "NAME", "material name (default corn)");
  cl.option("resolution", "N", "voxels across the smallest extent (default 24)");
  cl.option("min-radius", "R", "smallest sphere radius in m (default 0.1 x smallest extent)");
  cl.option("radius-growth", "G,G,...",
            "added to the distance to the surface, x the smallest extent (default 0,0.01,0.02)");
  cl.option("outside-weight", "W",
            "cost of a sphere's volume outside the solid per unit inside volume gained");
  if (const auto rc = cl.parse(args)) return *rc;
  const std::string out = cl.required("out"), spec = cl.get_or("spec", ""),
                    cls_name = cl.get_or("class", ""), size_text = cl.get_or("size", "");
  rq.stl = cl.get_or("stl", "");
  rq.name = cl.get_or("name", rq.name);
  rq.material = cl.get_or("material", rq.material);
  if (const auto v = cl.get("spheres"))
    rq.fill.spheres = static_cast<int>(
        repose::app::parse_integer(*v, "--spheres", 1, repose::shapes::kMaxSpheres));
  if (const auto v = cl.get("resolution"))
    rq.fill.resolution = static_cast<int>(repose::app::parse_integer(
        *v, "--resolution", repose::shapes::kMinResolution, repose::shapes::kMaxResolution));
  if (const auto v = cl.get("min-radius")) rq.fill.min_radius = parse_number(*v, "--min-radius");
  if (const auto v = cl.get("volume")) rq.target_volume = parse_number(*v, "--volume");
  if (const auto v = cl.get("outside-weight"))
    rq.fill.outside_weight = parse_number(*v, "--outside-weight");
  if (const auto v = cl.get("radius-growth")) {
    rq.fill.radius_growth.clear();
    std::istringstream s(*v);
    for (std::string part; std::getline(s, part, ',');)
      rq.fill.radius_growth.push_back(parse_number(part, "--radius-growth"));
  }
  if (!spec.empty()) {
    const nlohmann::json j = repose::io::read_json_file(spec, "shape spec file");
    const nlohmann::json shapes = build_shapes_file(j, spec);
    for (const auto& t : shapes["templates"]) print_fit(template_from_json(t, out));
    repose::write_text_atomically(out, shapes.dump(1) + "\n");
    return 0;
  }
  if (cls_name.empty() == rq.stl.empty())
    throw InputError("<command line>", "--class/--stl", "give exactly one of them");
  if (rq.fill.spheres < 1) throw InputError("<command line>", "--spheres", "must be at least 1");
  if (!(rq.fill.min_radius >= 0))
    throw InputError("<command line>", "--min-radius", "must be >= 0");
  if (rq.target_volume && !(*rq.target_volume > 0))
    throw InputError("<command line>", "--volume", "must be positive (m^3)");
  if (!cls_name.empty()) {
    rq.shape_class = parse_shape_class(cls_name);
    if (!rq.shape_class)
      throw InputError("<command line>", "--class",
                       fmt::format("unknown shape class '{}'", cls_name));
    std::istringstream s(size_text);
    std::string part;
    int k = 0;
    while (std::getline(s, part, ',')) {
      if (k == 3) break;
      rq.size[k++] = parse_number(part, "--size");
    }
    if (k != 3 || std::getline(s, part) || !(rq.size.minCoeff() > 0))
      throw InputError("<command line>", "--size", "expected three positive lengths L,W,T in m");
    if (rq.name.empty()) rq.name = cls_name;
  } else if (rq.name.empty()) {
    rq.name = std::filesystem::path(rq.stl).stem().string();
  }
  const TemplateDefinition t = build_template(rq);
  print_fit(t);
  repose::write_text_atomically(out, to_json(t).dump(1) + "\n");
  return 0;
}

const repose::app::CommandRegistration reg{"shapes", "build multi-sphere kernel templates",
                                           &run_shapes};

}  // namespace
