// lemmm-server: command line and environment (server_flags.cpp), the model, then the HTTP server.
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "cpu_quota.hpp"
#include "http_server.hpp"
#include "lemmm/model_io.hpp"
#include "lemmm/service/engine.hpp"
#include "server_flags.hpp"

namespace lemmm::server {
extern const char* const kOpenApiYaml;  // generated from api/openapi.yaml at build time
}  // namespace lemmm::server

int main(int argc, char** argv) {
  // Responses (up to a few MB) and per-request frame buffers would otherwise be mmap'ed and returned to
  // the kernel on every request, paying a page fault per 4 KiB written; keep them in the heap instead.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // glibc would give the ~130 threads up to 8 arenas per core, each keeping its own freed memory, and
  // resident memory would creep up under sustained load: two arenas keep it flat (docs/performance.md,
  // "Soak").
  mallopt(M_ARENA_MAX, 2);
  using lemmm::server::ParsedFlags;
  lemmm::server::ServerConfig cfg;
  cfg.threads = lemmm::server::defaultWorkerThreads();
  cfg.model_path = lemmm::defaultModelPath();
  cfg.emg_timing_path = lemmm::defaultEmgTimingPath();
  const ParsedFlags flags = lemmm::server::parseServerFlags(argc, argv, cfg, [](const char* name) { return std::getenv(name); });
  switch (flags.action) {
    case ParsedFlags::Action::Help: std::fputs(lemmm::server::usageText().c_str(), stdout); return 0;
    case ParsedFlags::Action::Version: std::printf("%s\n", lemmm::server::versionText().c_str()); return 0;
    case ParsedFlags::Action::Error: std::fprintf(stderr, "lemmm-server: %s\n%s", flags.error.c_str(), lemmm::server::usageText().c_str()); return 2;
    case ParsedFlags::Action::Probe: return lemmm::server::probeHealth(cfg, flags.probe_path);
    case ParsedFlags::Action::Serve: break;
  }
  // The model file is read once: its bytes are parsed and hashed (the responses' provenance).
  lemmm::service::LoadedModel model;
  try {
    model = lemmm::service::loadModelFile(cfg.model_path);
  } catch (const lemmm::ModelError& e) {
    std::fprintf(stderr, "lemmm-server: cannot load model %s: %s\n", cfg.model_path.c_str(), e.what());
    return 1;
  }
  std::shared_ptr<const lemmm::EmgTiming> emg;
  if (!cfg.emg_timing_path.empty()) {
    try {
      emg = lemmm::loadEmgTiming(cfg.emg_timing_path);
    } catch (const lemmm::ModelError& e) {
      std::fprintf(stderr, "lemmm-server: cannot load EMG timing %s: %s\n", cfg.emg_timing_path.c_str(), e.what());
      return 1;
    }
  }
  return lemmm::server::runServer(cfg, model, lemmm::server::kOpenApiYaml, std::move(emg));
}
