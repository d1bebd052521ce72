#include "lemmm/service/worker_pool.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>

namespace lemmm::service {

WorkerPool::WorkerPool(std::size_t threads, std::size_t queue_capacity) : capacity_(queue_capacity) {
  if (threads == 0) throw std::invalid_argument("worker pool needs at least one thread");
  if (queue_capacity == 0) throw std::invalid_argument("worker queue capacity must be at least 1");
  workers_.reserve(threads);
  for (std::size_t i = 0; i < threads; ++i) workers_.emplace_back([this, i] { run(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& t : workers_) t.join();
}

bool WorkerPool::trySubmit(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stop_ || queue_.size() >= capacity_) return false;
    queue_.push_back([this, t = std::move(task)](std::size_t) { counted(t); });
  }
  cv_.notify_one();
  return true;
}

void WorkerPool::run(std::size_t worker) {
  for (;;) {
    Task task;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping and drained
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    task(worker);
  }
}

void WorkerPool::counted(const std::function<void()>& work) {
  busy_.fetch_add(1, std::memory_order_relaxed);
  const auto t0 = std::chrono::steady_clock::now();
  work();  // parallelFor's chunks catch their own exceptions
  busy_ns_.fetch_add(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count()),
                     std::memory_order_relaxed);
  busy_.fetch_sub(1, std::memory_order_relaxed);
}

std::size_t WorkerPool::queueDepth() const {
  std::lock_guard<std::mutex> lock(mu_);
  return queue_.size();
}

void WorkerPool::parallelFor(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) {
  parallelFor(n, [&body](std::size_t, std::size_t b, std::size_t e) { body(b, e); });
}

void WorkerPool::parallelFor(std::size_t n, const std::function<void(std::size_t, std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  // About four chunks per worker balances uneven frames (infeasible frames cost more) at little overhead;
  // never more than the queue holds, so that an idle pool always accepts a request.
  const std::size_t chunks = std::min({n, workers_.size() * kChunksPerWorker, capacity_});
  const std::size_t per = (n + chunks - 1) / chunks;
  struct Shared {
    std::mutex mu;
    std::condition_variable done;
    std::size_t pending = 0;
    std::exception_ptr error;
  } shared;
  std::vector<Task> tasks;
  for (std::size_t b = 0; b < n; b += per) {
    const std::size_t e = std::min(n, b + per);
    tasks.emplace_back([this, &shared, &body, b, e](std::size_t worker) {
      counted([&] {
        try {
          body(worker, b, e);
        } catch (...) {
          std::lock_guard<std::mutex> lock(shared.mu);
          if (!shared.error) shared.error = std::current_exception();
        }
      });
      // Signalled after the busy counters are updated, so that a caller reading them sees its own chunks.
      std::lock_guard<std::mutex> lock(shared.mu);
      if (--shared.pending == 0) shared.done.notify_all();
    });
  }
  {
    // All or nothing: either every chunk is queued or none is.
    std::lock_guard<std::mutex> lock(mu_);
    if (stop_ || queue_.size() + tasks.size() > capacity_) throw QueueFull();
    shared.pending = tasks.size();
    for (auto& t : tasks) queue_.push_back(std::move(t));
  }
  cv_.notify_all();
  std::unique_lock<std::mutex> lock(shared.mu);
  shared.done.wait(lock, [&] { return shared.pending == 0; });
  if (shared.error) std::rethrow_exception(shared.error);
}

}  // namespace lemmm::service
