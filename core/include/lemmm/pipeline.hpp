#pragma once
// The three stages of a frame (DESIGN section 1): geometry -> muscle state -> forces. Frames are
// independent once their speeds are known; callers run frames in parallel with one Data per thread.
#include "lemmm/data.hpp"
#include "lemmm/trial.hpp"

namespace lemmm {

enum class Stage : std::uint8_t { Geometry = 0, MuscleState = 1, Forces = 2 };

// Stage 3 of a frame: builds the frame's problem (data.problem) from its geometry and muscle states and
// solves it (data.forces).
void computeForces(const Model& model, Data& data, const FrameTorques& torques, const ForceOptions& options);

// Runs the stages of frame f up to and including `last`.
void computeFrame(const Model& model, Data& data, const FrameCoordinates& f, Stage last, const FrameTorques& torques, const ForceOptions& options);

}  // namespace lemmm
