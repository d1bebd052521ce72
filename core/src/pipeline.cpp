#include "lemmm/pipeline.hpp"

namespace lemmm {

void computeForces(const Model& model, Data& data, const FrameTorques& torques, const ForceOptions& options) {
  LEMMM_DEMAND(data.muscleCount() == model.muscles.size(), "the Data was built for a model with another number of muscles");
  buildForceProblem(model, data, torques, options.criterion, data.problem);
  solveForces(data.problem, options, data.forces);
}

void computeFrame(const Model& model, Data& data, const FrameCoordinates& f, Stage last, const FrameTorques& torques, const ForceOptions& options) {
  computeGeometry(model, data, f);
  if (last == Stage::Geometry) return;
  computeMuscleStates(model, data);
  if (last == Stage::MuscleState) return;
  computeForces(model, data, torques, options);
}

}  // namespace lemmm
