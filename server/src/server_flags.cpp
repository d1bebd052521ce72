#include "server_flags.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "lemmm/service/provenance.hpp"

namespace lemmm::server {

static_assert(kDefaultMaxFrames == 100000, "the --max-frames help text states the default");
namespace {

bool parseCount(const char* s, std::size_t& out, std::size_t min, std::size_t max) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (!s[0] || *end || errno || s[0] == '-' || v < min || v > max) return false;
  out = static_cast<std::size_t>(v);
  return true;
}
bool parseSeconds(const char* s, double& out, double min, double max) {
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (!s[0] || *end || !std::isfinite(v) || v < min || v > max) return false;
  out = v;
  return true;
}
bool readTokenFile(const char* path, std::string& token) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  token = ss.str();
  while (!token.empty() && std::isspace(static_cast<unsigned char>(token.back()))) token.pop_back();
  return !token.empty();
}
std::vector<std::string> commaList(const char* v) {
  std::vector<std::string> out;
  std::stringstream ss(v);
  std::string o;
  while (std::getline(ss, o, ','))
    if (!o.empty()) out.push_back(o);
  return out;
}

struct Option {
  const char* flag;  // without "--"
  const char* env;
  const char* help;
  std::function<bool(const char*)> apply;
};

std::vector<Option> options(ServerConfig& c) {
  auto count = [](std::size_t& field, std::size_t min, std::size_t max) {
    return [&field, min, max](const char* v) { return parseCount(v, field, min, max); };
  };
  auto secs = [](double& field, double min, double max) { return [&field, min, max](const char* v) { return parseSeconds(v, field, min, max); }; };
  auto whole = [](int& field, int min, int max) {
    return [&field, min, max](const char* v) {
      std::size_t x = 0;
      if (!parseCount(v, x, static_cast<std::size_t>(min), static_cast<std::size_t>(max))) return false;
      field = static_cast<int>(x);
      return true;
    };
  };
  // A non-empty text into `field`.
  auto text = [](std::string& field) {
    return [&field](const char* v) {
      field = v;
      return *v != 0;
    };
  };
  return {
      {"port", "LEMMM_PORT", "TCP port (default 8080)", whole(c.port, 1, 65535)},
      {"host", "LEMMM_HOST", "address to bind (default 0.0.0.0)", text(c.host)},
      {"admin-port", "LEMMM_ADMIN_PORT",
       "also serve /livez, /readyz, /healthz and /metrics on this port, with a listener and threads of their own (default: none)",
       whole(c.admin_port, 1, 65535)},
      {"model", "LEMMM_MODEL", "model file (default: the bundled data/models/lemmm.json)", text(c.model_path)},
      {"emg-timing", "LEMMM_EMG_TIMING",
       "normative EMG timing for /forces with gait events (default: the bundled data/emg/perry1992_emg_timing.json; \"none\": no comparison)",
       [&c](const char* v) {
         c.emg_timing_path = std::string(v) == "none" ? std::string() : std::string(v);
         return *v != 0;
       }},
      {"threads", "LEMMM_THREADS", "worker threads computing frames (default: the CPUs the cgroup quota and the affinity mask allow)",
       count(c.threads, 1, 1024)},
      {"solvers", "LEMMM_SOLVERS", "solvers a request may choose: dual_newton,ipopt (default) or dual_newton (ipopt is refused, 422)",
       [&c](const char* v) {
         bool dual = false, ipopt = false;
         for (const std::string& s : commaList(v)) {
           if (s == "dual_newton")
             dual = true;
           else if (s == "ipopt")
             ipopt = true;
           else
             return false;
         }
         c.allow_ipopt = ipopt;
         return dual;  // the default solver is always allowed
       }},
      {"queue-capacity", "LEMMM_QUEUE_CAPACITY", "frame chunks waiting for a worker before 503 (default 4096)", count(c.queue_capacity, 1, 1u << 24)},
      {"ready-queue-threshold", "LEMMM_READY_QUEUE_THRESHOLD",
       "/readyz answers 503 while more frame chunks than this wait for a worker (default: half of --queue-capacity)",
       count(c.ready_queue_threshold, 1, 1u << 24)},
      {"connection-threads", "LEMMM_CONNECTION_THREADS", "connections served at once (default 128)", count(c.connection_threads, 4, 4096)},
      {"max-body-bytes", "LEMMM_MAX_BODY_BYTES", "largest request body, bytes (default 67108864 = 64 MiB)",
       count(c.max_body_bytes, 1024, std::size_t{1} << 34)},
      {"max-inflight-body-bytes", "LEMMM_MAX_INFLIGHT_BODY_BYTES",
       "request bodies held at once by all connections, bytes; 503 above it (default 1073741824 = 1 GiB)",
       count(c.max_inflight_body_bytes, 1024, std::size_t{1} << 40)},
      {"max-frames", "LEMMM_MAX_FRAMES", "most frames per request (default 100000)", count(c.max_frames, 1, 100000000)},
      {"request-timeout-s", "LEMMM_REQUEST_TIMEOUT_S", "time for reading, queueing and computing a request, s (default 120)",
       secs(c.request_timeout_s, 0.01, 86400)},
      {"read-timeout-s", "LEMMM_READ_TIMEOUT_S", "idle time allowed between two reads of a request, s (default 5)", whole(c.read_timeout_s, 1, 3600)},
      {"keep-alive-requests", "LEMMM_KEEP_ALIVE_REQUESTS", "requests per kept-alive connection (default 100)",
       count(c.keep_alive_requests, 1, 1000000)},
      {"keep-alive-timeout-s", "LEMMM_KEEP_ALIVE_TIMEOUT_S", "idle time before a kept-alive connection closes, s (default 5)",
       whole(c.keep_alive_timeout_s, 1, 3600)},
      {"shutdown-delay-s", "LEMMM_SHUTDOWN_DELAY_S",
       "after SIGTERM, keep accepting and serving this long while /readyz answers 503, then drain, s (default 5)", secs(c.shutdown_delay_s, 0, 3600)},
      {"drain-timeout-s", "LEMMM_DRAIN_TIMEOUT_S", "after the shutdown delay, time for requests in flight, s (default 30)",
       secs(c.drain_timeout_s, 0, 86400)},
      {"auth-token-file", "LEMMM_AUTH_TOKEN_FILE", "file holding the bearer token every route but the probes requires",
       [&c](const char* v) { return readTokenFile(v, c.auth_token); }},
      {"cors-origins", "LEMMM_CORS_ORIGINS", "comma-separated origins allowed from browsers, or * (default: none)",
       [&c](const char* v) {
         c.cors_origins = commaList(v);
         return true;
       }},
      {"log-requests", "LEMMM_LOG_REQUESTS", "one JSON line per request on stderr: on or off (default on)",
       [&c](const char* v) {
         const std::string s = v;
         if (s != "on" && s != "off") return false;
         c.log_requests = s == "on";
         return true;
       }},
  };
}

}  // namespace

std::string usageText() {
  ServerConfig scratch;
  std::string out =
      "usage: lemmm-server [--OPTION VALUE | --OPTION=VALUE]...\n"
      "       lemmm-server --probe[=PATH] [--port N] [--admin-port N]   lemmm-server --version\n";
  char line[512];
  for (const Option& o : options(scratch)) {
    std::snprintf(line, sizeof line, "  --%-24s %s [env %s]\n", o.flag, o.help, o.env);
    out += line;
  }
  std::snprintf(line, sizeof line, "  %-26s %s\n", "LEMMM_AUTH_TOKEN",
                "env only: the bearer token itself (a token on the command line would show in ps)");
  out += line;
  std::snprintf(line, sizeof line, "  --%-24s %s\n", "probe[=PATH]",
                "GET PATH (default /livez) on 127.0.0.1, on --admin-port if given, else --port; exit 0 on a 200 (container health checks)");
  out += line;
  std::snprintf(line, sizeof line, "  --%-24s %s\n", "version", "print the server's version, API version and git commit");
  out += line;
  std::snprintf(line, sizeof line, "  --%-24s %s\n", "help", "this list");
  return out + line;
}

ParsedFlags parseServerFlags(int argc, const char* const* argv, ServerConfig& cfg, const std::function<const char*(const char*)>& getenv) {
  ParsedFlags out;
  std::vector<Option> opts = options(cfg);
  const auto fail = [&](std::string why) {
    out.action = ParsedFlags::Action::Error;
    out.error = std::move(why);
    return out;
  };
  if (const char* t = getenv("LEMMM_AUTH_TOKEN"); t && *t) cfg.auth_token = t;
  for (const Option& o : opts)
    if (const char* v = getenv(o.env); v && *v && !o.apply(v)) return fail(std::string("invalid ") + o.env + "=" + v + " (" + o.help + ")");
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      out.action = ParsedFlags::Action::Help;
      return out;
    }
    if (a == "--version") {
      out.action = ParsedFlags::Action::Version;
      return out;
    }
    if (a == "--probe" || a.rfind("--probe=", 0) == 0) {
      out.action = ParsedFlags::Action::Probe;
      if (a.size() > 8) out.probe_path = a.substr(8);
      if (out.probe_path.empty() || out.probe_path[0] != '/') return fail("--probe=PATH needs a path such as /readyz");
      continue;
    }
    if (a.rfind("--", 0) != 0) return fail("bad argument '" + a + "'");
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    const Option* o = nullptr;
    for (const Option& x : opts)
      if (name == x.flag) o = &x;
    if (!o) return fail("unknown flag '--" + name + "'");
    std::string value;
    if (eq != std::string::npos) {
      value = a.substr(eq + 1);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      return fail("--" + name + " needs a value (" + o->help + ")");
    }
    if (!o->apply(value.c_str())) return fail("bad value '" + value + "' for --" + name + " (" + o->help + ")");
  }
  return out;
}

}  // namespace lemmm::server
