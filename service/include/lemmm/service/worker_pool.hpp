#pragma once
// A fixed set of worker threads shared by every request, with a bounded task queue. Requests split their
// frames into tasks; a full queue is reported to the caller (the server answers 503) instead of growing.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <mutex>
#include <thread>
#include <vector>

namespace lemmm::service {

// parallelFor splits its range into this many chunks per worker (at most): enough that a worker finishing
// early takes another, few enough that a chunk's cost dwarfs the queue's. The Engine deals frames to chunks
// in turn with the same stride, and a command line sizes the queue for it.
inline constexpr std::size_t kChunksPerWorker = 4;

class QueueFull : public std::runtime_error {
 public:
  QueueFull() : std::runtime_error("the worker queue is full") {}
};

class WorkerPool {
 public:
  // threads >= 1; queue_capacity >= 1 (tasks waiting, not counting those running).
  WorkerPool(std::size_t threads, std::size_t queue_capacity);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  [[nodiscard]] std::size_t threadCount() const noexcept { return workers_.size(); }
  [[nodiscard]] std::size_t queueCapacity() const noexcept { return capacity_; }
  // Observability (GET /metrics): tasks waiting, workers running a task now, and the total time workers
  // have spent running tasks since the pool started (utilisation = busy time / (threads x uptime)).
  [[nodiscard]] std::size_t queueDepth() const;
  [[nodiscard]] std::size_t busyWorkers() const noexcept { return busy_.load(std::memory_order_relaxed); }
  [[nodiscard]] double busySeconds() const noexcept { return static_cast<double>(busy_ns_.load(std::memory_order_relaxed)) * 1e-9; }

  // Enqueues a task; false if the queue is full.
  bool trySubmit(std::function<void()> task);

  // Runs body(worker, begin, end) over [0, n) split into contiguous chunks on the pool and waits for all of
  // them; `worker` (0 .. threadCount() - 1) is the thread running the chunk, so that a caller can keep one
  // workspace per worker. The first exception thrown by a chunk is rethrown here (after every chunk has
  // finished). Throws QueueFull, before running anything, when the chunks do not fit in the queue.
  void parallelFor(std::size_t n, const std::function<void(std::size_t worker, std::size_t begin, std::size_t end)>& body);
  // The same without the worker index.
  void parallelFor(std::size_t n, const std::function<void(std::size_t begin, std::size_t end)>& body);

 private:
  using Task = std::function<void(std::size_t worker)>;
  void run(std::size_t worker);
  // Runs work and adds its time to the busy counters.
  void counted(const std::function<void()>& work);
  std::vector<std::thread> workers_;
  std::deque<Task> queue_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::size_t capacity_;
  bool stop_ = false;
  std::atomic<std::size_t> busy_{0};
  std::atomic<std::uint64_t> busy_ns_{0};
};

}  // namespace lemmm::service
