#include "lemmm/service/problems.hpp"

#include <array>
#include <initializer_list>

namespace lemmm::service {
namespace {

constexpr std::array<ProblemKindInfo, 20> kProblemKinds = {{
    // The request itself (framing, headers, JSON syntax):
    {ProblemKind::BadRequest, 400, "bad-request", "Bad request",
     "the request is not valid HTTP/1.1 (an unknown method token, a malformed request line or header, a header line over "
     "8192 bytes), its framing is ambiguous (two Content-Length headers, Content-Length with Transfer-Encoding, a "
     "Transfer-Encoding other than chunked, a NUL byte in a header: the connection is closed), or its body cannot be read "
     "(broken chunked or multipart framing, a Content-Encoding the body does not have)"},
    {ProblemKind::MalformedJson, 400, "malformed-json", "Malformed JSON",
     "the body (or the options part) is not JSON: one error (code syntax) where parsing broke"},
    {ProblemKind::JsonTooDeep, 400, "json-too-deep", "JSON nested too deeply",
     "arrays and objects nest more than 32 levels deep: one error (code too_deep) where level 33 opens"},
    // Who may ask, and for what:
    {ProblemKind::Unauthorized, 401, "unauthorized", "Unauthorized",
     "the server has a token and the request has no Authorization: Bearer header, or another token (every route but the "
     "probes and the web app's files)"},
    {ProblemKind::OriginNotAllowed, 403, "origin-not-allowed", "Origin not allowed",
     "a CORS preflight from an origin that --cors-origins does not allow"},
    {ProblemKind::NotFound, 404, "not-found", "Not found", "no resource at the path"},
    {ProblemKind::MethodNotAllowed, 405, "method-not-allowed", "Method not allowed",
     "a known path with a method it does not take (Allow lists the ones it does)"},
    {ProblemKind::NotAcceptable, 406, "not-acceptable", "Not acceptable",
     "the Accept header of a compute request allows none of application/json, text/csv and text/x-opensim-storage"},
    // How the body arrives, and how big it is:
    {ProblemKind::RequestTimeout, 408, "request-timeout", "Request timeout",
     "the body did not arrive within --request-timeout-s, or stalled longer than --read-timeout-s between two reads; the "
     "connection is closed"},
    {ProblemKind::LengthRequired, 411, "length-required", "Length required",
     "a POST, PUT or PATCH with neither Content-Length nor Transfer-Encoding, on any path"},
    {ProblemKind::PayloadTooLarge, 413, "payload-too-large", "Payload too large",
     "the body (its Content-Length, or the bytes of a chunked or compressed body as they arrive) exceeds --max-body-bytes; "
     "the connection is closed after a lingering close, so that a client still sending reads the answer"},
    {ProblemKind::TooManyFrames, 413, "too-many-frames", "Too many frames",
     "the trial has more frames than --max-frames: one error (code too_many_frames) at /time or the file part"},
    {ProblemKind::TooManyValues, 413, "too-many-values", "Too many values",
     "the body holds more JSON values than a trial of --max-frames frames can (21 per frame, plus 4096): one error (code "
     "too_many_values) at \"\""},
    {ProblemKind::TooManyParts, 413, "too-many-parts", "Too many parts", "a multipart request of more than 8 parts"},
    {ProblemKind::UriTooLong, 414, "uri-too-long", "URI too long", "the request line is longer than 8192 bytes"},
    {ProblemKind::UnsupportedMediaType, 415, "unsupported-media-type", "Unsupported media type",
     "the body's Content-Type is not application/json (or, on a compute path, multipart/form-data with a boundary), or "
     "its Content-Encoding is not one of identity, gzip, deflate and br"},
    // What it says:
    {ProblemKind::InvalidTrial, 422, "invalid-trial", "The trial is not valid",
     "well-formed JSON (or files) that is not a valid request for the endpoint: errors lists every problem (at most 50; "
     "detail gives the total), each with its pointer and code"},
    // The server's side:
    {ProblemKind::InternalError, 500, "internal-error", "Internal server error", "an unexpected internal error"},
    {ProblemKind::ServerBusy, 503, "server-busy", "Server busy",
     "the worker queue (or the Ipopt lane's) is full, or the bodies being received exceed --max-inflight-body-bytes "
     "(Retry-After: 1)"},
    {ProblemKind::TimeLimitExceeded, 503, "time-limit-exceeded", "Request time limit exceeded",
     "computing did not finish within --request-timeout-s (Retry-After: 5); nothing is returned"},
}};

constexpr std::array<ItemCodeInfo, 21> kItemCodes = {{
    {ItemCode::Missing, "missing", "a required member, part or value is absent (time, torques for /forces, a speed of a single frame)"},
    {ItemCode::Empty, "empty", "an array or object that must not be empty is (time, torques)"},
    {ItemCode::UnknownKey, "unknown_key", "a member that this object does not take (a misspelt coordinate, an unknown option)"},
    {ItemCode::WrongType, "wrong_type", "a value of the wrong JSON type (an object for an array, a string for an object, ...)"},
    {ItemCode::NotANumber, "not_a_number", "a series value that is not a number (a string, null, a boolean, an array)"},
    {ItemCode::Overflow, "overflow", "a number beyond the range of double precision, such as 1e400"},
    {ItemCode::LengthMismatch, "length_mismatch", "a series whose length differs from time's"},
    {ItemCode::NotIncreasing, "not_increasing", "times, heel strikes or toe-offs that do not strictly increase"},
    {ItemCode::OutOfRange, "out_of_range",
     "a number outside its allowed range: a coordinate outside the model's range, a speed, torque or time beyond the "
     "plausibility limits, a time step below 1e-6 s, an option or scale factor outside its bounds"},
    {ItemCode::InvalidValue, "invalid_value",
     "a value that is not one of those allowed (units.angle, foot_angles, a quantity name, a query parameter)"},
    {ItemCode::DuplicateKey, "duplicate_key", "a key repeated in one object (which value was meant is ambiguous)"},
    {ItemCode::NotComputed, "not_computed", "an output that the endpoint does not compute (fiber_length from /geometry)"},
    {ItemCode::Conflict, "conflict",
     "values that cannot go together: suffixed and unsuffixed names, a speed without its coordinate, events of a leg the "
     "request does not have, an exponent with minmax, the thesis' file with OpenSim files"},
    {ItemCode::SolverNotAllowed, "solver_not_allowed", "a solver that this server refuses (--solvers)"},
    {ItemCode::UnknownPart, "unknown_part", "a multipart part that the endpoints do not take"},
    {ItemCode::DuplicatePart, "duplicate_part", "a multipart part given twice"},
    {ItemCode::FileFormat, "file_format", "a file part that does not read (part, line and column say where)"},
    {ItemCode::Syntax, "syntax", "where the JSON text breaks (400 Malformed JSON)"},
    {ItemCode::TooDeep, "too_deep", "where nesting passes 32 levels (400 JSON nested too deeply)"},
    {ItemCode::TooManyValues, "too_many_values", "the body holds more JSON values than the frame limit allows (413)"},
    {ItemCode::TooManyFrames, "too_many_frames", "the trial has more frames than --max-frames (413)"},
}};

}  // namespace

std::span<const ProblemKindInfo> problemKinds() noexcept { return kProblemKinds; }
std::span<const ItemCodeInfo> itemCodes() noexcept { return kItemCodes; }

const ProblemKindInfo& problemKindInfo(ProblemKind kind) noexcept {
  for (const ProblemKindInfo& k : kProblemKinds)
    if (k.kind == kind) return k;
  return kProblemKinds[static_cast<std::size_t>(ProblemKind::InternalError)];
}

std::string problemType(ProblemKind kind) {
  std::string t(kProblemTypeBase);
  return t.append(problemKindInfo(kind).slug);
}

std::string_view itemCodeName(ItemCode code) noexcept {
  for (const ItemCodeInfo& c : kItemCodes)
    if (c.code == code) return c.name;
  return "invalid_value";
}

Problem makeProblem(ProblemKind kind, std::string detail, std::vector<ProblemItem> errors) {
  const ProblemKindInfo& k = problemKindInfo(kind);
  return Problem{k.status, problemType(kind), std::string(k.title), std::move(detail), std::move(errors), kind, {}};
}

Problem problemForStatus(int status, std::string detail) {
  // The statuses cpp-httplib answers by itself, each with its general kind.
  for (ProblemKind kind :
       {ProblemKind::BadRequest, ProblemKind::NotFound, ProblemKind::MethodNotAllowed, ProblemKind::PayloadTooLarge, ProblemKind::UriTooLong})
    if (problemKindInfo(kind).status == status) return makeProblem(kind, std::move(detail));
  Problem p = makeProblem(ProblemKind::BadRequest, std::move(detail));
  p.status = status;
  p.type = "about:blank";  // a status outside the table: the status says it all
  p.title = "HTTP error " + std::to_string(status);
  return p;
}

void ProblemList::add(ItemCode code, std::string pointer, std::string message) { add(ProblemItem{code, std::move(pointer), std::move(message)}); }

void ProblemList::add(ProblemItem item) {
  ++count_;
  if (items_.size() < kMaxReported) items_.push_back(std::move(item));
}

void ProblemList::raise(std::string_view what) const {
  throw RequestError(makeProblem(ProblemKind::InvalidTrial,
                                 std::to_string(count_) + (count_ == 1 ? " problem " : " problems ") + std::string(what) +
                                     (count_ > items_.size() ? " (the first " + std::to_string(items_.size()) + " are listed)" : "") +
                                     "; see errors[].pointer.",
                                 items_));
}

}  // namespace lemmm::service
