#pragma once
// The warnings of a response (docs/api.md, "Warnings"): derived speeds, per-muscle state flags, frames
// that are infeasible, unsolved or need reserves, and ignored options. Their texts quote the model's own
// numbers, never a copy of them.
#include <string>
#include <vector>

#include "lemmm/service/api.hpp"

namespace lemmm::service {

struct Warning {
  std::string code, message;
  std::string muscle;               // the muscle's id (suffixed in two-leg responses), for per-muscle warnings
  std::vector<std::size_t> frames;  // the frames concerned (0-based)
  bool has_frames = false;
  std::string side;  // "r" or "l" for per-frame warnings of a suffixed (two-leg) request
};

// In the order the response lists them.
std::vector<Warning> collectWarnings(const Model& model, const Request& request, const ComputeResult& result);

}  // namespace lemmm::service
