// The container as run-file members: walls, generation region. Geometry follows
// docs/scenarios.md: the floor is the plane z = 0; the box spans x in [0, length], y in [0, width].
#include "repose/scenario/container.hpp"

namespace repose::scenario {

using nlohmann::json;

namespace {

json plane(const std::string& name, const std::string& material, const json& point,
           const json& normal) {
  return {{"name", name},
          {"type", "plane"},
          {"material", material},
          {"point", point},
          {"normal", normal}};
}

json lift_motion(const Container& c) {
  return {{"start", c.lift.start},
          {"velocity", {0.0, 0.0, c.lift.speed}},
          {"stop", c.lift.start + c.lift.travel / c.lift.speed}};
}

}  // namespace

std::string lifted_wall_name(const Container& c) {
  return c.type == ContainerType::kBox ? "baffle" : "cylinder";
}

json container_walls(const Container& c) {
  json walls = json::array();
  walls.push_back(plane("floor", c.floor_material, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}));
  if (c.type == ContainerType::kBox) {
    const auto& b = c.box;
    // Side walls are planes: nothing reaches above the box top, so their height does not matter.
    walls.push_back(plane("back", c.wall_material, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}));
    walls.push_back(plane("front", c.wall_material, {b.length, 0.0, 0.0}, {-1.0, 0.0, 0.0}));
    walls.push_back(plane("side_y0", c.wall_material, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}));
    walls.push_back(plane("side_y1", c.wall_material, {0.0, b.width, 0.0}, {0.0, -1.0, 0.0}));
    // The baffle spans the full width and height; its lower edge sits on the floor.
    walls.push_back({{"name", "baffle"},
                     {"type", "plate"},
                     {"material", c.wall_material},
                     {"center", {b.baffle_x, b.width / 2, b.height / 2}},
                     {"u", {0.0, 1.0, 0.0}},
                     {"v", {0.0, 0.0, 1.0}},
                     {"half_extents", {b.width / 2, b.height / 2}},
                     {"motion", lift_motion(c)}});
  } else {
    const auto& y = c.cylinder;
    walls.push_back({{"name", "cylinder"},
                     {"type", "cylinder"},
                     {"material", c.wall_material},
                     {"base", {y.axis[0], y.axis[1], 0.0}},
                     {"axis", {0.0, 0.0, 1.0}},
                     {"radius", y.inner_diameter / 2},
                     {"height", y.height},
                     {"motion", lift_motion(c)}});
  }
  return walls;
}

json container_insertion_region(const Container& c) {
  const auto [z0, z1] = c.fill.z_range;
  if (c.type == ContainerType::kBox)
    return {{"type", "box"}, {"min", {0.0, 0.0, z0}}, {"max", {c.box.baffle_x, c.box.width, z1}}};
  return {{"type", "cylinder"},
          {"center", {c.cylinder.axis[0], c.cylinder.axis[1]}},
          {"radius", c.cylinder.inner_diameter / 2},
          {"z_min", z0},
          {"z_max", z1}};
}

}  // namespace repose::scenario
