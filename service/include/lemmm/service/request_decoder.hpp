#pragma once
// Request decoding and validation (DESIGN section 6). A JSON body or a request of parts becomes a Request
// (native types, radians) or a RequestError listing every problem at once, each with its JSON pointer (and
// for a file, its part, line and column). Only the decoder's own files (request_json.hpp) see nlohmann-json.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/service/api.hpp"

namespace lemmm::service {

// Parses and validates a trial body for `endpoint`. Throws RequestError: 400 (malformed JSON, nesting
// deeper than 32), 413 (more frames or values than `limits` allow), 422 (an invalid trial, one entry per
// offending field).
Request decodeRequest(const Model& model, Endpoint endpoint, std::string_view body, const RequestLimits& limits = {});

// POST /model: {"subject": {...}, "side": "r" | "l"} (side default "r"). Throws RequestError.
struct ModelQuery {
  Subject subject;
  Side side = Side::Right;
};
ModelQuery decodeModelQuery(std::string_view body);

// One part of a multipart/form-data request (or a file given to the command line).
struct RequestPart {
  std::string name;      // kinematics, kinetics, options, thesis or subject
  std::string filename;  // as sent (for messages)
  std::string content;
};
inline constexpr std::size_t kMaxRequestParts = 8;

// The same for a request of parts (request_multipart.cpp): `kinematics` (an OpenSim IK .mot, or any
// Storage file of coordinates) and `kinetics` (an ID .sto of <coordinate>_moment columns; required by
// /forces), or `thesis` (the thesis' Appendix H input file) instead of both; optional `options` (a JSON
// object with the body's keys options, outputs, events and subject) and `subject` (an OpenSim ScaleSet
// file). A malformed file is a 422 whose item names the part, the line and the column.
Request decodeParts(const Model& model, Endpoint endpoint, const std::vector<RequestPart>& parts, const RequestLimits& limits = {});

// The options and subject parts alone, parsed and checked once, before any trial (the command line's flags
// for a whole batch): every problem that does not depend on a trial is a RequestError here. Events are
// checked as if both legs were present; each trial checks them against its own legs.
class DecodedOptions {
 public:
  DecodedOptions();
  ~DecodedOptions();
  DecodedOptions(DecodedOptions&&) noexcept;
  DecodedOptions& operator=(DecodedOptions&&) noexcept;
  struct Impl;  // request_multipart.cpp

 private:
  friend DecodedOptions decodeOptions(Endpoint, const std::vector<RequestPart>&, const RequestLimits&);
  friend Request decodeParts(const Model&, Endpoint, const std::vector<RequestPart>&, const RequestLimits&, const DecodedOptions*);
  std::unique_ptr<const Impl> impl_;
};
DecodedOptions decodeOptions(Endpoint endpoint, const std::vector<RequestPart>& parts, const RequestLimits& limits = {});
// decodeParts with options decoded once: `parts` holds only the trial's (kinematics, kinetics or thesis);
// null `options`: the parts' own.
Request decodeParts(const Model& model, Endpoint endpoint, const std::vector<RequestPart>& parts, const RequestLimits& limits,
                    const DecodedOptions* options);

}  // namespace lemmm::service
