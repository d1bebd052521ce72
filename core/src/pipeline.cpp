#include "lemmm/pipeline.hpp"

namespace lemmm {

void computeFrame(const Model& model, const FrameCoordinates& f, Stage last, const FrameTorques& torques,
                  const ForceOptions& options, FrameOutput& out) {
  computeGeometry(model, f, out.geometry);
  if (last == Stage::Geometry) return;
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const MuscleGeometry& g = out.geometry.muscles[i];
    computeMuscleState(model, model.muscles[i].params, g.mt_length_m, g.mt_shortening_velocity_m_s, out.states[i]);
  }
  if (last == Stage::MuscleState) return;
  buildForceProblem(model, out.geometry, out.states, torques.given, torques.torque_Nm, options.criterion, out.problem);
  solveForces(out.problem, options, out.forces);
}

FrameTorques frameTorques(const Trial& trial, std::size_t i) noexcept {
  FrameTorques t;
  for (std::size_t q = 0; q < kNumTorqueCoords; ++q) {
    t.given[q] = !trial.torques_Nm[q].empty();
    t.torque_Nm[q] = t.given[q] ? trial.torques_Nm[q][i] : 0.0;
  }
  return t;
}

}  // namespace lemmm
