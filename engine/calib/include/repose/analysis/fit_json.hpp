// The JSON form of a fitted surface and its ANOVA (what `repose fit` writes and `repose solve`
// reads). Quantities that do not exist for a design (pure error without replicates, F without
// an error term) are written as null, never as a placeholder number.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "repose/analysis/anova.hpp"
#include "repose/analysis/quadratic_surface.hpp"

namespace repose::analysis {

inline constexpr const char* kFitSchema = "repose.fit/1";

nlohmann::json to_json(const QuadraticFit& fit);
nlohmann::json to_json(const TwoWayAnova& anova);

// Reads "surface.coefficients" (6 numbers) and, when present, "surface.covariance" (6x6) from a
// fit document. Throws InputError naming `file` and the offending field.
QuadraticSurface surface_from_fit_json(const nlohmann::json& doc, const std::string& file);

}  // namespace repose::analysis
