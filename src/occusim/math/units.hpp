// Constants and unit factors used across occusim (SI inside, docs/architecture.md): one definition each, so
// that no file keeps its own copy under its own name.
#pragma once
#include <numbers>

namespace occusim::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;  // multiply degrees by it to get radians
inline constexpr double kDegPerRad = 180.0 / kPi;  // multiply radians by it to get degrees
inline constexpr double kStandardGravity = 9.80665;  // [m/s^2], the unit "g" (CGPM 1901; ISO 80000-3)

}  // namespace occusim::units
