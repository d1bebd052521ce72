// Google Benchmarks of a compute request without HTTP: what serveCompute (server/src/http_routes.cpp) does
// between reading the body and sending the answer — decode, resolve the subject's model (ModelCache),
// compute on the worker pool, encode the JSON — for bodies of the bundled trial's size:
//   OneLeg        data/trials/winter_gait.json as it is (69 frames, unsuffixed: the right leg);
//   TwoLegs       the same frames as _r and _l series, the left leg half a cycle later (issue 12: within 2.2x);
//   CachedSubject OneLeg with the non-uniform ScaleSet of tests/data/opensim, whose model the first request
//                 builds and every later one takes from the cache (issue 13: within 5 % of OneLeg);
//   NewSubject    a subject never seen before on every request (a cache of one, alternating two subjects).
// Process CPU time (the caller and the pool's two workers) is the figure on a shared machine:
//   build/release/bench/lemmm_bench_service --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "lemmm/model_io.hpp"
#include "lemmm/service/model_cache.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "lemmm/service/response_writer.hpp"
#include "lemmm/service/engine.hpp"

namespace lemmm::service {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Bodies {
  std::string one_leg, two_legs, subject, subject_b;
  Bodies() {
    one_leg = readText(std::string(LEMMM_DATA_DIR) + "/trials/winter_gait.json");
    const nlohmann::json t = nlohmann::json::parse(one_leg);
    nlohmann::json two = t;
    const std::size_t n = t["time"].size();
    for (const char* block : {"coordinates", "speeds", "torques"}) {
      if (!t.contains(block)) continue;
      two[block] = nlohmann::json::object();
      for (const auto& [c, s] : t[block].items()) {
        nlohmann::json left = nlohmann::json::array();
        for (std::size_t i = 0; i < n; ++i) left.push_back(s[(i + n / 2) % n]);
        two[block][c + "_r"] = s;
        two[block][c + "_l"] = left;
      }
    }
    two_legs = two.dump();
    nlohmann::json sub = t;
    sub["subject"] = {{"scale_set", readText(std::string(LEMMM_SOURCE_DIR) + "/tests/data/opensim/subject01_scaleSet_applied.xml")}};
    subject = sub.dump();
    sub["subject"] = {{"height_m", 1.62}};
    subject_b = sub.dump();
  }
};

struct Fixture {
  std::shared_ptr<const Model> model = loadModel(defaultModelPath());
  Bodies bodies;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// One request through decode, then the Engine (resolve, compute, write); returns the response's size.
std::size_t serve(const Model& model, Engine& engine, const std::string& body) {
  const Computed c = engine.compute(decodeRequest(model, Endpoint::Forces, body), {});
  return engine.document(c).size();
}

void run(benchmark::State& state, const std::string& body, std::size_t cache_capacity = 32, const std::string* other = nullptr) {
  Fixture& f = fixture();
  Engine engine(*f.model, {}, {.threads = 2, .queue_capacity = 64, .ipopt_lane = false, .model_cache_capacity = cache_capacity});
  const auto serve = [&](const std::string& b) { return service::serve(*f.model, engine, b); };
  (void)serve(body);  // the first request builds a subject's model (and warms everything)
  std::size_t bytes = 0;
  bool flip = false;
  for (auto _ : state) {
    bytes = serve(other && (flip = !flip) ? *other : body);
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["response_bytes"] = static_cast<double>(bytes);
}

void BM_OneLeg(benchmark::State& s) { run(s, fixture().bodies.one_leg); }
void BM_TwoLegs(benchmark::State& s) { run(s, fixture().bodies.two_legs); }
void BM_CachedSubject(benchmark::State& s) { run(s, fixture().bodies.subject); }
void BM_NewSubject(benchmark::State& s) { run(s, fixture().bodies.subject, 1, &fixture().bodies.subject_b); }
BENCHMARK(BM_OneLeg)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_TwoLegs)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_CachedSubject)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_NewSubject)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace lemmm::service

BENCHMARK_MAIN();
