#include "lemmm/service/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <numeric>
#include <set>
#include <thread>

namespace lemmm::service {
namespace {

TEST(WorkerPool, ParallelForCoversEveryIndexExactlyOnce) {
  WorkerPool pool(3, 256);
  for (std::size_t n : {1u, 2u, 7u, 69u, 1000u}) {
    std::vector<std::atomic<int>> hits(n);
    pool.parallelFor(n, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1);
    });
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i].load(), 1) << n << " " << i;
  }
  pool.parallelFor(0, [](std::size_t, std::size_t) { FAIL(); });
}

TEST(WorkerPool, UsesSeveralThreads) {
  WorkerPool pool(4, 256);
  std::mutex mu;
  std::set<std::thread::id> ids;
  pool.parallelFor(64, [&](std::size_t, std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::lock_guard<std::mutex> lock(mu);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_GT(ids.size(), 1u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 0u);  // the caller only waits
}

TEST(WorkerPool, RethrowsTheFirstExceptionAfterAllChunksFinish) {
  WorkerPool pool(2, 64);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.parallelFor(20,
                                [&](std::size_t b, std::size_t) {
                                  ran.fetch_add(1);
                                  if (b == 0) throw std::runtime_error("boom");
                                }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 7);  // min(20, 2 * 4) = 8 chunks of ceil(20 / 8) = 3 frames: 7 chunks, all ran
  std::atomic<int> after{0};
  pool.parallelFor(4, [&](std::size_t b, std::size_t e) { after.fetch_add(static_cast<int>(e - b)); });
  EXPECT_EQ(after.load(), 4);  // still usable
}

TEST(WorkerPool, ABoundedQueueRefusesWorkWhenFull) {
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<bool> started{false};
  WorkerPool pool(1, 2);  // declared last: joined before the objects its task uses are destroyed
  ASSERT_TRUE(pool.trySubmit([gate, &started] {
    started = true;
    gate.wait();
  }));  // gate by value: it outlives this scope in the task
  while (!started) std::this_thread::yield();
  EXPECT_TRUE(pool.trySubmit([] {}));
  EXPECT_TRUE(pool.trySubmit([] {}));
  EXPECT_FALSE(pool.trySubmit([] {}));  // two waiting: full
  EXPECT_THROW(pool.parallelFor(3, [](std::size_t, std::size_t) {}), QueueFull);
  release.set_value();
}

TEST(WorkerPool, ServesConcurrentCallers) {
  WorkerPool pool(2, 1024);
  std::vector<std::thread> callers;
  std::atomic<long> total{0};
  for (int c = 0; c < 8; ++c)
    callers.emplace_back([&] {
      for (int r = 0; r < 20; ++r) pool.parallelFor(50, [&](std::size_t b, std::size_t e) { total.fetch_add(static_cast<long>(e - b)); });
    });
  for (auto& t : callers) t.join();
  EXPECT_EQ(total.load(), 8L * 20 * 50);
}

TEST(WorkerPool, RejectsDegenerateSizes) {
  EXPECT_THROW(WorkerPool(0, 8), std::invalid_argument);
  EXPECT_THROW(WorkerPool(1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace lemmm::service
