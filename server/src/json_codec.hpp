#pragma once
// The only part of the server that speaks JSON: request decoding and validation (DESIGN section 6),
// response, model and problem encoding.
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "api.hpp"

namespace lemmm::server {

// Parses and validates a trial body for `endpoint`. Throws RequestError (400 malformed JSON, 422 invalid
// trial, with one entry per offending field; 413 when the trial has more frames than limits allow).
Request decodeRequest(const Model& model, Endpoint endpoint, std::string_view body, const RequestLimits& limits = {});

// Receives a response piece by piece (at most ~64 KiB each); returns false to abandon the response (the
// client went away), which makes writeResponse throw ResponseAborted.
using ResponseSink = std::function<bool(std::string_view)>;
class ResponseAborted : public std::runtime_error {
 public:
  ResponseAborted() : std::runtime_error("the response could not be delivered") {}
};
// Streams the response of a computed request into `sink`.
void writeResponse(const Model& model, const Request& request, const ComputeResult& result, const ResponseSink& sink);
// The same response as one string (small responses and tests).
std::string encodeResponse(const Model& model, const Request& request, const ComputeResult& result);
std::string encodeProblem(const Problem& problem);
std::string encodeModel(const Model& model);
std::string encodeHealth(const Model& model, std::size_t threads, std::string_view status = "ok");

}  // namespace lemmm::server
