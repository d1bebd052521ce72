#pragma once
// The only part of the server that speaks JSON: request decoding and validation (DESIGN section 6),
// response, model and problem encoding.
#include <string>
#include <string_view>

#include "api.hpp"

namespace lemmm::server {

// Parses and validates a trial body for `endpoint`. Throws RequestError (400 malformed JSON, 422 invalid
// trial, with one entry per offending field).
Request decodeRequest(const Model& model, Endpoint endpoint, std::string_view body);

std::string encodeResponse(const Model& model, const Request& request, const ComputeResult& result);
std::string encodeProblem(const Problem& problem);
std::string encodeModel(const Model& model);
std::string encodeHealth(const Model& model, std::size_t threads);

}  // namespace lemmm::server
