#pragma once
// The Engine: the one library the server, the command line and the Python bindings drive (DESIGN section
// 9, "One engine, many front ends"). It owns the worker pool (and the Ipopt lane), one Data per worker (the
// core's per-frame workspace, built once), the subjects' model cache and the provenance of the model file.
// A decoded request goes in (Request: decodeRequest, decodeParts); its document comes out (JSON, CSV or
// Storage), the same bytes whatever the front end.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lemmm/data.hpp"
#include "lemmm/service/api.hpp"
#include "lemmm/service/model_cache.hpp"
#include "lemmm/service/provenance.hpp"
#include "lemmm/service/response_writer.hpp"
#include "lemmm/service/tables.hpp"
#include "lemmm/service/worker_pool.hpp"

namespace lemmm::service {

// The request's time limit passed before its frames were computed.
class DeadlineExceeded : public std::runtime_error {
 public:
  DeadlineExceeded(std::size_t done, std::size_t total) : std::runtime_error("time limit exceeded"), frames_done(done), frames_total(total) {}
  std::size_t frames_done, frames_total;
};

// The series a response carries (ComputeResult::slots), in response order.
std::vector<SeriesSlot> planSlots(const Model& model, const std::vector<Quantity>& outputs);

// A model file read once: parsed, and its bytes hashed for the documents' provenance (both mains load the
// model with it). Throws ModelError.
struct LoadedModel {
  std::shared_ptr<const Model> model;
  Provenance provenance;
};
LoadedModel loadModelFile(const std::string& path);

struct EngineConfig {
  std::size_t threads = 1;            // workers computing frames
  std::size_t queue_capacity = 4096;  // frame chunks waiting for a worker before QueueFull
  // A lane of one worker of its own for the frames of /forces requests with solver ipopt (serialised by
  // MUMPS's lock anyway), so that they never hold the pool's workers.
  bool ipopt_lane = false;
  std::size_t model_cache_capacity = 32;  // subjects' derived models kept
};

// What a caller wants written of a computed request: the JSON response, or one quantity as a table.
struct DocumentChoice {
  ResponseFormat format = ResponseFormat::Json;
  TableChoice table;  // CSV and Storage
};

// A computed request, ready to be written.
struct Computed {
  Request request;
  ComputeResult result;
  DocumentChoice document;
  [[nodiscard]] std::size_t frames() const noexcept { return result.frames * result.sides.size(); }  // of every side
};

class Engine {
 public:
  // `model` (and `emg`, the normative EMG timing /forces requests with gait events are compared with; may
  // be null) must outlive the Engine. A request for a model with another number of muscles (the tests'
  // tiny models) rebuilds the workspace of each worker that runs it.
  Engine(const Model& model, Provenance provenance, const EngineConfig& config, std::shared_ptr<const EmgTiming> emg = nullptr);
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Resolves the subject's models (the cache), then computes every side's frames on the one pool (a
  // two-leg request costs about twice a one-leg one), each side with its own model. Results are identical
  // whatever the number of threads: each frame is computed independently by the same code, and nothing
  // is accumulated across frames. Throws QueueFull when the pool is saturated and DeadlineExceeded when
  // `deadline` passes before every frame is done (checked before each frame). `progress`, if given, is
  // incremented as each frame completes (live progress: GET /metrics, the command line's counters).
  ComputeResult run(Request& request, std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max(),
                    std::atomic<std::uint64_t>* progress = nullptr);

  // From a decoded request to what is written: the outputs a table needs, then run().
  Computed compute(Request request, const DocumentChoice& document,
                   std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max(),
                   std::atomic<std::uint64_t>* progress = nullptr);
  // The document of a computed request into `sink`: JSON in pieces of about 64 KiB (ResponseAborted if the
  // sink refuses one), a table in one piece. The same bytes for every front end.
  void write(const Computed& computed, const ResponseSink& sink) const;
  [[nodiscard]] std::string document(const Computed& computed) const;  // the same, whole
  // The JSON response's size, estimated before writing it (the server streams the large ones).
  [[nodiscard]] static std::size_t estimatedBytes(const Computed& computed) noexcept;

  [[nodiscard]] const Model& model() const noexcept { return model_; }
  [[nodiscard]] const Provenance& provenance() const noexcept { return provenance_; }
  [[nodiscard]] ModelCache& models() noexcept { return models_; }
  [[nodiscard]] WorkerPool& pool() noexcept { return *pool_.pool; }
  [[nodiscard]] const WorkerPool* ipoptLane() const noexcept { return ipopt_ ? ipopt_->pool.get() : nullptr; }
  // The pool that runs `request`'s frames: the Ipopt lane for solver ipopt (when there is one), else the pool.
  [[nodiscard]] const WorkerPool& poolFor(const Request& request) const noexcept;

 private:
  struct Lane {
    std::unique_ptr<WorkerPool> pool;
    std::vector<std::unique_ptr<Data>> workspaces;  // [worker]; only worker i touches workspaces[i]
  };
  Lane& laneFor(const Request& request);
  const Model& model_;
  const Provenance provenance_;
  Lane pool_;
  std::optional<Lane> ipopt_;
  std::shared_ptr<const EmgTiming> emg_;
  ModelCache models_;
};

}  // namespace lemmm::service
