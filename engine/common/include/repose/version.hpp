// What engine this is. The binary carries the hash of the sources it was built from; the git
// commit is asked of the source checkout when a run starts (embedding it would make every commit
// a new binary, and the workflow would re-run every simulation for a change to the docs).
#pragma once
#include <string>

namespace repose {
inline const char* engine_version() {
  return REPOSE_VERSION;
}
const char* engine_source_hash();  // generated at build time (cmake/source_identity.cmake)
// The same for what a measurement depends on: the sources less the analysis-only ones, and the
// toolchain. The workflow's measure jobs track this one (cmake/source_identity.cmake).
const char* engine_measurement_hash();
// The same for what a run's result depends on: the measurement's set less the measurement-only
// sources. The workflow's simulation jobs track this one.
const char* engine_simulation_hash();
// "git rev-parse HEAD" of the source checkout (with "-dirty" if engine sources are modified),
// or "unknown" where there is no checkout.
const std::string& git_commit();
}  // namespace repose
