#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace lemmm::cli {
namespace {

constexpr int kBarWidth = 24;
constexpr auto kRedrawEvery = std::chrono::milliseconds(100);

void put(const std::string& s) {
  std::fwrite(s.data(), 1, s.size(), stderr);
  std::fflush(stderr);
}

}  // namespace

Progress::Style Progress::styleFor(bool quiet) {
  if (quiet) return Style::Silent;
  return ::isatty(STDERR_FILENO) ? Style::Bar : Style::Lines;
}

Progress::Progress(std::size_t trials, Style style) : trials_(trials), style_(style), counters_(new Counters[trials]) {
  if (style_ != Style::Bar) return;
  redraw_ = std::thread([this] {
    std::unique_lock lock(mu_);
    while (!stopping_) {
      drawLocked();
      cv_.wait_for(lock, kRedrawEvery);
    }
  });
}

Progress::~Progress() { stop(); }

void Progress::stop() {
  {
    std::lock_guard lock(mu_);
    if (stopping_) return;
    stopping_ = true;
    clearLocked();
  }
  cv_.notify_all();
  if (redraw_.joinable()) redraw_.join();
}

void Progress::clearLocked() {
  if (drawn_) put("\r\033[K");
  drawn_ = false;
}

void Progress::drawLocked() {
  double units = static_cast<double>(finished_);
  std::uint64_t frames = 0;
  std::size_t running = 0;
  for (std::size_t i = 0; i < trials_; ++i) {
    const Counters& c = counters_[i];
    const std::uint64_t done = c.done.load(std::memory_order_relaxed), total = c.total.load(std::memory_order_relaxed);
    frames += done;
    if (c.running.load(std::memory_order_relaxed)) {
      ++running;
      if (total > 0) units += static_cast<double>(done) / static_cast<double>(total);
    }
  }
  const int filled = trials_ ? static_cast<int>(kBarWidth * units / static_cast<double>(trials_)) : kBarWidth;
  const auto secs = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() - start_).count();
  char tail[160];
  std::snprintf(tail, sizeof tail, "] %zu/%zu trials (%zu running, %zu failed), %llu frames, %lld:%02lld", finished_, trials_, running, failed_,
                static_cast<unsigned long long>(frames), static_cast<long long>(secs / 60), static_cast<long long>(secs % 60));
  put("\r\033[K[" + std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(kBarWidth - filled), '-') + tail);
  drawn_ = true;
}

void Progress::print(const std::string& line) {
  std::lock_guard lock(mu_);
  clearLocked();
  put(line + "\n");
  if (style_ == Style::Bar && !stopping_) drawLocked();
}

void Progress::finished(std::size_t trial, bool ok, const std::string& line) {
  std::lock_guard lock(mu_);
  counters_[trial].running.store(false, std::memory_order_relaxed);
  ++finished_;
  if (!ok) ++failed_;
  if (style_ == Style::Lines)
    put(line + "\n");
  else if (style_ == Style::Bar && !stopping_)
    drawLocked();
}

}  // namespace lemmm::cli
