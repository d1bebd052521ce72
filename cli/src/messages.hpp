#pragma once
// The lines a batch writes on stderr: a failed trial's problems (with the part, line, column and pointer
// the server's 422 items carry), a trial's warnings, and the summary table at the end.
#include <optional>
#include <string>
#include <vector>

#include "lemmm/service/problems.hpp"
#include "trial_sources.hpp"
#include "lemmm/service/warnings.hpp"

namespace lemmm::cli {

// One line per problem item: "<trial>: error: <file>: <message> (part <part>, pointer <pointer>)" for a
// problem in a file (the message begins with its line and column, as the server's does), or
// "<trial>: error: <file>: <pointer>: <message>" for a JSON trial's or the options' problem.
std::vector<std::string> problemLines(const service::Problem& problem, const TrialSource& trial);

// One line per warning: "<trial>: warning: <code>: <message> (muscle <id>, side <s>, frames 3, 4, ...)".
std::vector<std::string> warningLines(const std::vector<service::Warning>& warnings, const std::string& trial);

struct TrialOutcome {
  std::string name;
  bool ok = false;
  std::string legs;                       // "r", "l" or "r+l"; empty before the trial was decoded
  std::size_t frames = 0;                 // per leg
  std::optional<std::size_t> infeasible;  // frames (of every leg) with status infeasible; forces only
  double seconds = 0.0;                   // reading, computing and writing it
};

// "<name>: 69 frames (r+l), 24 infeasible, 0.84 s" or "<name>: failed, 0.01 s".
std::string outcomeLine(const TrialOutcome& outcome);

// The table: trial, status, legs, frames, infeasible, time; then a line of totals.
std::string summaryTable(const std::vector<TrialOutcome>& outcomes, double wall_seconds, std::size_t jobs, std::size_t threads);

}  // namespace lemmm::cli
