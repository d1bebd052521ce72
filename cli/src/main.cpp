// lemmm: the batch command line (docs/cli.md). The same decoding, computing and writing as lemmm-server
// (the service's Engine), for one trial or a folder of them.
#include <cstdio>
#include <exception>
#include <string>

#include "batch.hpp"
#include "command_line.hpp"
#include "lemmm/errors.hpp"
#include "lemmm/model_io.hpp"
#include "request_building.hpp"
#include "trial_sources.hpp"

namespace {

constexpr int kUsageStatus = 2;

int usageError(const std::string& message) {
  std::fprintf(stderr, "lemmm: %s\n(lemmm --help lists every flag)\n", message.c_str());
  return kUsageStatus;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lemmm::cli;
  try {
    const Parsed parsed = parseCommandLine(argc, argv);
    if (parsed.action == Parsed::Action::Help) return std::fputs(helpText().c_str(), stdout) < 0 ? 1 : 0;
    if (parsed.action == Parsed::Action::Version) return std::fputs(versionText().c_str(), stdout) < 0 ? 1 : 0;
    const CliConfig& c = parsed.config;
    const std::vector<TrialSource> trials = findTrials(c);
    lemmm::service::LoadedModel model;
    std::shared_ptr<const lemmm::EmgTiming> emg;
    try {
      // The model file is read once: parsed and hashed for the outputs' meta, as the server does.
      model = lemmm::service::loadModelFile(c.model_path);
      if (!c.emg_timing_path.empty()) emg = lemmm::loadEmgTiming(c.emg_timing_path);
    } catch (const lemmm::ModelError& e) {
      const std::string what = model.model ? "EMG timing " + c.emg_timing_path : "model " + c.model_path;
      if ((model.model ? c.emg_given : c.model_given)) return usageError("cannot load the " + what + ": " + e.what());
      std::fprintf(stderr, "lemmm: cannot load the bundled %s: %s\n", what.c_str(), e.what());
      return 1;
    }
    TrialOptions options(c);
    options.prepare(c.endpoint);
    return runBatch(c, model, std::move(emg), options, trials);
  } catch (const UsageError& e) {
    return usageError(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lemmm: %s\n", e.what());
    return 1;
  }
}
