// lemmm-server's lifecycle: cpp-httplib configured from ServerConfig, the request handling installed
// (http_prerouting.cpp around every request, http_routes.cpp for the route table), then bind, serve, and on
// SIGTERM a shutdown delay followed by a draining shutdown. With --admin-port a second listener, with
// threads of its own, serves the probes and /metrics. Handlers never throw: every failure becomes an
// application/problem+json response. (http_context.hpp maps the HTTP layer.)
#include "http_server.hpp"

#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "lemmm/model_io.hpp"

#include "http_context.hpp"
#include "request_log.hpp"

namespace lemmm::server {
namespace {

// The admin listener's connection threads: a probe or a scrape at a time, and one to spare.
constexpr std::size_t kAdminConnectionThreads = 2;

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void configure(HttpServer& svr, const ServerConfig& cfg, std::size_t connections, std::size_t max_body) {
  svr.new_task_queue = [connections] { return new httplib::ThreadPool(connections); };
  svr.set_payload_max_length(max_body);
  svr.set_tcp_nodelay(true);  // small responses on kept-alive connections would otherwise wait ~40 ms (Nagle)
  svr.set_read_timeout(cfg.read_timeout_s, 0);
  svr.set_keep_alive_max_count(std::max<std::size_t>(cfg.keep_alive_requests, 1));
  svr.set_keep_alive_timeout(cfg.keep_alive_timeout_s);
  svr.set_default_headers({{"X-Lemmm-Version", std::string(buildInfo().server_version)}});
}

Clock::duration duration(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

// Waits for one of `signals` until `end`: the signal, or 0 when the time is up.
int waitSignal(const sigset_t& signals, Clock::time_point end) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(end - Clock::now()).count();
    if (left <= 0) return 0;
    const timespec ts{static_cast<time_t>(left / 1000000000), static_cast<long>(left % 1000000000)};
    siginfo_t info;
    if (const int got = sigtimedwait(&signals, &info, &ts); got > 0) return got;
  }
}

// SIGTERM / SIGINT: first the shutdown delay, during which the server accepts and serves as before while
// /readyz and /healthz answer 503 (load balancers take it out of their rotation), then the drain. Closing
// the listening socket refuses new connections at once and makes the accept loop end; cpp-httplib then
// waits for every connection thread, whose requests in flight complete. A second stop signal during the
// delay starts the drain at once; one during the drain exits 1. SIGUSR1 (sent by runServer once serving
// has ended) stops the thread.
void watchSignals(HttpServer& svr, Metrics& metrics, const ServerConfig& cfg, const sigset_t& stopSignals) {
  int sig = 0;
  if (sigwait(&stopSignals, &sig) != 0 || sig == SIGUSR1) return;
  metrics.setDraining();
  const char* name = sig == SIGTERM ? "SIGTERM" : "SIGINT";
  if (cfg.shutdown_delay_s > 0) {
    logJson("info", "shutting down: still serving during the shutdown delay, /readyz answers 503",
            {{"signal", jsonString(name)}, {"shutdown_delay_s", seconds(cfg.shutdown_delay_s)}, {"in_flight", std::to_string(metrics.inFlight())}});
    const int got = waitSignal(stopSignals, Clock::now() + duration(cfg.shutdown_delay_s));
    if (got == SIGUSR1) return;
    if (got != 0) logJson("info", "second stop signal during the shutdown delay: draining now", {});
  }
  logJson("info", "draining",
          {{"signal", jsonString(name)}, {"in_flight", std::to_string(metrics.inFlight())}, {"drain_timeout_s", seconds(cfg.drain_timeout_s)}});
  ::shutdown(svr.listeningSocket(), SHUT_RDWR);
  const int got = waitSignal(stopSignals, Clock::now() + duration(cfg.drain_timeout_s));
  if (got == SIGUSR1) return;  // drained
  logJson("error", got == 0 ? "drain timeout: exiting with requests in flight" : "second stop signal: exiting with requests in flight",
          {{"in_flight", std::to_string(metrics.inFlight())}});
  std::_Exit(1);
}

}  // namespace

int runServer(const ServerConfig& cfg, const LoadedModel& loaded, const std::string& openapi_yaml, std::shared_ptr<const EmgTiming> emg) {
  // SIGTERM/SIGINT are taken by one thread with sigwait: block them before any thread exists, so that
  // every thread (workers, connections) inherits the mask.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGTERM);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGUSR1);  // internal: the server has stopped, the signal thread may end
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  // Ipopt's frames are solved one at a time (MUMPS is not thread-safe): they get a lane of one worker of
  // their own, so that they never occupy the pool's workers and a default-solver request never waits.
  const Model& model = *loaded.model;
  Engine engine(model, loaded.provenance, EngineConfig{cfg.threads, cfg.queue_capacity, cfg.allow_ipopt}, std::move(emg));
  const Provenance& provenance = engine.provenance();
  Metrics metrics(engine.pool(), engine.ipoptLane());
  HttpServer svr;
  const std::size_t connections = std::max<std::size_t>(cfg.connection_threads, 4);
  configure(svr, cfg, connections, cfg.max_body_bytes);
  const std::string bundledTrial = readTextFile(defaultDataDir() + "/trials/winter_gait.json");
  const BuildInfo& build = buildInfo();
  metrics.setBuildInfo({{"version", std::string(build.server_version)},
                        {"api_version", std::string(build.api_version)},
                        {"git_commit", std::string(build.git_commit)},
                        {"model", model.name},
                        {"model_sha256", provenance.model_sha256}});
  HttpContext ctx{cfg,
                  engine,
                  metrics,
                  openapi_yaml,
                  duration(cfg.request_timeout_s),
                  std::find(cfg.cors_origins.begin(), cfg.cors_origins.end(), "*") != cfg.cors_origins.end(),
                  bundledTrial,
                  cfg.ready_queue_threshold > 0 ? cfg.ready_queue_threshold : std::max<std::size_t>(1, cfg.queue_capacity / 2)};
  installPreRouting(svr, ctx);
  installRoutes(svr, ctx);
  HttpServer admin;
  if (cfg.admin_port > 0) {
    configure(admin, cfg, kAdminConnectionThreads, 64 * 1024);
    installPreRouting(admin, ctx);
    installAdminRoutes(admin, ctx);
  }

  if (!svr.bind_to_port(cfg.host, cfg.port) || (cfg.admin_port > 0 && !admin.bind_to_port(cfg.host, cfg.admin_port))) {
    logJson("error", "cannot listen",
            {{"host", jsonString(cfg.host)}, {"port", std::to_string(cfg.port)}, {"admin_port", std::to_string(cfg.admin_port)}});
    return 1;
  }
  std::thread adminThread;
  if (cfg.admin_port > 0) adminThread = std::thread([&admin] { admin.listen_after_bind(); });
  std::thread signals([&] { watchSignals(svr, metrics, cfg, stopSignals); });
  logJson("info", "listening",
          {{"url", jsonString("http://" + cfg.host + ":" + std::to_string(cfg.port))},
           {"admin_port", std::to_string(cfg.admin_port)},
           {"version", jsonString(versionText())},
           {"model", jsonString(model.name)},
           {"model_sha256", jsonString(provenance.model_sha256)},
           {"muscles", std::to_string(model.muscles.size())},
           {"model_file", jsonString(model.source)},
           {"threads", std::to_string(engine.pool().threadCount())},
           {"ipopt_lane", engine.ipoptLane() ? "true" : "false"},
           {"connection_threads", std::to_string(connections)},
           {"max_body_bytes", std::to_string(cfg.max_body_bytes)},
           {"max_frames", std::to_string(cfg.max_frames)},
           {"request_timeout_s", seconds(cfg.request_timeout_s)},
           {"ready_queue_threshold", std::to_string(ctx.ready_queue_threshold)},
           {"shutdown_delay_s", seconds(cfg.shutdown_delay_s)},
           {"drain_timeout_s", seconds(cfg.drain_timeout_s)},
           {"auth", cfg.auth_token.empty() ? "false" : "true"},
           {"cors_origins", std::to_string(cfg.cors_origins.size())}});
  const bool ok = svr.listen_after_bind();
  pthread_kill(signals.native_handle(), SIGUSR1);
  signals.join();
  if (adminThread.joinable()) {  // the probes answer until the main listener has drained
    admin.stop();
    adminThread.join();
  }
  if (metrics.draining()) {
    logJson("info", "drained: every request in flight completed", {});
    return 0;
  }
  return ok ? 0 : 1;
}

int probeHealth(const ServerConfig& cfg, const std::string& path) {
  const int port = cfg.admin_port > 0 ? cfg.admin_port : cfg.port;
  httplib::Client cli("127.0.0.1", port);
  cli.set_connection_timeout(2, 0);
  cli.set_read_timeout(2, 0);
  const auto res = cli.Get(path.c_str());
  if (!res) {
    std::fprintf(stderr, "lemmm-server --probe: no answer from 127.0.0.1:%d\n", port);
    return 1;
  }
  if (res->status != 200) {
    std::fprintf(stderr, "lemmm-server --probe: %s answered %d: %s\n", path.c_str(), res->status, res->body.c_str());
    return 1;
  }
  return 0;
}

}  // namespace lemmm::server
