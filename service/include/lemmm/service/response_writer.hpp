#pragma once
// The documents the server writes (DESIGN section 6): a compute request's response, streamed; problem
// details; the model's description; the health answer.
#include <string>
#include <string_view>

#include "lemmm/service/api.hpp"
#include "lemmm/service/json_writer.hpp"
#include "lemmm/service/provenance.hpp"

namespace lemmm::service {

// Streams the response of a computed request into `sink` (pieces of at most ~64 KiB), with its `meta`
// block when `provenance` is given (the server always gives it). Throws ResponseAborted if the sink
// refuses a piece.
void writeResponse(const Model& model, const Request& request, const ComputeResult& result, const ResponseSink& sink,
                   const Provenance* provenance = nullptr);
// The response's size in bytes, estimated before writing it: about 20 bytes a number, for each frame's
// series and its ~30 numbers of status, residuals and the like (a reservation, and the server's choice to
// stream).
std::size_t estimateResponseBytes(const ComputeResult& result) noexcept;
// The same response as one string (small responses and tests).
std::string encodeResponse(const Model& model, const Request& request, const ComputeResult& result, const Provenance* provenance = nullptr);
std::string encodeProblem(const Problem& problem);
// `subject` (with `side`): the description of a subject's model, with the factors used.
std::string encodeModel(const Model& model, const Subject* subject = nullptr, Side side = Side::Right);
std::string encodeHealth(const Model& model, std::size_t threads, std::string_view status = "ok");
// GET /readyz: "ready", "draining" (after SIGTERM) or "busy" (more chunks waiting than the threshold).
std::string encodeReadiness(std::string_view status, std::size_t queue_depth, std::size_t queue_threshold);

}  // namespace lemmm::service
