#pragma once
// Counters and gauges behind GET /metrics (Prometheus text exposition format 0.0.4). Thread-safe; the
// hot path (one request) takes one short mutex.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lemmm/optimization.hpp"
#include "lemmm/service/worker_pool.hpp"

namespace lemmm::server {

using namespace lemmm::service;  // the server speaks HTTP for the service's types

class Metrics {
 public:
  // Request-duration histogram bounds (s).
  static constexpr std::array<double, 16> kBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1,
                                                      0.25,   0.5,   1.0,    2.5,   5.0,  10.0,  30.0, 120.0};
  static constexpr int kStatuses = 4;  // FrameStatus values

  // `ipopt_lane` (may be null): the worker of solver-ipopt requests, reported as lemmm_ipopt_lane_*.
  explicit Metrics(const WorkerPool& pool, const WorkerPool* ipopt_lane = nullptr);

  // `route` is a fixed label (the endpoint's path, or "other"), never the raw request path.
  void recordRequest(std::string_view route, int status, double seconds);
  void recordFrames(std::string_view route, std::size_t frames);
  void recordSolverStatuses(const std::array<std::uint64_t, kStatuses>& counts);
  void requestStarted() noexcept { in_flight_.fetch_add(1, std::memory_order_relaxed); }
  void requestEnded() noexcept { in_flight_.fetch_sub(1, std::memory_order_relaxed); }
  [[nodiscard]] long inFlight() const noexcept { return in_flight_.load(std::memory_order_relaxed); }
  void setDraining() noexcept { draining_.store(true); }
  [[nodiscard]] bool draining() const noexcept { return draining_.load(); }

  // Incremented by compute() frame by frame: progress of long requests, visible while they run.
  std::atomic<std::uint64_t>& framesProcessed() noexcept { return frames_processed_; }
  // Bytes of request bodies held now (the server's body budget counts against it).
  std::atomic<std::uint64_t>& bodyBytesInFlight() noexcept { return body_bytes_; }

  // The labels of lemmm_build_info (set once, before serving): version, api_version, git_commit, model,
  // model_sha256.
  void setBuildInfo(const std::vector<std::pair<std::string, std::string>>& labels);

  [[nodiscard]] std::string render() const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kBuckets.size()> counts{};  // non-cumulative
    std::uint64_t count = 0;
    double sum = 0.0;
  };
  const WorkerPool& pool_;
  const WorkerPool* ipopt_lane_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  const double start_unix_s_;
  mutable std::mutex mu_;
  std::map<std::pair<std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram> latency_;
  std::map<std::string, std::uint64_t> frames_;
  std::array<std::uint64_t, kStatuses> solver_{};
  std::atomic<long> in_flight_{0};
  std::atomic<std::uint64_t> frames_processed_{0};
  std::atomic<std::uint64_t> body_bytes_{0};
  std::atomic<bool> draining_{false};
  std::string build_info_;  // the lemmm_build_info sample line
};

// Resident and peak resident memory of this process (bytes), from /proc/self/status; 0 if unavailable.
std::uint64_t residentBytes();
std::uint64_t peakResidentBytes();

}  // namespace lemmm::server
