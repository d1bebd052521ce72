#pragma once
// The three stages for one frame (DESIGN section 1): geometry -> muscle state -> forces. Frames are
// independent once their speeds are known; callers run frames in parallel with one FrameOutput each.
#include <vector>

#include "lemmm/geometry.hpp"
#include "lemmm/muscle_state.hpp"
#include "lemmm/optimization.hpp"

namespace lemmm {

enum class Stage : std::uint8_t { Geometry = 0, MuscleState = 1, Forces = 2 };

struct FrameTorques {
  std::array<bool, kNumTorqueCoords> given{};
  std::array<double, kNumTorqueCoords> torque_Nm{};
};

struct FrameOutput {
  explicit FrameOutput(const Model& m) : geometry(m), states(m.muscles.size()) {}
  GeometryData geometry;
  std::vector<MuscleState> states;
  ForceProblem problem;
  ForceSolution forces;
};

// Runs the stages up to and including `last`.
void computeFrame(const Model& model, const FrameCoordinates& f, Stage last, const FrameTorques& torques,
                  const ForceOptions& options, FrameOutput& out);

// The torques of frame i of a trial.
FrameTorques frameTorques(const Trial& trial, std::size_t i) noexcept;

}  // namespace lemmm
