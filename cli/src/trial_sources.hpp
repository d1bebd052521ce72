#pragma once
// Which trials a command line names, and the files of each: --kinematics/--kinetics, --trial or
// --thesis-input for one trial, or folders, files and glob patterns for a batch, where <name>_ik.mot pairs
// with the <name>_id.sto beside it and <name>.json is a JSON trial (docs/cli.md, "Batches").
#include <string>
#include <vector>

#include "command_line.hpp"

namespace lemmm::cli {

struct TrialSource {
  std::string name;                                // the outputs' base name: walk for walk_ik.mot, trial for trial.json
  std::string kinematics, kinetics, json, thesis;  // paths (empty: not part of this trial)
  std::string problem;                             // non-empty: the trial cannot be run as found (a .mot without its .sto); it fails with this
};

// The trials, sorted by name. Throws UsageError for a path that does not exist, a file that is not a
// trial, a pattern or folder that names no trial, two trials of the same name, or an output that would
// overwrite its trial's own file.
std::vector<TrialSource> findTrials(const CliConfig& config);

}  // namespace lemmm::cli
