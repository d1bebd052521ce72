// The only file that speaks HTTP (cpp-httplib). Handlers never throw: every failure becomes an
// application/problem+json response.
#include "http_server.hpp"

#include <httplib.h>

#include <chrono>
#include <cstdio>
#include <mutex>

#include "json_codec.hpp"
#include "service.hpp"

namespace lemmm::server {
namespace {

constexpr const char* kJson = "application/json";
constexpr const char* kProblem = "application/problem+json";

void sendProblem(httplib::Response& res, const Problem& p) {
  res.status = p.status;
  res.set_content(encodeProblem(p), kProblem);
}

Problem simpleProblem(int status, std::string title, std::string detail) {
  Problem p;
  p.status = status;
  p.title = std::move(title);
  p.detail = std::move(detail);
  return p;
}

bool isJsonContentType(const std::string& ct) {
  // "application/json" with optional parameters (charset).
  const std::string base = ct.substr(0, ct.find(';'));
  std::string trimmed;
  for (char c : base)
    if (c != ' ' && c != '\t') trimmed += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return trimmed == "application/json";
}

std::mutex& logMutex() {
  static std::mutex m;
  return m;
}

void logLine(const httplib::Request& req, const httplib::Response& res, double ms) {
  std::lock_guard<std::mutex> lock(logMutex());
  std::fprintf(stderr, "%s %s %d %.1f ms %zu bytes\n", req.method.c_str(), req.path.c_str(), res.status, ms,
               res.body.size());
}

}  // namespace

int runServer(const ServerConfig& cfg, const Model& model, const std::string& openapi_yaml) {
  WorkerPool pool(cfg.threads, cfg.queue_capacity);
  httplib::Server svr;
  // Connection threads (waiting on the worker pool while a request computes); enough for 16+ concurrent clients.
  const std::size_t connections = std::max<std::size_t>(cfg.connection_threads, 4);
  svr.new_task_queue = [connections] { return new httplib::ThreadPool(connections); };
  svr.set_payload_max_length(cfg.max_body_bytes);
  svr.set_tcp_nodelay(true);  // small responses on kept-alive connections would otherwise wait ~40 ms (Nagle)
  // Bodies must announce their length: cpp-httplib does not apply the payload limit to chunked uploads,
  // so they are refused before any byte of the body is read.
  svr.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.method != "POST") return httplib::Server::HandlerResponse::Unhandled;
    if (req.has_header("Transfer-Encoding") || !req.has_header("Content-Length")) {
      sendProblem(res, simpleProblem(411, "Length required",
                                     "send the trial with a Content-Length header (chunked transfer encoding is not accepted)"));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  auto compute_endpoint = [&](Endpoint ep) {
    return [&, ep](const httplib::Request& req, httplib::Response& res) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!isJsonContentType(req.get_header_value("Content-Type"))) {
        sendProblem(res, simpleProblem(415, "Unsupported media type",
                                       "POST " + std::string(endpointPath(ep)) + " takes a JSON trial: send Content-Type: application/json (got \"" +
                                           req.get_header_value("Content-Type") + "\")"));
      } else {
        try {
          const Request r = decodeRequest(model, ep, req.body);
          const ComputeResult c = compute(model, pool, r);
          res.status = 200;
          res.set_content(encodeResponse(model, r, c), kJson);
        } catch (const RequestError& e) {
          sendProblem(res, e.problem());
        } catch (const QueueFull&) {
          res.set_header("Retry-After", "1");
          sendProblem(res, simpleProblem(503, "Server busy", "the worker queue is full; retry shortly"));
        }
      }
      logLine(req, res, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    };
  };
  svr.Post("/geometry", compute_endpoint(Endpoint::Geometry));
  svr.Post("/muscle-state", compute_endpoint(Endpoint::MuscleState));
  svr.Post("/forces", compute_endpoint(Endpoint::Forces));

  const std::string modelJson = encodeModel(model);
  svr.Get("/healthz", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(encodeHealth(model, pool.threadCount()), kJson);
  });
  svr.Get("/model", [&](const httplib::Request&, httplib::Response& res) { res.set_content(modelJson, kJson); });
  svr.Get("/openapi.yaml", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(openapi_yaml, "application/yaml");
  });

  svr.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;  // already a problem document
    Problem p;
    p.status = res.status;
    switch (res.status) {
      case 404: p.title = "Not found"; p.detail = "no resource at " + req.path + " (see GET /openapi.yaml)"; break;
      case 405: p.title = "Method not allowed"; p.detail = req.method + " is not supported on " + req.path; break;
      case 413:
        p.title = "Payload too large";
        p.detail = "the request body exceeds the server's limit (--max-body-bytes); split the trial into shorter pieces";
        break;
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
    sendProblem(res, simpleProblem(500, "Internal server error", what));
  });

  if (!svr.bind_to_port(cfg.host, cfg.port)) {
    std::fprintf(stderr, "lemmm-server: cannot listen on %s:%d\n", cfg.host.c_str(), cfg.port);
    return 1;
  }
  std::fprintf(stderr, "lemmm-server: model %s (%zu muscles) from %s; listening on http://%s:%d with %zu worker threads\n",
               model.name.c_str(), model.muscles.size(), model.source.c_str(), cfg.host.c_str(), cfg.port,
               pool.threadCount());
  std::fflush(stderr);
  return svr.listen_after_bind() ? 0 : 1;
}

}  // namespace lemmm::server
