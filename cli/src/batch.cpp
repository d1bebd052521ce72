#include "batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "lemmm/service/engine.hpp"
#include "lemmm/service/warnings.hpp"
#include "messages.hpp"
#include "outputs.hpp"
#include "progress.hpp"

namespace lemmm::cli {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What every runner shares.
struct Batch {
  const CliConfig& config;
  const TrialOptions& options;
  service::Engine& engine;
  Progress& progress;
};

void printAll(Progress& progress, const std::vector<std::string>& lines) {
  for (const std::string& l : lines) progress.print(l);
}

// Decodes, computes and writes one trial, as the server does: decode, then the Engine computes (the
// subject's models, the outputs of the format) and writes.
TrialOutcome runTrial(Batch& b, const TrialSource& t, std::size_t index) {
  const Clock::time_point start = Clock::now();
  TrialOutcome o;
  o.name = t.name;
  Progress::Counters& counters = b.progress.counters(index);
  counters.running.store(true, std::memory_order_relaxed);
  try {
    if (!t.problem.empty()) throw std::runtime_error(t.problem);
    service::Request req = b.options.decode(b.engine.model(), b.config.endpoint, t);
    chooseOutputs(b.config, req);
    counters.total.store(req.trial().time_s.size() * req.sides.size(), std::memory_order_relaxed);
    const service::Computed computed = b.engine.compute(std::move(req), documentChoice(b.config), Clock::time_point::max(), &counters.done);
    const service::ComputeResult& res = computed.result;
    o.frames = res.frames;
    for (const service::SideResult& side : res.sides) o.legs += (o.legs.empty() ? "" : "+") + std::string(sideKey(side.side));
    if (computed.request.endpoint == service::Endpoint::Forces) {
      std::size_t n = 0;
      for (const service::SideResult& side : res.sides)
        n += static_cast<std::size_t>(std::count_if(side.summary.begin(), side.summary.end(),
                                                    [](const service::FrameSummary& s) { return s.status == FrameStatus::Infeasible; }));
      o.infeasible = n;
    }
    if (!b.config.quiet) printAll(b.progress, warningLines(service::collectWarnings(b.engine.model(), computed.request, res), t.name));
    writeOutput(b.config, b.engine, computed, t.name);
    o.ok = true;
  } catch (const service::RequestError& e) {
    printAll(b.progress, problemLines(e.problem(), t));
  } catch (const std::exception& e) {
    b.progress.print(t.name + ": error: " + e.what());
  }
  o.seconds = since(start);
  b.progress.finished(index, o.ok, outcomeLine(o));
  return o;
}

}  // namespace

int runBatch(const CliConfig& c, const service::LoadedModel& model, std::shared_ptr<const EmgTiming> emg, const TrialOptions& options,
             const std::vector<TrialSource>& trials) {
  const Clock::time_point start = Clock::now();
  const std::size_t jobs = std::min(c.jobs, trials.size());
  // Each trial takes up to kChunksPerWorker x threads chunks of the queue at once: room for every job.
  const service::EngineConfig config{c.threads, std::max<std::size_t>(4096, jobs * c.threads * service::kChunksPerWorker)};
  service::Engine engine(*model.model, model.provenance, config, std::move(emg));
  std::vector<TrialOutcome> outcomes(trials.size());
  {
    Progress progress(trials.size(), Progress::styleFor(c.quiet));
    Batch batch{c, options, engine, progress};
    std::atomic<std::size_t> next{0};
    const auto runner = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < trials.size();) outcomes[i] = runTrial(batch, trials[i], i);
    };
    std::vector<std::thread> runners;
    for (std::size_t j = 1; j < jobs; ++j) runners.emplace_back(runner);
    runner();
    for (std::thread& r : runners) r.join();
    progress.stop();
  }
  const std::string table = summaryTable(outcomes, since(start), c.jobs, c.threads);
  std::fwrite(table.data(), 1, table.size(), stderr);
  return std::all_of(outcomes.begin(), outcomes.end(), [](const TrialOutcome& o) { return o.ok; }) ? 0 : 1;
}

}  // namespace lemmm::cli
