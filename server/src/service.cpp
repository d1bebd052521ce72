#include "service.hpp"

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
  pool.parallelFor(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
      computeFrame(model, res.prepared.frames[i], last, frameTorques(req.trial, i), req.options, res.frames[i]);
  });
  return res;
}

}  // namespace lemmm::server
