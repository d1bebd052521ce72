#pragma once
// Problem details (RFC 9457): the one table from problem kind to HTTP status, type URI, title and cause,
// and the one table of the codes of errors[] items. Every refusal of the server names its kind and every
// item its code; statuses, types, titles and the catalogue in api/openapi.yaml and docs/api.md all come
// from these tables (tests/unit/service/problems_test.cpp renders them and checks both documents).
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lemmm::service {

enum class ProblemKind : std::uint8_t {
  BadRequest,            // 400: the HTTP request itself (framing, headers, unreadable body)
  MalformedJson,         // 400
  JsonTooDeep,           // 400
  Unauthorized,          // 401
  OriginNotAllowed,      // 403
  NotFound,              // 404
  MethodNotAllowed,      // 405
  NotAcceptable,         // 406: no response format the Accept header allows
  RequestTimeout,        // 408
  LengthRequired,        // 411
  PayloadTooLarge,       // 413: the body's bytes
  TooManyFrames,         // 413
  TooManyValues,         // 413
  TooManyParts,          // 413: a multipart request of more parts than allowed
  UriTooLong,            // 414
  UnsupportedMediaType,  // 415
  InvalidTrial,          // 422
  InternalError,         // 500
  ServerBusy,            // 503: queue full or body budget exhausted
  TimeLimitExceeded,     // 503: the request's time limit passed while computing
};

struct ProblemKindInfo {
  ProblemKind kind;
  int status;
  std::string_view slug;  // the last part of the type URI
  std::string_view title;
  std::string_view when;  // what causes it (the catalogue's text)
};
[[nodiscard]] std::span<const ProblemKindInfo> problemKinds() noexcept;
[[nodiscard]] const ProblemKindInfo& problemKindInfo(ProblemKind kind) noexcept;
// The kind's `type`: kProblemTypeBase + slug.
inline constexpr std::string_view kProblemTypeBase = "tag:lemmm.invalid,2026:problem:";
[[nodiscard]] std::string problemType(ProblemKind kind);

// The code of an errors[] item: what is wrong at its pointer, for programs (the message is for people).
enum class ItemCode : std::uint8_t {
  Missing,           // a required member, part or value is absent
  Empty,             // an array or object that must not be empty is
  UnknownKey,        // a member this object does not take
  WrongType,         // a value of the wrong JSON type
  NotANumber,        // a series value that is not a number
  Overflow,          // a number beyond the range of double precision (1e400)
  LengthMismatch,    // a series whose length differs from time's
  NotIncreasing,     // times (or events) that do not strictly increase
  OutOfRange,        // a number outside its allowed range (the model's coordinate ranges, the plausibility limits, ...)
  InvalidValue,      // a value not among those allowed ("deg" or "rad", a quantity name, ...)
  DuplicateKey,      // a key repeated in one object
  NotComputed,       // an output the endpoint does not compute
  Conflict,          // values that cannot go together (mixed side naming, a speed without its coordinate, ...)
  SolverNotAllowed,  // a solver this server refuses (--solvers)
  UnknownPart,       // a multipart part the endpoint does not take
  DuplicatePart,     // a part given twice
  FileFormat,        // a malformed file part (part, line and column say where)
  Syntax,            // malformed JSON (400)
  TooDeep,           // nesting beyond 32 levels (400)
  TooManyValues,     // more JSON values than the frame limit allows (413)
  TooManyFrames,     // more frames than --max-frames (413)
};
struct ItemCodeInfo {
  ItemCode code;
  std::string_view name;
  std::string_view meaning;
};
[[nodiscard]] std::span<const ItemCodeInfo> itemCodes() noexcept;
[[nodiscard]] std::string_view itemCodeName(ItemCode code) noexcept;

// The Content-Encodings a request body may have (anything else is a 415).
inline constexpr std::string_view kRequestContentEncodings[] = {"identity", "gzip", "deflate", "br"};

struct ProblemItem {
  ProblemItem(ItemCode code_, std::string pointer_, std::string message_, std::string part_ = {}, std::size_t line_ = 0, std::size_t column_ = 0)
      : code(code_), pointer(std::move(pointer_)), message(std::move(message_)), part(std::move(part_)), line(line_), column(column_) {}
  ItemCode code;
  std::string pointer;  // JSON pointer into the request body (for a file part, "/<part>")
  std::string message;
  // For a problem in a file part of a multipart request: the part, and the 1-based line and column (0: none).
  std::string part;
  std::size_t line = 0, column = 0;
};

struct Problem {
  int status = 422;  // from the table (problemKindInfo), or for an HTTP error the server's own status
  std::string type;  // problemType(kind), or about:blank for a status outside the table
  std::string title;
  std::string detail;
  std::vector<ProblemItem> errors;
  ProblemKind kind = ProblemKind::InvalidTrial;
  std::string instance;  // the request id (set when the problem is sent)
};

// A problem of `kind`, with its table status, type and title.
[[nodiscard]] Problem makeProblem(ProblemKind kind, std::string detail, std::vector<ProblemItem> errors = {});
// The problem of an HTTP status that cpp-httplib produced before any handler ran (400, 404, 413, 414...).
[[nodiscard]] Problem problemForStatus(int status, std::string detail);

// Collects every problem of a request before answering (the first kMaxReported are listed, all are
// counted), so that a user fixes them all in one round.
class ProblemList {
 public:
  static constexpr std::size_t kMaxReported = 50;
  void add(ItemCode code, std::string pointer, std::string message);
  void add(ProblemItem item);
  [[nodiscard]] bool any() const noexcept { return count_ > 0; }
  [[nodiscard]] std::size_t count() const noexcept { return count_; }
  [[nodiscard]] const std::vector<ProblemItem>& items() const noexcept { return items_; }  // the first kMaxReported
  // Throws RequestError: 422, "The trial is not valid", with the items; `what` ends the detail ("in the
  // request body").
  [[noreturn]] void raise(std::string_view what = "in the request body") const;

 private:
  std::vector<ProblemItem> items_;
  std::size_t count_ = 0;
};

class RequestError : public std::runtime_error {
 public:
  explicit RequestError(Problem p) : std::runtime_error(p.title), problem_(std::move(p)) {}
  [[nodiscard]] const Problem& problem() const noexcept { return problem_; }

 private:
  Problem problem_;
};

}  // namespace lemmm::service
