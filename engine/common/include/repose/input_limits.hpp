// The largest values the input files may ask for. Integers beyond them are refused with the
// field named instead of being wrapped into another (small or negative) number.
#pragma once

namespace repose {

inline constexpr long kMaxClumpCount = 10'000'000;     // clumps one insertion or fill may create
inline constexpr long kMaxInsertionAttempts = 1'000'000;  // tries to place one clump
inline constexpr long kMaxThreads = 256;

}  // namespace repose
