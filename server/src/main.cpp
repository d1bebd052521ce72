// lemmm-server: command line and environment, then the HTTP server.
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "http_server.hpp"

namespace lemmm::server {
extern const char* const kOpenApiYaml;  // generated from api/openapi.yaml at build time
}

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: lemmm-server [--port N] [--threads N] [--model FILE] [--max-body-bytes N] [--host ADDR]\n"
               "  --port            TCP port (env LEMMM_PORT, default 8080)\n"
               "  --threads         worker threads computing frames (env LEMMM_THREADS, default: hardware threads)\n"
               "  --model           model file (env LEMMM_MODEL, default: the bundled %s)\n"
               "  --max-body-bytes  largest accepted request body (env LEMMM_MAX_BODY_BYTES, default 16777216)\n"
               "  --host            address to bind (env LEMMM_HOST, default 0.0.0.0)\n",
               lemmm::defaultModelPath().c_str());
}

bool parseCount(const char* s, std::size_t& out, std::size_t min) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (!s[0] || *end || v < min) return false;
  out = static_cast<std::size_t>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Responses (up to a few MB) and per-request frame buffers would otherwise be mmap'ed and returned to
  // the kernel on every request, paying a page fault per 4 KiB written; keep them in the heap instead.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  lemmm::server::ServerConfig cfg;
  const unsigned hw = std::thread::hardware_concurrency();
  cfg.threads = hw > 0 ? hw : 1;
  cfg.model_path = lemmm::defaultModelPath();
  auto apply = [&](const std::string& key, const char* value) -> bool {
    std::size_t v = 0;
    if (key == "port") {
      if (!parseCount(value, v, 1) || v > 65535) return false;
      cfg.port = static_cast<int>(v);
    } else if (key == "threads") {
      if (!parseCount(value, v, 1) || v > 1024) return false;
      cfg.threads = v;
    } else if (key == "max-body-bytes") {
      if (!parseCount(value, v, 1024)) return false;
      cfg.max_body_bytes = v;
    } else if (key == "model") {
      cfg.model_path = value;
    } else if (key == "host") {
      cfg.host = value;
    } else {
      return false;
    }
    return true;
  };
  const std::pair<const char*, const char*> env[] = {{"LEMMM_PORT", "port"}, {"LEMMM_THREADS", "threads"},
                                                     {"LEMMM_MODEL", "model"}, {"LEMMM_MAX_BODY_BYTES", "max-body-bytes"},
                                                     {"LEMMM_HOST", "host"}};
  for (const auto& [name, key] : env)
    if (const char* v = std::getenv(name); v && *v && !apply(key, v)) {
      std::fprintf(stderr, "lemmm-server: invalid %s=%s\n", name, v);
      return 2;
    }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") { usage(); return 0; }
    if (a.rfind("--", 0) != 0 || i + 1 >= argc || !apply(a.substr(2), argv[i + 1])) {
      std::fprintf(stderr, "lemmm-server: bad argument '%s'\n", a.c_str());
      usage();
      return 2;
    }
    ++i;
  }
  std::shared_ptr<const lemmm::Model> model;
  try {
    model = lemmm::loadModel(cfg.model_path);
  } catch (const lemmm::ModelError& e) {
    std::fprintf(stderr, "lemmm-server: cannot load model %s: %s\n", cfg.model_path.c_str(), e.what());
    return 1;
  }
  return lemmm::server::runServer(cfg, *model, lemmm::server::kOpenApiYaml);
}
