// A count computed in floating point from user numbers (a window / dt, a rate x a duration) as an
// index: converting a double beyond the integer's range, or NaN, is undefined behaviour, so every
// such conversion goes through here (issue 18, item 8).
#pragma once
#include <cmath>
#include <cstddef>

namespace occusim::math {

// x clamped to [0, cap] and truncated; NaN gives 0. For counts whose meaning saturates at cap
// (a HIC window longer than the record, a filter pad longer than the signal).
inline std::size_t clamped_count(double x, std::size_t cap) {
  if (!(x > 0.0)) return 0;  // also NaN
  if (!(x < static_cast<double>(cap))) return cap;
  return static_cast<std::size_t>(x);
}

}  // namespace occusim::math
