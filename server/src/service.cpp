#include "service.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lemmm::server {

ComputeResult compute(const Model& model, WorkerPool& pool, const Request& req) {
  ComputeResult res;
  res.prepared = prepareTrial(model, req.trial);
  const std::size_t n = res.prepared.frames.size();
  Stage last = Stage::Geometry;
  for (Quantity q : req.outputs) last = std::max(last, quantityStage(q));
  if (req.endpoint == Endpoint::Forces) last = Stage::Forces;            // frames carry the optimization
  else if (req.endpoint == Endpoint::MuscleState) last = std::max(last, Stage::MuscleState);  // its warnings
  res.frames.reserve(n);
  for (std::size_t i = 0; i < n; ++i) res.frames.emplace_back(model);
  // Frames are dealt to the chunks in turn (0, k, 2k, ... then 1, k+1, ...) rather than in blocks: costly
  // frames come in runs (the infeasible push-off frames of gait), and interleaving spreads them.
  const std::size_t stride = std::max<std::size_t>(1, std::min(n, pool.threadCount() * 4));
  std::vector<std::size_t> order;
  order.reserve(n);
  for (std::size_t s0 = 0; s0 < stride; ++s0)
    for (std::size_t i = s0; i < n; i += stride) order.push_back(i);
  pool.parallelFor(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      const std::size_t i = order[k];
      computeFrame(model, res.prepared.frames[i], last, frameTorques(req.trial, i), req.options, res.frames[i]);
    }
  });
  // Safety net: the input limits keep every result finite; should one not be, fail loudly (500) rather
  // than return nulls.
  for (std::size_t i = 0; i < n; ++i) {
    const FrameOutput& f = res.frames[i];
    bool ok = std::isfinite(f.geometry.kin.theta5_rad);
    for (std::size_t k = 0; k < model.muscles.size() && ok; ++k) {
      const auto& g = f.geometry.muscles[k];
      ok = std::isfinite(g.mt_length_m) && std::isfinite(g.mt_shortening_velocity_m_s);
      for (double a : g.moment_arm_m) ok = ok && std::isfinite(a);
      if (last >= Stage::MuscleState) {
        const auto& s = f.states[k];
        ok = ok && std::isfinite(s.fiber_length_m) && std::isfinite(s.fiber_shortening_velocity_m_s) &&
             std::isfinite(s.dynamic_force_N) && std::isfinite(s.tendon_strain);
      }
      if (last == Stage::Forces) ok = ok && std::isfinite(f.forces.force_N[k]);
    }
    if (last == Stage::Forces) {
      ok = ok && std::isfinite(f.forces.objective) && std::isfinite(f.forces.max_activation);
      for (int r = 0; r < f.problem.rows; ++r)
        ok = ok && std::isfinite(f.forces.residual_Nm[static_cast<std::size_t>(r)]) &&
             std::isfinite(f.forces.reserve_torque_Nm[static_cast<std::size_t>(r)]);
    }
    for (double q : res.prepared.frames[i].qdot_rad_s) ok = ok && std::isfinite(q);
    if (!ok) throw std::runtime_error("non-finite result at frame " + std::to_string(i) + "; please report the trial");
  }
  return res;
}

}  // namespace lemmm::server
