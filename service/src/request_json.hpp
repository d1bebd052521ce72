#pragma once
// Private to the request decoder, the only files of the service that include nlohmann-json:
//   json_document.cpp    the body's one parse under limits (depth, values, duplicate keys, numbers beyond
//                        double range), refusals pointing at the offending place;
//   request_decoder.cpp  the trial (time, coordinates, speeds, torques) into a Request;
//   request_options.cpp  outputs, options, events and subject;
//   request_multipart.cpp a request of parts (files), and the options alone (decodeOptions).
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/service/api.hpp"
#include "lemmm/service/trial_checks.hpp"

namespace lemmm::service::decoding {

using nlohmann::json;
inline constexpr std::size_t kMaxReportedErrors = ProblemList::kMaxReported;

std::string escapePointerToken(std::string_view s);
// parent + "/" + the escaped key: the pointer of an object's member.
std::string childPointer(std::string_view parent, std::string_view key);
std::string typeName(const json& v);
// "hip_flexion, hip_adduction, ..." for the first ncoords coordinates.
std::string keyList(int ncoords);
[[noreturn]] void refuse(ProblemKind kind, ItemCode code, std::string detail, std::string pointer, std::string message);

using Errors = ProblemList;

// The body as a JSON document, or a RequestError (400, 413, 422) naming where it fails (json_document.cpp).
json parseDocument(std::string_view body, const RequestLimits& limits);

// request_options.cpp: /outputs (defaults by endpoint) and /options into r, /events into the draft's sides.
void decodeOutputs(const json& doc, Request& r, Errors& err);
void decodeOptions(const json& options, Request& r, Errors& err);
// The keys a JSON body and an options part share, in this order (the order of their problems): outputs
// (defaults by endpoint when `doc` is not an object), options, events (into the draft's sides), subject.
void decodeRequestKeys(const json& doc, Request& r, TrialDraft& draft, Errors& err);
// The draft's present sides (right first) into r.sides, with their events, and whether names were suffixed.
void moveSides(TrialDraft& draft, Request& r);
// A /forces request for a solver that `limits` refuse: a problem at /options/solver.
void checkSolverAllowed(const Request& r, const RequestLimits& limits, Errors& err);
void decodeEvents(const json& events, TrialDraft& draft, Errors& err);
// /subject (a JSON object: scale_set, scale_factors or height_m, with mass_kg and strength) into r.subject,
// and the text of a subject part (an OpenSim ScaleSet file, or that JSON object) at `pointer`.
void decodeSubject(const json& subject, Request& r, Errors& err);
void decodeSubjectText(std::string_view text, const std::string& pointer, Request& r, Errors& err);

}  // namespace lemmm::service::decoding
