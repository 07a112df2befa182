#pragma once
// Degrees and radians, the one definition of each factor. Flight code and
// its files are in SI (radians); degrees appear only at the edges (flight
// and scenario tables, CSV columns, plots). SPEC §2.

#include <numbers>

namespace syncarm::core {

/// Radians per degree, pi/180: degrees x kRadPerDeg = radians.
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
/// Degrees per radian, 180/pi: radians x kDegPerRad = degrees.
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace syncarm::core
