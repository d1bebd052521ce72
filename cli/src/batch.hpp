#pragma once
// Runs the trials of a command line: --jobs of them at once, their frames on one worker pool of --threads
// (the service's Engine), each trial decoded, computed and written exactly as the server
// does it. A trial that fails is reported on stderr and never stops the others.
#include <memory>
#include <vector>

#include "command_line.hpp"
#include "lemmm/service/engine.hpp"
#include "lemmm/emg_timing.hpp"
#include "request_building.hpp"
#include "trial_sources.hpp"

namespace lemmm::cli {

// Runs every trial and prints the summary on stderr. Returns the exit status: 0 when every trial was
// computed and written, 1 when any failed.
int runBatch(const CliConfig& config, const service::LoadedModel& model, std::shared_ptr<const EmgTiming> emg, const TrialOptions& options,
             const std::vector<TrialSource>& trials);

}  // namespace lemmm::cli
