#pragma once
// A trial as native types (the server decodes and validates the HTTP body into this), and its conversion
// into per-frame joint coordinates and rates: film-angle conversion (Eqs. 4.1-4.3 with the exact rate,
// DESIGN section 2) and speeds derived from the coordinates when the trial gives none.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/errors.hpp"
#include "lemmm/kinematics.hpp"

namespace lemmm {

enum class FootAngles : std::uint8_t { Joint, Film };

// The leg a trial belongs to. Both legs use one right-leg model (DESIGN section 6a): in OpenSim's gait2392
// conventions, which the thesis shares, a positive coordinate or torque means the same anatomical motion
// on either side, so a left leg's results are the right-leg model's results for the left leg's numbers.
enum class Side : std::uint8_t { Right, Left };
inline constexpr std::array<Side, 2> kSides = {Side::Right, Side::Left};
constexpr std::string_view sideKey(Side s) noexcept { return s == Side::Right ? "r" : "l"; }
constexpr std::string_view sideSuffix(Side s) noexcept { return s == Side::Right ? "_r" : "_l"; }
constexpr std::size_t index(Side s) noexcept { return static_cast<std::size_t>(s); }

// A key split from its OpenSim side suffix, once: "hip_flexion_l" -> {"hip_flexion", Left};
// "hip_flexion" -> {"hip_flexion", none}.
struct SideSplit {
  std::string_view name;
  std::optional<Side> side;  // none: unsuffixed
};
constexpr SideSplit splitSideSuffix(std::string_view key) noexcept {
  for (Side s : kSides)
    if (key.size() > 2 && key.ends_with(sideSuffix(s))) return {key.substr(0, key.size() - 2), s};
  return {key, std::nullopt};
}
// `id` with the side's suffix when `suffixed` (the ids of a two-leg request): glut_med1_l.
inline std::string sideKeyed(std::string_view id, Side side, bool suffixed) {
  std::string k(id);
  if (suffixed) k.append(sideSuffix(side));
  return k;
}

// Constrained coordinates of the static optimization: the first six (the MTP carries no torque; Section 4.3).
inline constexpr int kNumTorqueCoords = 6;

struct Trial {
  std::vector<double> time_s;
  FootAngles foot_angles = FootAngles::Joint;
  // Radians (rad/s for speeds). An empty series means "not given": coordinates are then zero, speeds are
  // derived, torques are unconstrained. Given series have time_s.size() values.
  std::array<std::vector<double>, kNumCoords> coordinates_rad;
  std::array<std::vector<double>, kNumCoords> speeds_rad_s;
  std::array<std::vector<double>, kNumTorqueCoords> torques_Nm;
  [[nodiscard]] std::size_t frameCount() const noexcept { return time_s.size(); }
};

// The torques of one frame: which constrained coordinates the trial gives, and their values (N m).
struct FrameTorques {
  std::array<bool, kNumTorqueCoords> given{};
  std::array<double, kNumTorqueCoords> torque_Nm{};
};
// The torques of frame i of a trial.
FrameTorques frameTorques(const Trial& trial, std::size_t i) noexcept;

struct PreparedTrial {
  std::vector<FrameCoordinates> frames;          // joint convention
  std::array<bool, kNumCoords> speed_derived{};  // true where the speed came from the coordinates
  [[nodiscard]] bool anySpeedDerived() const noexcept {
    for (bool b : speed_derived)
      if (b) return true;
    return false;
  }
};

// How derived speeds are computed (stated in responses).
inline constexpr const char* kDerivedSpeedMethod =
    "natural cubic spline through each coordinate series over time, differentiated analytically at the samples; "
    "film angles are differentiated as film angles and converted with d/dt atan(k tan a) = k sec^2 a / (1 + k^2 tan^2 a) * da/dt";

// Preconditions (the server's validator enforces them): time strictly increasing, every given series of
// matching length, at least two frames if some speed must be derived. Throws TrialError (a
// std::invalid_argument) with the pointer of the offending series otherwise.
PreparedTrial prepareTrial(const Model& model, const Trial& trial);

// Joint-convention value of coordinate c for a value given in the trial's convention.
double toJointAngle(const Model& model, FootAngles conv, int coord, double value_rad) noexcept;

}  // namespace lemmm
