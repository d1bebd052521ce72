#include "metrics.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace lemmm::server {

namespace {
double unixNow() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }
std::uint64_t statusField(const char* name) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(name) + ":";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stoull(line.substr(key.size())) * 1024;  // "VmRSS:  1234 kB"
  return 0;
}
// Shortest round-trip text of a double (0.0005, not 0.00050000000000000001).
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string fixedNum(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, r.ptr);
}
// A label value of the text format: backslash, double quote and line feed escaped.
std::string labelValue(std::string_view v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}
}  // namespace

void Metrics::setBuildInfo(const std::vector<std::pair<std::string, std::string>>& labels) {
  std::string line = "lemmm_build_info{";
  for (std::size_t i = 0; i < labels.size(); ++i) line += (i ? "," : "") + labels[i].first + "=\"" + labelValue(labels[i].second) + "\"";
  build_info_ = line + "} 1\n";
}

std::uint64_t residentBytes() { return statusField("VmRSS"); }
std::uint64_t peakResidentBytes() { return statusField("VmHWM"); }

Metrics::Metrics(const WorkerPool& pool, const WorkerPool* ipopt_lane) : pool_(pool), ipopt_lane_(ipopt_lane), start_unix_s_(unixNow()) {}

void Metrics::recordRequest(std::string_view route, int status, double seconds) {
  std::lock_guard<std::mutex> lock(mu_);
  ++requests_[{std::string(route), status}];
  Histogram& h = latency_[std::string(route)];
  std::size_t b = 0;
  while (b < kBuckets.size() && seconds > kBuckets[b]) ++b;
  if (b < kBuckets.size()) ++h.counts[b];
  ++h.count;
  h.sum += seconds;
}

void Metrics::recordFrames(std::string_view route, std::size_t frames) {
  std::lock_guard<std::mutex> lock(mu_);
  frames_[std::string(route)] += frames;
}

void Metrics::recordSolverStatuses(const std::array<std::uint64_t, kStatuses>& counts) {
  std::lock_guard<std::mutex> lock(mu_);
  for (int i = 0; i < kStatuses; ++i) solver_[static_cast<std::size_t>(i)] += counts[static_cast<std::size_t>(i)];
}

std::string Metrics::render() const {
  std::ostringstream o;
  const double uptime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const auto threads = static_cast<double>(pool_.threadCount());
  auto family = [&](const char* name, const char* type, const char* help) {
    o << "# HELP " << name << ' ' << help << "\n# TYPE " << name << ' ' << type << '\n';
  };
  {
    std::lock_guard<std::mutex> lock(mu_);
    family("lemmm_http_requests_total", "counter", "HTTP requests answered, by route and status code.");
    for (const auto& [k, v] : requests_) o << "lemmm_http_requests_total{route=\"" << k.first << "\",status=\"" << k.second << "\"} " << v << '\n';
    family("lemmm_http_request_duration_seconds", "histogram",
           "Time from the request's first byte being parsed to its response being written, by route.");
    for (const auto& [route, h] : latency_) {
      std::uint64_t cum = 0;
      for (std::size_t b = 0; b < kBuckets.size(); ++b) {
        cum += h.counts[b];
        o << "lemmm_http_request_duration_seconds_bucket{route=\"" << route << "\",le=\"" << fixedNum(kBuckets[b]) << "\"} " << cum << '\n';
      }
      o << "lemmm_http_request_duration_seconds_bucket{route=\"" << route << "\",le=\"+Inf\"} " << h.count << '\n';
      o << "lemmm_http_request_duration_seconds_sum{route=\"" << route << "\"} " << num(h.sum) << '\n';
      o << "lemmm_http_request_duration_seconds_count{route=\"" << route << "\"} " << h.count << '\n';
    }
    family("lemmm_frames_computed_total", "counter", "Frames computed for successful requests, by route.");
    for (const auto& [route, v] : frames_) o << "lemmm_frames_computed_total{route=\"" << route << "\"} " << v << '\n';
    family("lemmm_solver_frames_total", "counter", "Frames of /forces requests by static-optimization status.");
    for (int s = 0; s < kStatuses; ++s)
      o << "lemmm_solver_frames_total{status=\"" << toString(static_cast<FrameStatus>(s)) << "\"} " << solver_[static_cast<std::size_t>(s)] << '\n';
  }
  if (!build_info_.empty()) {
    family("lemmm_build_info", "gauge", "The server's build and model: always 1, the labels say which.");
    o << build_info_;
  }
  family("lemmm_frames_processed_total", "counter",
         "Frames computed so far, counted as each finishes (including requests still running or later refused).");
  o << "lemmm_frames_processed_total " << frames_processed_.load(std::memory_order_relaxed) << '\n';
  family("lemmm_request_body_bytes_in_flight", "gauge", "Bytes of request bodies held now, across connections.");
  o << "lemmm_request_body_bytes_in_flight " << body_bytes_.load(std::memory_order_relaxed) << '\n';
  family("lemmm_http_requests_in_flight", "gauge", "Requests being read, computed or written now.");
  o << "lemmm_http_requests_in_flight " << inFlight() << '\n';
  family("lemmm_worker_queue_depth", "gauge", "Frame chunks waiting for a worker.");
  o << "lemmm_worker_queue_depth " << pool_.queueDepth() << '\n';
  family("lemmm_worker_queue_capacity", "gauge", "Frame chunks the queue holds before requests are refused with 503.");
  o << "lemmm_worker_queue_capacity " << pool_.queueCapacity() << '\n';
  family("lemmm_worker_threads", "gauge", "Worker threads computing frames.");
  o << "lemmm_worker_threads " << pool_.threadCount() << '\n';
  family("lemmm_worker_busy", "gauge", "Workers running a frame chunk now.");
  o << "lemmm_worker_busy " << pool_.busyWorkers() << '\n';
  family("lemmm_worker_busy_seconds_total", "counter",
         "Total time workers have spent computing; rate() of it divided by lemmm_worker_threads is the utilisation.");
  o << "lemmm_worker_busy_seconds_total " << num(pool_.busySeconds()) << '\n';
  family("lemmm_worker_utilization", "gauge", "Fraction of worker time spent computing since the server started.");
  o << "lemmm_worker_utilization " << num(uptime > 0 ? pool_.busySeconds() / (threads * uptime) : 0.0) << '\n';
  if (ipopt_lane_) {
    family("lemmm_ipopt_lane_busy", "gauge", "1 while the Ipopt lane's worker solves a frame chunk of a solver-ipopt request.");
    o << "lemmm_ipopt_lane_busy " << ipopt_lane_->busyWorkers() << '\n';
    family("lemmm_ipopt_lane_queue_depth", "gauge", "Frame chunks of solver-ipopt requests waiting for the Ipopt lane.");
    o << "lemmm_ipopt_lane_queue_depth " << ipopt_lane_->queueDepth() << '\n';
  }
  family("lemmm_draining", "gauge", "1 once SIGTERM was received: during the shutdown delay and the drain.");
  o << "lemmm_draining " << (draining() ? 1 : 0) << '\n';
  family("process_resident_memory_bytes", "gauge", "Resident memory of the server process.");
  o << "process_resident_memory_bytes " << residentBytes() << '\n';
  family("lemmm_process_peak_resident_memory_bytes", "gauge", "Peak resident memory of the server process (VmHWM).");
  o << "lemmm_process_peak_resident_memory_bytes " << peakResidentBytes() << '\n';
  family("process_start_time_seconds", "gauge", "Start time of the server since the Unix epoch.");
  o << "process_start_time_seconds " << num(start_unix_s_) << '\n';
  return o.str();
}

}  // namespace lemmm::server
