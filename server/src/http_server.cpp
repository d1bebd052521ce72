// The only file that speaks HTTP (cpp-httplib). Handlers never throw: every failure becomes an
// application/problem+json response. Around the three compute endpoints: request ids, one JSON log line
// per request, metrics, bearer-token authentication, CORS, body and time limits, streaming of large
// responses, and a draining shutdown on SIGTERM.
#include "http_server.hpp"

#include <httplib.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>

#include "json_codec.hpp"
#include "metrics.hpp"
#include "request_log.hpp"
#include "service.hpp"

namespace lemmm::server {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kJson = "application/json";
constexpr const char* kProblem = "application/problem+json";
constexpr const char* kMetricsType = "text/plain; version=0.0.4; charset=utf-8";
// Responses estimated above this many bytes are streamed (chunked) instead of built whole.
constexpr std::size_t kStreamAboveBytes = 1u << 20;

// httplib keeps the listening socket protected; draining needs it (see drain()).
class HttpServer : public httplib::Server {
 public:
  [[nodiscard]] int listeningSocket() const { return svr_sock_; }
};

// What the connection thread knows of the request it is serving: cpp-httplib serves one request at a
// time per connection thread, from the pre-routing handler through the handler to the logger (which runs
// after the response is written).
struct RequestScope {
  bool active = false;
  std::string id;
  Clock::time_point start;
  std::size_t body_bytes = 0;
  std::size_t streamed_bytes = 0;
  std::size_t frames = 0;
  bool close = false;  // close the connection after this response (unread request bytes remain)
  std::string note;    // why a 5xx happened, for the log
};
thread_local RequestScope tl;

const char* const kRoutes[] = {"/geometry", "/muscle-state", "/forces", "/healthz", "/model", "/openapi.yaml", "/metrics"};
std::string routeLabel(const std::string& path) {
  for (const char* r : kRoutes)
    if (path == r) return r;
  return "other";  // never the raw path: it would make the metrics' label set unbounded
}
bool isComputeRoute(const std::string& path) { return path == "/geometry" || path == "/muscle-state" || path == "/forces"; }
bool isGetRoute(const std::string& path) {
  return path == "/healthz" || path == "/model" || path == "/openapi.yaml" || path == "/metrics";
}

Problem simpleProblem(int status, std::string title, std::string detail) {
  Problem p;
  p.status = status;
  p.title = std::move(title);
  p.detail = std::move(detail);
  return p;
}

void sendProblem(httplib::Response& res, const Problem& p) {
  res.status = p.status;
  res.set_content(encodeProblem(p), kProblem);
}

bool isJsonContentType(const std::string& ct) {
  // "application/json" with optional parameters (charset).
  const std::string base = ct.substr(0, ct.find(';'));
  std::string trimmed;
  for (char c : base)
    if (c != ' ' && c != '\t') trimmed += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return trimmed == "application/json";
}

bool declaresBody(const httplib::Request& req) {
  if (req.has_header("Transfer-Encoding")) return true;
  const std::string cl = req.get_header_value("Content-Length");
  return !cl.empty() && cl != "0";
}

// The answer to a method a path does not take: 405 with Allow on a path of the API, 404 elsewhere.
void refuseMethod(const httplib::Request& req, httplib::Response& res) {
  if (isComputeRoute(req.path) || isGetRoute(req.path)) {
    res.set_header("Allow", isComputeRoute(req.path) ? "POST, OPTIONS" : "GET, HEAD, OPTIONS");
    sendProblem(res, simpleProblem(405, "Method not allowed", req.method + " is not supported on " + req.path));
  } else {
    sendProblem(res, simpleProblem(404, "Not found", req.method + " " + req.path + ": no such resource (see GET /openapi.yaml)"));
  }
}

// Sends the response already in res.body, then closes the connection: cpp-httplib 0.11 keeps a connection
// alive whatever the handler says, and closes it only when a content provider fails. Used when the
// request's body was not (completely) read, so that its remaining bytes can never be taken for a request.
void closeAfterResponse(httplib::Response& res) {
  if (res.body.empty() || res.content_length_ > 0 || res.is_chunked_content_provider_) return;
  auto body = std::make_shared<std::string>(std::move(res.body));
  res.body.clear();
  const std::string type = res.get_header_value("Content-Type");
  res.headers.erase("Content-Type");
  res.set_header("Connection", "close");
  res.set_content_provider(body->size(), type, [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
    sink.write(body->data() + offset, length);
    return false;  // "failed": the connection is closed once the (complete) response is out
  });
}

bool constantTimeEquals(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const auto y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  return diff == 0;
}

struct BodyRead {
  std::string body;
  bool complete = false;
  bool too_large = false;
  bool late = false;
  bool over_budget = false;  // the bodies held by all connections would exceed --max-inflight-body-bytes
};

// Bytes of request bodies held at once across connections (each body from its first byte until its
// request is answered), so that many concurrent large bodies cannot exhaust memory.
class BodyBudget {
 public:
  BodyBudget(std::atomic<std::uint64_t>& used, std::uint64_t cap) : used_(used), cap_(cap) {}
  BodyBudget(const BodyBudget&) = delete;
  BodyBudget& operator=(const BodyBudget&) = delete;
  ~BodyBudget() { used_.fetch_sub(held_); }
  bool take(std::uint64_t n) {
    std::uint64_t cur = used_.load();
    do {
      if (cur + n > cap_) return false;
    } while (!used_.compare_exchange_weak(cur, cur + n));
    held_ += n;
    return true;
  }

 private:
  std::atomic<std::uint64_t>& used_;
  const std::uint64_t cap_;
  std::uint64_t held_ = 0;
};

// Reads a request body under the size limit and the request's deadline, keeping it if `keep`. Reading
// stops at the limit or the deadline; the caller then closes the connection (RequestScope::close).
BodyRead readBody(const httplib::Request& req, const httplib::ContentReader& reader, std::size_t limit,
                  Clock::time_point deadline, BodyBudget* keep) {
  BodyRead r;
  const std::string declared = req.get_header_value("Content-Length");
  if (!declared.empty() && std::strtoull(declared.c_str(), nullptr, 10) > limit) {
    r.too_large = true;  // cpp-httplib refuses to read it; the connection is closed after the answer
    return r;
  }
  if (keep && !declared.empty()) {
    const std::size_t n = std::strtoull(declared.c_str(), nullptr, 10);
    if (!keep->take(n)) {
      r.over_budget = true;
      return r;
    }
    r.body.reserve(n);
  }
  const bool chunked = declared.empty();
  std::size_t total = 0;
  r.complete = reader([&](const char* data, std::size_t n) {
    if (Clock::now() > deadline) {
      r.late = true;
      return false;
    }
    total += n;
    if (total > limit) {
      // A chunked body over the limit: nothing more is kept, but up to the limit again is read and
      // discarded, so that a client that is still sending can read the 413; beyond that, reading stops
      // and the connection is closed.
      if (!r.too_large) std::string().swap(r.body);
      r.too_large = true;
      return total <= 2 * limit;
    }
    if (keep) {
      if (chunked && !keep->take(n)) {
        std::string().swap(r.body);
        r.over_budget = true;
        return false;
      }
      r.body.append(data, n);
    }
    return true;
  });
  tl.body_bytes = total;
  return r;
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}

}  // namespace

int runServer(const ServerConfig& cfg, const Model& model, const std::string& openapi_yaml) {
  // SIGTERM/SIGINT are taken by one thread with sigwait: block them before any thread exists, so that
  // every thread (workers, connections) inherits the mask.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGTERM);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGUSR1);  // internal: the server has stopped, the signal thread may end
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  WorkerPool pool(cfg.threads, cfg.queue_capacity);
  Metrics metrics(pool);
  HttpServer svr;
  const auto requestTimeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cfg.request_timeout_s));
  const RequestLimits limits{cfg.max_frames};
  const bool anyOrigin = std::find(cfg.cors_origins.begin(), cfg.cors_origins.end(), "*") != cfg.cors_origins.end();

  const std::size_t connections = std::max<std::size_t>(cfg.connection_threads, 4);
  svr.new_task_queue = [connections] { return new httplib::ThreadPool(connections); };
  svr.set_payload_max_length(cfg.max_body_bytes);
  svr.set_tcp_nodelay(true);  // small responses on kept-alive connections would otherwise wait ~40 ms (Nagle)
  svr.set_read_timeout(cfg.read_timeout_s, 0);
  svr.set_keep_alive_max_count(std::max<std::size_t>(cfg.keep_alive_requests, 1));
  svr.set_keep_alive_timeout(cfg.keep_alive_timeout_s);

  const auto authorized = [&](const httplib::Request& req) {
    if (cfg.auth_token.empty()) return true;
    const std::string h = req.get_header_value("Authorization");
    if (h.size() < 7 || strncasecmp(h.c_str(), "Bearer ", 7) != 0) return false;
    return constantTimeEquals(std::string_view(h).substr(7), cfg.auth_token);
  };
  const auto refuseUnauthorized = [](httplib::Response& res, bool tokenSent) {
    res.set_header("WWW-Authenticate", tokenSent ? "Bearer realm=\"lemmm\", error=\"invalid_token\"" : "Bearer realm=\"lemmm\"");
    sendProblem(res, simpleProblem(401, "Unauthorized",
                                   tokenSent ? "the bearer token is not valid for this server"
                                             : "this server requires \"Authorization: Bearer <token>\" on every route but /healthz"));
  };
  // After a handler: close the connection if its request left unread bytes, or if the server is draining
  // (so that kept-alive connections end after their current request).
  const auto finish = [&](httplib::Response& res) {
    if (tl.close || metrics.draining()) closeAfterResponse(res);
  };

  // ---------------------------------------------------------------- before routing: id, CORS, 411
  svr.set_pre_routing_handler([&](const httplib::Request& req, httplib::Response& res) {
    if (tl.active) metrics.requestEnded();  // the previous request of this thread never reached the logger
    tl = RequestScope{};
    tl.active = true;
    tl.start = Clock::now();
    metrics.requestStarted();
    const std::string given = req.get_header_value("X-Request-Id");
    tl.id = acceptableRequestId(given) ? given : newRequestId();
    res.set_header("X-Request-Id", tl.id);

    const std::string origin = req.get_header_value("Origin");
    const bool originAllowed = !origin.empty() &&
        (anyOrigin || std::find(cfg.cors_origins.begin(), cfg.cors_origins.end(), origin) != cfg.cors_origins.end());
    // Responses differ by Accept-Encoding (gzip) and, with a list of origins, by Origin: say so to caches.
    res.set_header("Vary", cfg.cors_origins.empty() || anyOrigin ? "Accept-Encoding" : "Origin, Accept-Encoding");
    if (originAllowed) {
      res.set_header("Access-Control-Allow-Origin", anyOrigin ? "*" : origin);
      res.set_header("Access-Control-Expose-Headers", "X-Request-Id, Retry-After");
    }
    if (req.method == "OPTIONS" && !origin.empty() && req.has_header("Access-Control-Request-Method")) {
      // A browser's CORS preflight: answered here, without authentication (browsers send no credentials).
      if (!originAllowed) {
        sendProblem(res, simpleProblem(403, "Origin not allowed",
                                       "cross-origin requests from " + origin + " are not allowed (--cors-origins)"));
      } else {
        res.status = 204;
        res.set_header("Access-Control-Allow-Methods", "GET, POST, OPTIONS");
        res.set_header("Access-Control-Allow-Headers", "Authorization, Content-Type, X-Request-Id");
        res.set_header("Access-Control-Max-Age", "600");
      }
      if (declaresBody(req)) tl.close = true;
      finish(res);
      return httplib::Server::HandlerResponse::Handled;
    }
    // Framing that could be read two ways (request smuggling behind a proxy), or that cpp-httplib would
    // misread: refused, and the connection closed.
    const auto refuseFraming = [&](int status, std::string title, std::string detail) {
      tl.close = true;
      sendProblem(res, simpleProblem(status, std::move(title), std::move(detail)));
      finish(res);
      return httplib::Server::HandlerResponse::Handled;
    };
    for (const auto& [name, value] : req.headers)
      if (value.find('\0') != std::string::npos || name.find('\0') != std::string::npos)
        return refuseFraming(400, "Bad request", "a header holds a NUL byte (RFC 9110 section 5.5)");
    if (req.get_header_value_count("Content-Length") > 1)
      return refuseFraming(400, "Bad request", "the request has more than one Content-Length header");
    if (req.has_header("Transfer-Encoding")) {
      if (req.get_header_value_count("Transfer-Encoding") > 1 || strcasecmp(req.get_header_value("Transfer-Encoding").c_str(), "chunked") != 0)
        return refuseFraming(400, "Bad request", "the only Transfer-Encoding accepted is \"chunked\"");
      if (req.has_header("Content-Length"))
        return refuseFraming(400, "Bad request", "the request has both Content-Length and Transfer-Encoding");
    }
    if (const std::string ce = req.get_header_value("Content-Encoding");
        !ce.empty() && strcasecmp(ce.c_str(), "identity") != 0 && strcasecmp(ce.c_str(), "gzip") != 0 &&
        strcasecmp(ce.c_str(), "deflate") != 0 && strcasecmp(ce.c_str(), "br") != 0)
      return refuseFraming(415, "Unsupported media type",
                           "Content-Encoding \"" + ce + "\" is not supported (send identity, gzip, deflate or br)");
    if (req.is_multipart_form_data()) {
      // cpp-httplib reads multipart bodies only with a part-header callback: refused here, unread.
      if (isComputeRoute(req.path))
        return refuseFraming(415, "Unsupported media type",
                             "multipart bodies are not accepted: send the trial as Content-Type: application/json");
      tl.close = true;
      refuseMethod(req, res);
      finish(res);
      return httplib::Server::HandlerResponse::Handled;
    }
    // A request with a body must say how it ends: without Content-Length or Transfer-Encoding cpp-httplib
    // would wait for the read timeout. (Chunked bodies are read by the handlers below, which apply the
    // size limit.)
    if ((req.method == "POST" || req.method == "PUT" || req.method == "PATCH") && !req.has_header("Transfer-Encoding") &&
        !req.has_header("Content-Length")) {
      sendProblem(res, simpleProblem(411, "Length required", "send the body with a Content-Length header"));
      finish(res);
      return httplib::Server::HandlerResponse::Handled;
    }
    // Methods cpp-httplib parses but does not route (TRACE, CONNECT): 405 on a known path.
    if (req.method != "GET" && req.method != "HEAD" && req.method != "POST" && req.method != "PUT" &&
        req.method != "PATCH" && req.method != "DELETE" && req.method != "OPTIONS") {
      if (declaresBody(req)) tl.close = true;
      refuseMethod(req, res);
      finish(res);
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  // ---------------------------------------------------------------- after the response: log and metrics
  svr.set_logger([&](const httplib::Request& req, const httplib::Response& res) {
    const bool scoped = tl.active;
    const double secs = scoped ? std::chrono::duration<double>(Clock::now() - tl.start).count() : 0.0;
    const std::string route = routeLabel(req.path);
    metrics.recordRequest(route, res.status, secs);
    if (scoped) metrics.requestEnded();
    tl.active = false;
    if (!cfg.log_requests) return;
    const std::size_t out = res.body.empty() ? (tl.streamed_bytes ? tl.streamed_bytes : res.content_length_) : res.body.size();
    std::vector<std::pair<std::string, std::string>> f = {
        {"request_id", jsonString(res.has_header("X-Request-Id") ? res.get_header_value("X-Request-Id") : newRequestId())},
        {"method", jsonString(req.method)},
        {"path", jsonString(req.path.substr(0, 256))},
        {"route", jsonString(route)},
        {"status", std::to_string(res.status)},
        {"duration_ms", seconds(secs * 1e3)},
        {"request_bytes", std::to_string(tl.body_bytes)},
        {"response_bytes", std::to_string(out)},
        {"remote_addr", jsonString(req.remote_addr)},
    };
    if (tl.frames) f.emplace_back("frames", std::to_string(tl.frames));
    if (const std::string enc = res.get_header_value("Content-Encoding"); !enc.empty()) f.emplace_back("content_encoding", jsonString(enc));
    if (!tl.note.empty()) f.emplace_back("error", jsonString(tl.note));
    logJson(res.status >= 500 ? "error" : (res.status >= 400 ? "warn" : "info"), "request", f);
  });

  // ---------------------------------------------------------------- the three compute endpoints
  auto compute_endpoint = [&](Endpoint ep) {
    return [&, ep](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
      const Clock::time_point deadline = tl.start + requestTimeout;
      if (!authorized(req)) {
        const BodyRead b = readBody(req, reader, cfg.max_body_bytes, deadline, nullptr);
        tl.close = !b.complete || b.too_large;
        refuseUnauthorized(res, req.has_header("Authorization"));
        finish(res);
        return;
      }
      BodyBudget budget(metrics.bodyBytesInFlight(), cfg.max_inflight_body_bytes);
      BodyRead b = readBody(req, reader, cfg.max_body_bytes, deadline, &budget);
      if (b.over_budget) {
        tl.close = true;
        res.set_header("Retry-After", "1");
        sendProblem(res, simpleProblem(503, "Server busy",
                                       "the request bodies being received exceed the server's limit of " +
                                           std::to_string(cfg.max_inflight_body_bytes) +
                                           " bytes at once (--max-inflight-body-bytes); retry shortly"));
      } else if (b.too_large) {
        tl.close = !b.complete;
        sendProblem(res, simpleProblem(413, "Payload too large",
                                       "the request body exceeds the server's limit of " + std::to_string(cfg.max_body_bytes) +
                                           " bytes (--max-body-bytes); split the trial into shorter pieces"));
      } else if (!b.complete && !b.late && Clock::now() - tl.start < std::chrono::seconds(cfg.read_timeout_s)) {
        // The read failed before any time limit could have passed: the framing or encoding is broken.
        tl.close = true;
        sendProblem(res, simpleProblem(400, "Bad request",
                                       "the request body could not be read: malformed chunked framing or Content-Encoding, "
                                       "or the connection was closed before the body was complete"));
      } else if (!b.complete) {
        tl.close = true;
        sendProblem(res, simpleProblem(408, "Request timeout",
                                       "the request body did not arrive in time: the server allows " + seconds(cfg.request_timeout_s) +
                                           " s per request (--request-timeout-s) and " + std::to_string(cfg.read_timeout_s) +
                                           " s between two reads (--read-timeout-s)"));
      } else if (!isJsonContentType(req.get_header_value("Content-Type"))) {
        sendProblem(res, simpleProblem(415, "Unsupported media type",
                                       "POST " + std::string(endpointPath(ep)) + " takes a JSON trial: send Content-Type: application/json (got \"" +
                                           req.get_header_value("Content-Type") + "\")"));
      } else {
        try {
          auto payload = std::make_shared<std::pair<Request, ComputeResult>>();
          payload->first = decodeRequest(model, ep, b.body, limits);
          std::string().swap(b.body);  // the trial is decoded: do not hold the text while computing
          payload->second = compute(model, pool, payload->first, deadline, &metrics.framesProcessed());
          const ComputeResult& c = payload->second;
          tl.frames = c.frames;
          metrics.recordFrames(endpointPath(ep), c.frames);
          if (!c.summary.empty()) {
            std::array<std::uint64_t, Metrics::kStatuses> counts{};
            for (const FrameSummary& s : c.summary) ++counts[static_cast<std::size_t>(s.status)];
            metrics.recordSolverStatuses(counts);
          }
          res.status = 200;
          const std::size_t estimate = c.frames * (c.slots.size() + 30) * 20;
          if (estimate <= kStreamAboveBytes) {
            res.set_content(encodeResponse(model, payload->first, c), kJson);
          } else {
            // Streamed: written in ~64 KiB pieces as it is formatted (gzip'ed on the fly if asked).
            res.set_chunked_content_provider(kJson, [&model, &metrics, payload](std::size_t, httplib::DataSink& sink) {
              try {
                writeResponse(model, payload->first, payload->second, [&sink](std::string_view piece) {
                  tl.streamed_bytes += piece.size();
                  return sink.write(piece.data(), piece.size());
                });
              } catch (const std::exception& e) {
                tl.note = std::string("response abandoned: ") + e.what();
                return false;  // the client went away: close the connection
              }
              sink.done();
              return !metrics.draining();
            });
          }
        } catch (const RequestError& e) {
          sendProblem(res, e.problem());
        } catch (const QueueFull&) {
          res.set_header("Retry-After", "1");
          sendProblem(res, simpleProblem(503, "Server busy", "the worker queue is full; retry shortly"));
        } catch (const DeadlineExceeded& e) {
          res.set_header("Retry-After", "5");
          sendProblem(res, simpleProblem(503, "Request time limit exceeded",
                                         std::to_string(e.frames_done) + " of " + std::to_string(e.frames_total) +
                                             " frames were computed within the server's limit of " + seconds(cfg.request_timeout_s) +
                                             " s per request (--request-timeout-s); split the trial into shorter pieces"));
        }
      }
      finish(res);
    };
  };
  svr.Post("/geometry", compute_endpoint(Endpoint::Geometry));
  svr.Post("/muscle-state", compute_endpoint(Endpoint::MuscleState));
  svr.Post("/forces", compute_endpoint(Endpoint::Forces));

  // Every other request that can carry a body: drain it (bounded: nothing is kept), then 405 on a known
  // path or 404, so that neither an unbounded chunked body nor unread bytes reach cpp-httplib's handling.
  const auto drainAndRefuse = [&](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    const BodyRead b = readBody(req, reader, cfg.max_body_bytes, tl.start + requestTimeout, nullptr);
    tl.close = !b.complete || b.too_large;
    refuseMethod(req, res);
    finish(res);
  };
  svr.Post(R"(.*)", drainAndRefuse);
  svr.Put(R"(.*)", drainAndRefuse);
  svr.Patch(R"(.*)", drainAndRefuse);
  svr.Delete(R"(.*)", drainAndRefuse);

  // ---------------------------------------------------------------- GET routes
  const auto get = [&](const char* path, bool needsAuth, httplib::Server::Handler h) {
    svr.Get(path, [&, needsAuth, h](const httplib::Request& req, httplib::Response& res) {
      if (needsAuth && !authorized(req)) refuseUnauthorized(res, req.has_header("Authorization"));
      else h(req, res);
      finish(res);
    });
  };
  const std::string modelJson = encodeModel(model);
  get("/healthz", false, [&](const httplib::Request&, httplib::Response& res) {
    // 503 while draining, so that a load balancer stops sending new work here.
    res.status = metrics.draining() ? 503 : 200;
    res.set_content(encodeHealth(model, pool.threadCount(), metrics.draining() ? "draining" : "ok"), kJson);
  });
  get("/model", true, [&](const httplib::Request&, httplib::Response& res) { res.set_content(modelJson, kJson); });
  get("/openapi.yaml", true, [&](const httplib::Request&, httplib::Response& res) { res.set_content(openapi_yaml, "application/yaml"); });
  get("/metrics", true, [&](const httplib::Request&, httplib::Response& res) { res.set_content(metrics.render(), kMetricsType); });
  get("/geometry|/muscle-state|/forces", true, [](const httplib::Request& req, httplib::Response& res) {
    res.set_header("Allow", "POST, OPTIONS");
    sendProblem(res, simpleProblem(405, "Method not allowed", req.method + " is not supported on " + req.path + "; POST a trial"));
  });
  svr.Options(R"(.*)", [&](const httplib::Request& req, httplib::Response& res) {
    // OPTIONS without CORS preflight headers: say what the resource allows.
    res.status = isComputeRoute(req.path) || isGetRoute(req.path) ? 204 : 404;
    if (res.status == 204) res.set_header("Allow", isComputeRoute(req.path) ? "POST, OPTIONS" : "GET, HEAD, OPTIONS");
    else sendProblem(res, simpleProblem(404, "Not found", "no resource at " + req.path + " (see GET /openapi.yaml)"));
    finish(res);
  });

  svr.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    // Requests cpp-httplib could not parse never reached the pre-routing handler: give them an id here.
    if (!res.has_header("X-Request-Id")) {
      if (!tl.active) tl.id = newRequestId();
      res.set_header("X-Request-Id", tl.id);
    }
    if (!res.body.empty() || res.content_length_ > 0 || res.is_chunked_content_provider_)
      return httplib::Server::HandlerResponse::Unhandled;  // already a problem document
    Problem p;
    p.status = res.status;
    switch (res.status) {
      case 400: p.title = "Bad request"; p.detail = "the request is not valid HTTP/1.1"; break;
      case 404: p.title = "Not found"; p.detail = "no resource at " + req.path + " (see GET /openapi.yaml)"; break;
      case 405: p.title = "Method not allowed"; p.detail = req.method + " is not supported on " + req.path; break;
      case 413:
        p.title = "Payload too large";
        p.detail = "the request body exceeds the server's limit (--max-body-bytes); split the trial into shorter pieces";
        break;
      case 414: p.title = "URI too long"; p.detail = "the request target is longer than the server accepts"; break;
      default: p.title = "HTTP error " + std::to_string(res.status); break;
    }
    res.set_content(encodeProblem(p), kProblem);
    return httplib::Server::HandlerResponse::Handled;
  }));
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    tl.note = what;
    sendProblem(res, simpleProblem(500, "Internal server error", what));
  });

  if (!svr.bind_to_port(cfg.host, cfg.port)) {
    logJson("error", "cannot listen", {{"host", jsonString(cfg.host)}, {"port", std::to_string(cfg.port)}});
    return 1;
  }

  // ---------------------------------------------------------------- SIGTERM / SIGINT: drain
  std::thread signals([&] {
    int sig = 0;
    if (sigwait(&stopSignals, &sig) != 0 || sig == SIGUSR1) return;
    metrics.setDraining();
    logJson("info", "draining", {{"signal", jsonString(sig == SIGTERM ? "SIGTERM" : "SIGINT")},
                                 {"in_flight", std::to_string(metrics.inFlight())},
                                 {"drain_timeout_s", seconds(cfg.drain_timeout_s)}});
    // Closing the listening socket refuses new connections at once, and makes the accept loop end;
    // cpp-httplib then waits for every connection thread, whose requests in flight complete.
    ::shutdown(svr.listeningSocket(), SHUT_RDWR);
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(cfg.drain_timeout_s));
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(end - Clock::now()).count();
      if (left <= 0) {
        logJson("error", "drain timeout: exiting with requests in flight", {{"in_flight", std::to_string(metrics.inFlight())}});
        std::_Exit(1);
      }
      const timespec ts{static_cast<time_t>(left / 1000000000), static_cast<long>(left % 1000000000)};
      siginfo_t info;
      const int got = sigtimedwait(&stopSignals, &info, &ts);
      if (got == SIGUSR1) return;  // drained
      if (got == SIGTERM || got == SIGINT) {
        logJson("error", "second stop signal: exiting with requests in flight", {{"in_flight", std::to_string(metrics.inFlight())}});
        std::_Exit(1);
      }
    }
  });

  logJson("info", "listening", {{"url", jsonString("http://" + cfg.host + ":" + std::to_string(cfg.port))},
                                {"model", jsonString(model.name)},
                                {"muscles", std::to_string(model.muscles.size())},
                                {"model_file", jsonString(model.source)},
                                {"threads", std::to_string(pool.threadCount())},
                                {"connection_threads", std::to_string(connections)},
                                {"max_body_bytes", std::to_string(cfg.max_body_bytes)},
                                {"max_frames", std::to_string(cfg.max_frames)},
                                {"request_timeout_s", seconds(cfg.request_timeout_s)},
                                {"auth", cfg.auth_token.empty() ? "false" : "true"},
                                {"cors_origins", std::to_string(cfg.cors_origins.size())}});
  const bool ok = svr.listen_after_bind();
  pthread_kill(signals.native_handle(), SIGUSR1);
  signals.join();
  if (metrics.draining()) {
    logJson("info", "drained: every request in flight completed", {});
    return 0;
  }
  return ok ? 0 : 1;
}

}  // namespace lemmm::server

namespace lemmm::server {

int probeHealth(const ServerConfig& cfg) {
  httplib::Client cli("127.0.0.1", cfg.port);
  cli.set_connection_timeout(2, 0);
  cli.set_read_timeout(2, 0);
  const auto res = cli.Get("/healthz");
  if (!res) {
    std::fprintf(stderr, "lemmm-server --probe: no answer from 127.0.0.1:%d\n", cfg.port);
    return 1;
  }
  if (res->status != 200) {
    std::fprintf(stderr, "lemmm-server --probe: /healthz answered %d: %s\n", res->status, res->body.c_str());
    return 1;
  }
  return 0;
}

}  // namespace lemmm::server
