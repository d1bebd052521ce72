// The only file that speaks HTTP (cpp-httplib). Handlers never throw: every failure becomes an
// application/problem+json response.
#include "http_server.hpp"

#include <httplib.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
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
  // A POST must say how its body ends: without Content-Length or Transfer-Encoding cpp-httplib would wait
  // for the read timeout. (Chunked bodies are read by the handlers below, which apply the size limit.)
  svr.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (req.method != "POST" || req.has_header("Transfer-Encoding") || req.has_header("Content-Length"))
      return httplib::Server::HandlerResponse::Unhandled;
    sendProblem(res, simpleProblem(411, "Length required", "send the trial with a Content-Length header"));
    return httplib::Server::HandlerResponse::Handled;
  });

  auto compute_endpoint = [&](Endpoint ep) {
    return [&, ep](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
      const auto t0 = std::chrono::steady_clock::now();
      // Read the body ourselves: cpp-httplib 0.11 does not apply its payload limit to chunked bodies. The
      // whole body is consumed (so that the connection stays in step) but at most the limit is kept.
      std::string body;
      bool tooLarge = false;
      const bool read = reader([&](const char* data, std::size_t n) {
        if (!tooLarge && body.size() + n <= cfg.max_body_bytes) {
          body.append(data, n);
        } else if (!tooLarge) {
          tooLarge = true;
          std::string().swap(body);
        }
        return true;
      });
      const std::string declared = req.get_header_value("Content-Length");
      const bool declaredTooLarge = !declared.empty() && std::strtoull(declared.c_str(), nullptr, 10) > cfg.max_body_bytes;
      if (tooLarge || (!read && declaredTooLarge)) {
        sendProblem(res, simpleProblem(413, "Payload too large",
                                       "the request body exceeds the server's limit of " + std::to_string(cfg.max_body_bytes) +
                                           " bytes (--max-body-bytes); split the trial into shorter pieces"));
      } else if (!read) {
        sendProblem(res, simpleProblem(400, "Incomplete body", "the request body could not be read completely"));
      } else if (!isJsonContentType(req.get_header_value("Content-Type"))) {
        sendProblem(res, simpleProblem(415, "Unsupported media type",
                                       "POST " + std::string(endpointPath(ep)) + " takes a JSON trial: send Content-Type: application/json (got \"" +
                                           req.get_header_value("Content-Type") + "\")"));
      } else {
        try {
          const Request r = decodeRequest(model, ep, body);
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

  // Every other request that can carry a body: drain it (bounded: nothing is kept) and answer 404, so
  // that neither an unbounded chunked body nor unread bytes reach cpp-httplib's own handling.
  const auto drainAndRefuse = [](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    reader([](const char*, std::size_t) { return true; });
    sendProblem(res, simpleProblem(404, "Not found",
                                   req.method + " " + req.path + ": no such resource (see GET /openapi.yaml)"));
  };
  svr.Post(R"(.*)", drainAndRefuse);
  svr.Put(R"(.*)", drainAndRefuse);
  svr.Patch(R"(.*)", drainAndRefuse);
  svr.Delete(R"(.*)", drainAndRefuse);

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
