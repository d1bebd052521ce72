#pragma once
// Private to the HTTP layer (the http_*.cpp files, the only ones that include cpp-httplib): what the
// pre-routing handler, the routes and the lifecycle share.
//
//   http_server.cpp     runServer: configures cpp-httplib, installs the two parts below, binds, serves,
//                       and drains on SIGTERM (the lifecycle).
//   http_prerouting.cpp before routing: request id, CORS, framing checks; after the response: the log
//                       line and metrics; cpp-httplib's error and exception handlers.
//   http_routes.cpp     the route table's handlers: the compute endpoints (body -> decodeRequest ->
//                       Engine::compute -> Engine::write), the GET resources, 404/405/OPTIONS.
//   http_common.cpp     what both use: problem answers, body reading under limits, authorization.
//   http_linger.cpp     the lingering close of a connection whose request body was not read to its end.
#include <atomic>
#include <chrono>
#include <string>

#include "http_server.hpp"
#include "lemmm/service/engine.hpp"
#include "lemmm/service/problems.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "metrics.hpp"
// After Eigen (included by engine.hpp): httplib.h brings <resolv.h>, whose `_res` macro breaks Eigen's
// headers when they come later.
#include <httplib.h>

namespace lemmm::server {

using Clock = std::chrono::steady_clock;
inline constexpr const char* kJson = "application/json";
inline constexpr const char* kProblemJson = "application/problem+json";

// httplib keeps the listening socket protected; draining needs it (http_server.cpp).
class HttpServer : public httplib::Server {
 public:
  [[nodiscard]] int listeningSocket() const { return svr_sock_; }
};

struct HttpContext {
  const ServerConfig& cfg;
  Engine& engine;  // the model, the pool, the subjects' models, the provenance
  Metrics& metrics;
  const std::string& openapi_yaml;
  Clock::duration request_timeout;
  bool any_origin;                    // cfg.cors_origins holds "*"
  const std::string& bundled_trial;   // data/trials/winter_gait.json, for GET /trials/winter_gait.json
  std::size_t ready_queue_threshold;  // /readyz: 503 while more frame chunks wait for a worker
};

// What the connection thread knows of the request it is serving: cpp-httplib serves one request at a
// time per connection thread, from the pre-routing handler through the handler to the logger (which runs
// after the response is written).
// The connection a request came on (its addresses and ports): it names the socket, which cpp-httplib keeps.
struct Connection {
  std::string remote_addr, local_addr;
  int remote_port = -1, local_port = -1;
};

struct RequestScope {
  bool active = false;
  Connection connection;           // set before routing
  std::size_t lingered_bytes = 0;  // discarded by the lingering close after the response
  std::string id;
  Clock::time_point start;
  std::size_t body_bytes = 0;
  std::size_t streamed_bytes = 0;
  std::size_t frames = 0;
  bool close = false;  // close the connection after this response (unread request bytes remain)
  std::string note;    // why a 5xx happened, for the log
};
RequestScope& requestScope();  // this thread's

// --------------------------------------------------------------------------------- http_common.cpp
void sendProblem(httplib::Response& res, const Problem& p);
void sendProblem(httplib::Response& res, ProblemKind kind, std::string detail);
// The answer to a method a path does not take: 405 with Allow on a path of the API, 404 elsewhere.
void refuseMethod(const httplib::Request& req, httplib::Response& res);
// After a handler: close the connection if its request left unread bytes, or if the server is draining
// (so that kept-alive connections end after their current request).
void finishResponse(const HttpContext& ctx, httplib::Response& res);
bool isAuthorized(const HttpContext& ctx, const httplib::Request& req);
void refuseUnauthorized(httplib::Response& res, bool token_sent);
bool isJsonContentType(const std::string& content_type);
bool declaresBody(const httplib::Request& req);

struct BodyRead {
  std::string body;
  bool complete = false;
  bool too_large = false;
  bool late = false;
  bool over_budget = false;  // the bodies held by all connections would exceed --max-inflight-body-bytes
  bool too_many_parts = false;
  bool multipart = false;  // read as multipart/form-data parts
};
// Bytes of request bodies held at once across connections (each body from its first byte until its
// request is answered), so that many concurrent large bodies cannot exhaust memory.
class BodyBudget {
 public:
  BodyBudget(std::atomic<std::uint64_t>& used, std::uint64_t cap) : used_(used), cap_(cap) {}
  BodyBudget(const BodyBudget&) = delete;
  BodyBudget& operator=(const BodyBudget&) = delete;
  ~BodyBudget() { used_.fetch_sub(held_); }
  bool take(std::uint64_t n);

 private:
  std::atomic<std::uint64_t>& used_;
  const std::uint64_t cap_;
  std::uint64_t held_ = 0;
};
// Reads a request body under the size limit and the request's deadline, keeping it if `keep`. Reading
// stops at the limit or the deadline; the caller then closes the connection (RequestScope::close). A
// multipart body is read part by part into `parts` (the size limit applies to the whole request, and at
// most kMaxRequestParts are kept: `too_many_parts` is set past them).
BodyRead readBody(const httplib::Request& req, const httplib::ContentReader& reader, std::size_t limit, Clock::time_point deadline, BodyBudget* keep,
                  std::vector<RequestPart>* parts = nullptr);
std::string seconds(double s);

// ---------------------------------------------------------------------------- http_linger.cpp
// Bounds of the lingering close: at most `total` in all, `idle` without data, `max_bytes` discarded.
struct LingerLimits {
  Clock::duration total = std::chrono::seconds(10);
  Clock::duration idle = std::chrono::seconds(5);
  std::size_t max_bytes = std::size_t{256} << 20;
};
struct LingerResult {
  std::size_t bytes = 0;  // read and discarded
};
// The socket of `c` in this process, or -1.
int findConnectionSocket(const Connection& c);
// Shuts down the writing side of `fd`, then reads and discards what arrives within `limits`.
LingerResult lingerAndDiscard(int fd, const LingerLimits& limits);
// After the response in `res`: the lingering close (unless `linger` is null), then cpp-httplib closes the
// connection (the response is sent from a content provider that reports failure, the one way cpp-httplib
// 0.11 lets a handler close a connection).
void closeAfterResponse(httplib::Response& res, const LingerLimits* linger);

// ------------------------------------------------------------------------ http_prerouting.cpp
void installPreRouting(HttpServer& svr, HttpContext& ctx);

// ---------------------------------------------------------------------------- http_routes.cpp
void installRoutes(HttpServer& svr, HttpContext& ctx);
// The admin listener's routes (--admin-port): the route table's admin routes only.
void installAdminRoutes(HttpServer& svr, HttpContext& ctx);

}  // namespace lemmm::server
