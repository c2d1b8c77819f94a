// The five kernel shape classes of Shi et al. (2021, §2.1.2) as closed solids in the body frame:
// x along the kernel length L (tip at -x, crown at +x), y along the width W, z along the
// thickness T. Each solid's bounding box is exactly L x W x T, centred on the origin. The
// definitions, with a sketch of each and the reasons, are in docs/shapes.md.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "repose/shapes/solid.hpp"

namespace repose::shapes {

enum class ShapeClass { horse_tooth, spherical_cone, spheroid, oblate, irregular };

const std::vector<std::string>& shape_class_names();
std::optional<ShapeClass> parse_shape_class(std::string_view name);
std::string to_string(ShapeClass c);

// size = (L, W, T) in metres, all > 0. Throws std::invalid_argument otherwise.
std::unique_ptr<Solid> make_kernel_solid(ShapeClass c, const Vec3& size);

}  // namespace repose::shapes
