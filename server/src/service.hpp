#pragma once
// Runs a decoded request's frames through the core pipeline on the shared worker pool.
#include "api.hpp"
#include "worker_pool.hpp"

namespace lemmm::server {

// Results are identical whatever the number of threads: each frame is computed independently by the
// same code, and nothing is accumulated across frames. Throws QueueFull when the pool is saturated.
ComputeResult compute(const Model& model, WorkerPool& pool, const Request& request);

}  // namespace lemmm::server
