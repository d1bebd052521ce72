// Around every request: before routing, its id, CORS, the preflight answer and the framing checks; after
// the response, its log line and metrics; and cpp-httplib's own error and exception answers.
#include <strings.h>

#include <algorithm>

#include "http_context.hpp"
#include "request_log.hpp"
#include "lemmm/service/response_writer.hpp"
#include "routes.hpp"

namespace lemmm::server {
namespace {

using Handled = httplib::Server::HandlerResponse;

// The CORS headers of the response, and the answer to a browser's preflight (Handled) if it is one.
bool handleCors(const HttpContext& ctx, const httplib::Request& req, httplib::Response& res) {
  const ServerConfig& cfg = ctx.cfg;
  const std::string origin = req.get_header_value("Origin");
  const bool originAllowed =
      !origin.empty() && (ctx.any_origin || std::find(cfg.cors_origins.begin(), cfg.cors_origins.end(), origin) != cfg.cors_origins.end());
  // Responses differ by Accept-Encoding (gzip) and, with a list of origins, by Origin: say so to caches.
  res.set_header("Vary", cfg.cors_origins.empty() || ctx.any_origin ? "Accept-Encoding" : "Origin, Accept-Encoding");
  if (originAllowed) {
    res.set_header("Access-Control-Allow-Origin", ctx.any_origin ? "*" : origin);
    res.set_header("Access-Control-Expose-Headers", "X-Request-Id, Retry-After");
  }
  if (req.method != "OPTIONS" || origin.empty() || !req.has_header("Access-Control-Request-Method")) return false;
  // A browser's CORS preflight: answered here, without authentication (browsers send no credentials).
  if (!originAllowed) {
    sendProblem(res, ProblemKind::OriginNotAllowed, "cross-origin requests from " + origin + " are not allowed (--cors-origins)");
  } else {
    res.status = 204;
    res.set_header("Access-Control-Allow-Methods", "GET, POST, OPTIONS");
    res.set_header("Access-Control-Allow-Headers", "Authorization, Content-Type, X-Request-Id");
    res.set_header("Access-Control-Max-Age", "600");
  }
  if (declaresBody(req)) requestScope().close = true;
  return true;
}

// Framing that could be read two ways (request smuggling behind a proxy), or that cpp-httplib would
// misread: the problem to answer (and close the connection), or nullptr.
std::unique_ptr<Problem> framingProblem(const httplib::Request& req) {
  const auto problem = [](ProblemKind kind, std::string detail) { return std::make_unique<Problem>(makeProblem(kind, std::move(detail))); };
  for (const auto& [name, value] : req.headers)
    if (value.find('\0') != std::string::npos || name.find('\0') != std::string::npos)
      return problem(ProblemKind::BadRequest, "a header holds a NUL byte (RFC 9110 section 5.5)");
  if (req.get_header_value_count("Content-Length") > 1)
    return problem(ProblemKind::BadRequest, "the request has more than one Content-Length header");
  if (req.has_header("Transfer-Encoding")) {
    if (req.get_header_value_count("Transfer-Encoding") > 1 || strcasecmp(req.get_header_value("Transfer-Encoding").c_str(), "chunked") != 0)
      return problem(ProblemKind::BadRequest, "the only Transfer-Encoding accepted is \"chunked\"");
    if (req.has_header("Content-Length")) return problem(ProblemKind::BadRequest, "the request has both Content-Length and Transfer-Encoding");
  }
  if (const std::string ce = req.get_header_value("Content-Encoding"); !ce.empty() && strcasecmp(ce.c_str(), "identity") != 0 &&
                                                                       strcasecmp(ce.c_str(), "gzip") != 0 &&
                                                                       strcasecmp(ce.c_str(), "deflate") != 0 && strcasecmp(ce.c_str(), "br") != 0)
    return problem(ProblemKind::UnsupportedMediaType, "Content-Encoding \"" + ce + "\" is not supported (send identity, gzip, deflate or br)");
  return nullptr;
}

// Browsers accept "gzip, deflate, br, zstd", and cpp-httplib then answers br, at brotli's default quality
// (11): about 0.4 s to compress the bundled trial's /forces response here, against a few ms for gzip (the
// web app's budget from load to plot is 1 s). When a request accepts both without weights, gzip is
// preferred: br stays for the clients that ask for it alone. cpp-httplib picks the coding from the
// request's header, which is the server's own non-const object (hence the const_cast).
void preferGzip(const httplib::Request& req) {
  auto it = req.headers.find("Accept-Encoding");
  if (it == req.headers.end() || it->second.find("gzip") == std::string::npos || it->second.find("br") == std::string::npos ||
      it->second.find(';') != std::string::npos)
    return;
  const_cast<httplib::Request&>(req).headers.find("Accept-Encoding")->second = "gzip";
}

Handled preRoute(HttpContext& ctx, const httplib::Request& req, httplib::Response& res) {
  preferGzip(req);
  RequestScope& tl = requestScope();
  if (tl.active) ctx.metrics.requestEnded();  // the previous request of this thread never reached the logger
  tl = RequestScope{};
  tl.active = true;
  tl.connection = Connection{req.remote_addr, req.local_addr, req.remote_port, req.local_port};
  tl.start = Clock::now();
  ctx.metrics.requestStarted();
  const std::string given = req.get_header_value("X-Request-Id");
  tl.id = acceptableRequestId(given) ? given : newRequestId();
  res.set_header("X-Request-Id", tl.id);
  const auto answered = [&] {
    finishResponse(ctx, res);
    return Handled::Handled;
  };
  if (handleCors(ctx, req, res)) return answered();
  if (const auto p = framingProblem(req)) {
    tl.close = true;
    sendProblem(res, *p);
    return answered();
  }
  const Route* route = findRoute(req.path);
  if (req.is_multipart_form_data() && route && route->isCompute() && req.method == "POST" &&
      req.get_header_value("Content-Type").find("boundary=") == std::string::npos) {
    tl.close = true;
    sendProblem(res, ProblemKind::UnsupportedMediaType, "a multipart/form-data body needs a boundary parameter in its Content-Type");
    return answered();
  }
  if (req.is_multipart_form_data() && !(route && route->isCompute() && req.method == "POST")) {
    // Only the compute endpoints take parts (OpenSim files); cpp-httplib reads a multipart body only with a
    // part-header callback, which the other handlers do not pass: refused here, unread.
    tl.close = true;
    if (route && route->resource == Resource::Model && req.method == "POST")
      sendProblem(res, ProblemKind::UnsupportedMediaType, "POST /model takes a JSON body {\"subject\": {...}, \"side\": \"r\"}");
    else
      refuseMethod(req, res);
    return answered();
  }
  // A request with a body must say how it ends: without Content-Length or Transfer-Encoding cpp-httplib
  // would wait for the read timeout. (Chunked bodies are read by the handlers, which apply the size limit.)
  if ((req.method == "POST" || req.method == "PUT" || req.method == "PATCH") && !req.has_header("Transfer-Encoding") &&
      !req.has_header("Content-Length")) {
    sendProblem(res, ProblemKind::LengthRequired, "send the body with a Content-Length header");
    return answered();
  }
  // Methods cpp-httplib parses but does not route (TRACE, CONNECT): 405 on a known path.
  if (req.method != "GET" && req.method != "HEAD" && req.method != "POST" && req.method != "PUT" && req.method != "PATCH" && req.method != "DELETE" &&
      req.method != "OPTIONS") {
    if (declaresBody(req)) tl.close = true;
    refuseMethod(req, res);
    return answered();
  }
  return Handled::Unhandled;
}

// After the response is written: metrics and one JSON log line.
void logRequest(HttpContext& ctx, const httplib::Request& req, const httplib::Response& res) {
  RequestScope& tl = requestScope();
  const bool scoped = tl.active;
  const double secs = scoped ? std::chrono::duration<double>(Clock::now() - tl.start).count() : 0.0;
  const std::string route(routeLabel(req.path));
  ctx.metrics.recordRequest(route, res.status, secs);
  if (scoped) ctx.metrics.requestEnded();
  tl.active = false;
  if (!ctx.cfg.log_requests) return;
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
  if (tl.lingered_bytes) f.emplace_back("lingered_bytes", std::to_string(tl.lingered_bytes));
  if (const std::string enc = res.get_header_value("Content-Encoding"); !enc.empty()) f.emplace_back("content_encoding", jsonString(enc));
  if (!tl.note.empty()) f.emplace_back("error", jsonString(tl.note));
  logJson(res.status >= 500 ? "error" : (res.status >= 400 ? "warn" : "info"), "request", f);
}

// Requests cpp-httplib answered itself (unparsable requests, unrouted paths, bodies over its limit).
Handled answerHttpError(const HttpContext& ctx, const httplib::Request& req, httplib::Response& res) {
  RequestScope& tl = requestScope();
  // Requests cpp-httplib could not parse never reached the pre-routing handler: give them an id here.
  if (!res.has_header("X-Request-Id")) {
    if (!tl.active) tl.id = newRequestId();
    res.set_header("X-Request-Id", tl.id);
  }
  if (!res.body.empty() || res.content_length_ > 0 || res.is_chunked_content_provider_) return Handled::Unhandled;  // already a problem document
  std::string detail;
  switch (res.status) {
    case 400: detail = "the request is not valid HTTP/1.1"; break;
    case 404: detail = "no resource at " + req.path + " (see GET /openapi.yaml)"; break;
    case 405: detail = req.method + " is not supported on " + req.path; break;
    case 413: detail = "the request body exceeds the server's limit (--max-body-bytes); split the trial into shorter pieces"; break;
    case 414: detail = "the request target is longer than the server accepts"; break;
    default: break;
  }
  Problem p = problemForStatus(res.status, std::move(detail));
  p.instance = res.get_header_value("X-Request-Id");
  res.set_content(encodeProblem(p), kProblemJson);
  if (res.status == 413) {  // a body cpp-httplib did not read (a route without a body reader): linger over it
    const LingerLimits linger{.idle = std::chrono::seconds(ctx.cfg.read_timeout_s)};
    closeAfterResponse(res, &linger);
  }
  return Handled::Handled;
}

}  // namespace

void installPreRouting(HttpServer& svr, HttpContext& ctx) {
  svr.set_pre_routing_handler([&ctx](const httplib::Request& req, httplib::Response& res) { return preRoute(ctx, req, res); });
  svr.set_logger([&ctx](const httplib::Request& req, const httplib::Response& res) { logRequest(ctx, req, res); });
  svr.set_error_handler(
      httplib::Server::HandlerWithResponse([&ctx](const httplib::Request& req, httplib::Response& res) { return answerHttpError(ctx, req, res); }));
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error", note;
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const InternalError& e) {
      what = e.what();
      note = e.where();  // the source file and line go to the log, never into the answer
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    requestScope().note = note.empty() ? what : what + " at " + note;
    sendProblem(res, ProblemKind::InternalError, what);
  });
}

}  // namespace lemmm::server
