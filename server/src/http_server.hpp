#pragma once
// The server's configuration and entry points (implemented by the HTTP layer, http_*.cpp).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "lemmm/emg_timing.hpp"
#include "lemmm/model.hpp"
#include "lemmm/service/engine.hpp"

namespace lemmm::server {

using namespace lemmm::service;  // the server speaks HTTP for the service's types

// Every limit of the server, with its default (docs/api.md "Limits"; lemmm-server --help).
struct ServerConfig {
  std::string host = "0.0.0.0";
  int port = 8080;
  std::size_t threads = 1;                                     // worker pool size
  std::size_t queue_capacity = 4096;                           // frame chunks waiting; beyond it requests get 503 + Retry-After
  std::size_t connection_threads = 128;                        // HTTP connections served at once (more wait to be accepted)
  std::size_t max_body_bytes = 64u << 20;                      // request body limit (413 above it)
  std::size_t max_frames = kDefaultMaxFrames;                  // frames per request (413 above it)
  std::size_t max_inflight_body_bytes = std::size_t{1} << 30;  // bodies held at once by all connections (503 above)
  double request_timeout_s = 120.0;                            // body read + queueing + computing (408 / 503 when exceeded)
  int read_timeout_s = 5;                                      // idle time allowed between two reads of a request
  std::size_t keep_alive_requests = 100;                       // requests per kept-alive connection
  int keep_alive_timeout_s = 5;                                // idle time before a kept-alive connection is closed
  double shutdown_delay_s = 5.0;                               // after SIGTERM: keep accepting and serving (/readyz 503) this long, then drain
  double drain_timeout_s = 30.0;                               // after the delay: time allowed for in-flight requests
  int admin_port = 0;                                          // > 0: /livez, /readyz, /healthz and /metrics also on this port, own thread
  std::size_t ready_queue_threshold = 0;                       // /readyz 503 while more chunks wait; 0: half of queue_capacity
  bool allow_ipopt = true;                                     // --solvers: false refuses solver "ipopt" (422 at /options/solver)
  std::string auth_token;                                      // non-empty: every route but /healthz needs "Bearer <token>"
  std::vector<std::string> cors_origins;                       // origins allowed to call the API from a browser ("*": any)
  bool log_requests = true;                                    // one JSON line per request on stderr
  std::string model_path;
  std::string emg_timing_path;  // normative EMG timing for /forces with gait events ("": none)
};

// Serves until SIGTERM or SIGINT, then shuts down: for cfg.shutdown_delay_s it keeps accepting and serving
// while /readyz and /healthz answer 503 (load balancers stop routing here), then drains: the listening
// socket is closed, requests in flight complete, and the call returns 0 once every connection is done (1
// if a port cannot be bound). If the drain exceeds cfg.drain_timeout_s the process exits with status 1,
// saying how many requests were abandoned. A second signal during the delay starts the drain at once; one
// during the drain exits 1.
// `model`: the model file as loadModelFile read it (parsed and hashed once). `emg` (may be null): the
// normative EMG timing /forces requests with gait events are compared with.
int runServer(const ServerConfig& cfg, const LoadedModel& model, const std::string& openapi_yaml, std::shared_ptr<const EmgTiming> emg = nullptr);

// GET `path` on 127.0.0.1 (lemmm-server --probe, the container's health check), on cfg.admin_port when
// there is one, else cfg.port: 0 on a 200.
int probeHealth(const ServerConfig& cfg, const std::string& path = "/livez");

}  // namespace lemmm::server
