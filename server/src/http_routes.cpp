// The handlers of the route table (routes.hpp). A compute request: its body is read under the limits,
// decoded (request_decoder.cpp), computed on the worker pool (service.cpp, then the core's pipeline) and
// written back (response_writer.cpp), streamed when large.
#include <array>
#include <memory>

#include "http_context.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "negotiate.hpp"
#include "lemmm/service/response_writer.hpp"
#include "routes.hpp"
#include "web_assets.hpp"

namespace lemmm::server {
namespace {

constexpr const char* kMetricsType = "text/plain; version=0.0.4; charset=utf-8";
// Responses estimated above this many bytes are streamed (chunked) instead of built whole.
constexpr std::size_t kStreamAboveBytes = 1u << 20;

// The body could not be used: the answer (413, 400, 408, 503), or false if the body is complete.
bool refuseUnreadBody(const HttpContext& ctx, BodyRead& b, httplib::Response& res) {
  RequestScope& tl = requestScope();
  const ServerConfig& cfg = ctx.cfg;
  if (b.over_budget) {
    tl.close = true;
    res.set_header("Retry-After", "1");
    sendProblem(res, ProblemKind::ServerBusy,
                "the request bodies being received exceed the server's limit of " + std::to_string(cfg.max_inflight_body_bytes) +
                    " bytes at once (--max-inflight-body-bytes); retry shortly");
  } else if (b.too_large) {
    tl.close = !b.complete;
    sendProblem(res, ProblemKind::PayloadTooLarge,
                "the request body exceeds the server's limit of " + std::to_string(cfg.max_body_bytes) +
                    " bytes (--max-body-bytes); split the trial into shorter pieces");
  } else if (!b.complete && !b.late && Clock::now() - tl.start < std::chrono::seconds(cfg.read_timeout_s)) {
    // The read failed before any time limit could have passed: the framing or encoding is broken.
    tl.close = true;
    sendProblem(res, ProblemKind::BadRequest,
                std::string("the request body could not be read: ") +
                    (b.multipart ? "its parts do not follow the multipart/form-data framing (boundary, Content-Disposition), " : "") +
                    "malformed chunked framing or Content-Encoding, or the connection was closed before the body was complete");
  } else if (!b.complete) {
    tl.close = true;
    sendProblem(res, ProblemKind::RequestTimeout,
                "the request body did not arrive in time: the server allows " + seconds(cfg.request_timeout_s) +
                    " s per request (--request-timeout-s) and " + std::to_string(cfg.read_timeout_s) + " s between two reads (--read-timeout-s)");
  } else {
    return false;
  }
  return true;
}

// Decodes (a JSON body or the parts of a multipart one), computes and answers, in the format negotiated.
void serveCompute(HttpContext& ctx, Endpoint ep, const httplib::Request& http, BodyRead& b, std::vector<RequestPart>& parts,
                  Clock::time_point deadline, httplib::Response& res) {
  RequestScope& tl = requestScope();
  try {
    const Negotiated format = negotiate(ep, http.get_header_value("Accept"), http.get_param_value("format"), http.get_param_value("quantity"),
                                        http.get_param_value("coordinate"), http.get_param_value("component"));
    const Model& model = ctx.engine.model();
    const RequestLimits limits{ctx.cfg.max_frames, ctx.cfg.allow_ipopt};
    Request request = http.is_multipart_form_data() ? decodeParts(model, ep, parts, limits) : decodeRequest(model, ep, b.body, limits);
    std::string().swap(b.body);  // the trial is decoded: do not hold the text while computing
    parts.clear();
    const DocumentChoice document{format.format, format.table.value_or(TableChoice{})};
    auto computed = std::make_shared<const Computed>(ctx.engine.compute(std::move(request), document, deadline, &ctx.metrics.framesProcessed()));
    const Computed& c = *computed;
    tl.frames = c.frames();
    ctx.metrics.recordFrames(endpointPath(ep), c.frames());
    std::array<std::uint64_t, Metrics::kStatuses> counts{};
    for (const SideResult& side : c.result.sides)
      for (const FrameSummary& s : side.summary) ++counts[static_cast<std::size_t>(s.status)];
    if (ep == Endpoint::Forces) ctx.metrics.recordSolverStatuses(counts);
    res.status = 200;
    if (format.table) {
      res.set_header("X-Lemmm-Meta", metaHeader(ctx.engine.provenance(), c.request));
      res.set_content(ctx.engine.document(c), format.format == ResponseFormat::Csv ? kCsvType : kStorageType);
      return;
    }
    if (Engine::estimatedBytes(c) <= kStreamAboveBytes) {
      res.set_content(ctx.engine.document(c), kJson);
      return;
    }
    // Streamed: written in ~64 KiB pieces as it is formatted (gzip'ed on the fly if asked).
    res.set_chunked_content_provider(kJson, [&ctx, computed](std::size_t, httplib::DataSink& sink) {
      try {
        ctx.engine.write(*computed, [&sink](std::string_view piece) {
          requestScope().streamed_bytes += piece.size();
          return sink.write(piece.data(), piece.size());
        });
      } catch (const std::exception& e) {
        requestScope().note = std::string("response abandoned: ") + e.what();
        return false;  // the client went away: close the connection
      }
      sink.done();
      return !ctx.metrics.draining();
    });
  } catch (const RequestError& e) {
    sendProblem(res, e.problem());
  } catch (const QueueFull&) {
    res.set_header("Retry-After", "1");
    sendProblem(res, ProblemKind::ServerBusy, "the worker queue is full; retry shortly");
  } catch (const DeadlineExceeded& e) {
    res.set_header("Retry-After", "5");
    sendProblem(res, ProblemKind::TimeLimitExceeded,
                std::to_string(e.frames_done) + " of " + std::to_string(e.frames_total) + " frames were computed within the server's limit of " +
                    seconds(ctx.cfg.request_timeout_s) + " s per request (--request-timeout-s); split the trial into shorter pieces");
  }
}

// The one order in which a POST is admitted: its deadline; authorization (an unauthorized body is read to
// its end and dropped, never kept); the body, read under the size limit and the in-flight budget; its
// completeness; the number of parts (multipart, with `parts`); the content type (`media_ok`, else a 415
// saying `media_refusal`). Answers `res` and returns false when the request is refused.
bool admitPost(HttpContext& ctx, const httplib::Request& req, const httplib::ContentReader& reader, BodyBudget& budget, BodyRead& b,
               std::vector<RequestPart>* parts, bool media_ok, const std::string& media_refusal, httplib::Response& res) {
  RequestScope& tl = requestScope();
  const ServerConfig& cfg = ctx.cfg;
  const Clock::time_point deadline = tl.start + ctx.request_timeout;
  if (!isAuthorized(ctx, req)) {
    b = readBody(req, reader, cfg.max_body_bytes, deadline, nullptr, parts);
    tl.close = !b.complete || b.too_large;
    refuseUnauthorized(res, req.has_header("Authorization"));
    return false;
  }
  b = readBody(req, reader, cfg.max_body_bytes, deadline, &budget, parts);
  if (refuseUnreadBody(ctx, b, res)) return false;
  if (b.too_many_parts) {
    sendProblem(res, makeProblem(ProblemKind::TooManyParts, "a request takes at most " + std::to_string(kMaxRequestParts) + " parts"));
    return false;
  }
  if (!media_ok) {
    sendProblem(res, ProblemKind::UnsupportedMediaType, media_refusal);
    return false;
  }
  return true;
}

httplib::Server::HandlerWithContentReader computeHandler(HttpContext& ctx, Endpoint ep) {
  return [&ctx, ep](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    BodyBudget budget(ctx.metrics.bodyBytesInFlight(), ctx.cfg.max_inflight_body_bytes);
    BodyRead b;
    std::vector<RequestPart> parts;
    const bool media_ok = req.is_multipart_form_data() || isJsonContentType(req.get_header_value("Content-Type"));
    if (admitPost(ctx, req, reader, budget, b, &parts, media_ok,
                  "POST " + std::string(endpointPath(ep)) +
                      " takes a JSON trial (Content-Type: application/json) or OpenSim files "
                      "(multipart/form-data); got \"" +
                      req.get_header_value("Content-Type") + "\"",
                  res))
      serveCompute(ctx, ep, req, b, parts, requestScope().start + ctx.request_timeout, res);
    finishResponse(ctx, res);
  };
}

// POST /model: the model of a subject ({"subject": {...}, "side": "r"}), described as GET /model describes
// the server's own.
httplib::Server::HandlerWithContentReader modelHandler(HttpContext& ctx) {
  return [&ctx](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    BodyBudget budget(ctx.metrics.bodyBytesInFlight(), ctx.cfg.max_inflight_body_bytes);
    BodyRead b;
    if (admitPost(ctx, req, reader, budget, b, nullptr, isJsonContentType(req.get_header_value("Content-Type")),
                  "POST /model takes a JSON body {\"subject\": {...}, \"side\": \"r\"}", res)) {
      try {
        const ModelQuery q = decodeModelQuery(b.body);
        const std::shared_ptr<const Model> m = ctx.engine.models().get(q.subject, q.side);
        res.set_content(encodeModel(*m, &q.subject, q.side), kJson);
      } catch (const RequestError& e) {
        sendProblem(res, e.problem());
      }
    }
    finishResponse(ctx, res);
  };
}

// ------------------------------------------------------------------------------------ the web app
// GET / and the files of the web app's bundle (web/dist, embedded by cmake/EmbedWebAssets.cmake), with a
// Content-Security-Policy that allows nothing from another origin, and a strong ETag (304 on a matching
// If-None-Match). Sent from the embedded bytes as they are, never compressed (cpp-httplib compresses
// bodies, not fixed-length content providers): brotli would cost ~170 ms per request for app.js here,
// and one representation keeps the ETag strong.
constexpr const char* kWebCsp =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; "
    "base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

// If-None-Match (a list of entity tags, or "*") names `etag`; weak comparison, as RFC 9110 13.1.2 asks.
bool etagMatches(std::string_view if_none_match, std::string_view etag) {
  std::size_t i = 0;
  while (i < if_none_match.size()) {
    std::size_t j = if_none_match.find(',', i);
    if (j == std::string_view::npos) j = if_none_match.size();
    std::string_view t = if_none_match.substr(i, j - i);
    while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
    if (t.starts_with("W/")) t.remove_prefix(2);
    if (t == "*" || t == etag) return true;
    i = j + 1;
  }
  return false;
}

httplib::Server::Handler webAssetHandler(const WebAsset& a) {
  return [&a](const httplib::Request& req, httplib::Response& res) {
    res.set_header("ETag", std::string(a.etag));
    res.set_header("Cache-Control", "no-cache");  // revalidate (the names carry no hash): a 304 when unchanged
    res.set_header("Content-Security-Policy", kWebCsp);
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Referrer-Policy", "no-referrer");
    if (etagMatches(req.get_header_value("If-None-Match"), a.etag)) {
      res.status = 304;
      return;
    }
    res.status = 200;
    res.set_content_provider(a.size, std::string(a.content_type), [&a](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
      return sink.write(reinterpret_cast<const char*>(a.bytes) + offset, length);
    });
  };
}

// The bundle's files that the route table does not list (it lists "/", "/app.js" and "/app.css").
void installWebApp(HttpServer& svr, HttpContext& ctx) {
  for (const WebAsset& a : kWebAssets) {
    if (findRoute(a.path)) continue;
    svr.Get(std::string(a.path), [&ctx, h = webAssetHandler(a)](const httplib::Request& req, httplib::Response& res) {
      h(req, res);
      finishResponse(ctx, res);
    });
  }
}
// ------------------------------------------------------------------------------- end of the web app

httplib::Server::Handler getHandler(HttpContext& ctx, const Route& route) {
  switch (route.resource) {
    case Resource::Health:
      return [&ctx](const httplib::Request&, httplib::Response& res) {
        // 503 once SIGTERM arrived (the shutdown delay and the drain), so that a load balancer stops sending work.
        const bool draining = ctx.metrics.draining();
        res.status = draining ? 503 : 200;
        res.set_content(encodeHealth(ctx.engine.model(), ctx.engine.pool().threadCount(), draining ? "draining" : "ok"), kJson);
      };
    case Resource::Live:
      // The process runs and answers: nothing else is asked (no worker, no lock), until it exits.
      return [](const httplib::Request&, httplib::Response& res) { res.set_content("{\"status\":\"alive\"}", kJson); };
    case Resource::Ready:
      return [&ctx](const httplib::Request&, httplib::Response& res) {
        const std::size_t depth = ctx.engine.pool().queueDepth();
        const char* status = ctx.metrics.draining() ? "draining" : (depth > ctx.ready_queue_threshold ? "busy" : "ready");
        res.status = std::string_view(status) == "ready" ? 200 : 503;
        res.set_content(encodeReadiness(status, depth, ctx.ready_queue_threshold), kJson);
      };
    case Resource::Model:
      return [json = std::make_shared<const std::string>(encodeModel(ctx.engine.model()))](const httplib::Request&, httplib::Response& res) {
        res.set_content(*json, kJson);
      };
    case Resource::OpenApi: return [&ctx](const httplib::Request&, httplib::Response& res) { res.set_content(ctx.openapi_yaml, "application/yaml"); };
    case Resource::Metrics: return [&ctx](const httplib::Request&, httplib::Response& res) { res.set_content(ctx.metrics.render(), kMetricsType); };
    case Resource::BundledTrial: return [&ctx](const httplib::Request&, httplib::Response& res) { res.set_content(ctx.bundled_trial, kJson); };
    case Resource::WebApp:
      if (const WebAsset* a = findWebAsset(route.path)) return webAssetHandler(*a);
      return [](const httplib::Request& req, httplib::Response& res) {
        sendProblem(res, ProblemKind::NotFound, "no resource at " + req.path + ": this server was built without the web app (web/dist)");
      };
    case Resource::Compute:  // GET on a compute route
      return [](const httplib::Request& req, httplib::Response& res) {
        res.set_header("Allow", "POST, OPTIONS");
        sendProblem(res, ProblemKind::MethodNotAllowed, req.method + " is not supported on " + req.path + "; POST a trial");
      };
  }
  return {};
}

// GET (and HEAD) of a route, at every path it has.
void installGet(HttpServer& svr, HttpContext& ctx, const Route& route) {
  for (const std::string& path : routePaths(route))
    svr.Get(path, [&ctx, &route, h = getHandler(ctx, route)](const httplib::Request& req, httplib::Response& res) {
      if (route.needs_auth && !isAuthorized(ctx, req))
        refuseUnauthorized(res, req.has_header("Authorization"));
      else
        h(req, res);
      finishResponse(ctx, res);
    });
}

}  // namespace

void installAdminRoutes(HttpServer& svr, HttpContext& ctx) {
  for (const Route& route : kRoutes)
    if (route.admin) installGet(svr, ctx, route);
}

void installRoutes(HttpServer& svr, HttpContext& ctx) {
  installWebApp(svr, ctx);
  for (const Route& route : kRoutes) {
    for (const std::string& path : routePaths(route)) {
      if (route.isCompute()) svr.Post(path, computeHandler(ctx, route.endpoint));
      if (route.resource == Resource::Model) svr.Post(path, modelHandler(ctx));
    }
    installGet(svr, ctx, route);
  }
  // Every other request that can carry a body: drain it (bounded: nothing is kept), then 405 on a known
  // path or 404, so that neither an unbounded chunked body nor unread bytes reach cpp-httplib's handling.
  const auto drainAndRefuse = [&ctx](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    const BodyRead b = readBody(req, reader, ctx.cfg.max_body_bytes, requestScope().start + ctx.request_timeout, nullptr);
    requestScope().close = !b.complete || b.too_large;
    refuseMethod(req, res);
    finishResponse(ctx, res);
  };
  svr.Post(R"(.*)", drainAndRefuse);
  svr.Put(R"(.*)", drainAndRefuse);
  svr.Patch(R"(.*)", drainAndRefuse);
  svr.Delete(R"(.*)", drainAndRefuse);
  svr.Options(R"(.*)", [&ctx](const httplib::Request& req, httplib::Response& res) {
    // OPTIONS without CORS preflight headers: say what the resource allows.
    if (const Route* r = findRoute(req.path)) {
      res.status = 204;
      res.set_header("Allow", std::string(r->allow()));
    } else {
      sendProblem(res, ProblemKind::NotFound, "no resource at " + req.path + " (see GET /openapi.yaml)");
    }
    finishResponse(ctx, res);
  });
}

}  // namespace lemmm::server
