#pragma once
// Degrees at the boundaries only (DESIGN section 9: SI inside the core, degrees where a file or a request
// gives them). One definition of each conversion, in the order of operations every caller relied on, so
// that results stay bit for bit what they were.
#include <numbers>

namespace lemmm {

// Radians per degree: a series given in degrees is multiplied by it (request bodies, OpenSim files).
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// deg * pi / 180, rounded in that order (the model file's pennation angles).
constexpr double degToRad(double deg) noexcept { return deg * std::numbers::pi / 180.0; }
// rad * 180 / pi (messages quoting a value the request gave in degrees).
constexpr double radToDeg(double rad) noexcept { return rad * 180.0 / std::numbers::pi; }

}  // namespace lemmm
