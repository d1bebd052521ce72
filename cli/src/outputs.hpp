#pragma once
// Where and how a computed trial is written: the Engine's document (the server's JSON response, or one
// quantity as CSV or OpenSim Storage), or the thesis' 16 output files as CSV (writeThesisOutputCsv), into
// --out or to stdout.
#include <filesystem>
#include <string>

#include "command_line.hpp"
#include "lemmm/service/engine.hpp"

namespace lemmm::cli {

// The quantities of the thesis' files that the command computes (--format thesis); a table's one quantity
// is set by Engine::compute, JSON keeps the request's own.
void chooseOutputs(const CliConfig& config, service::Request& request);
// What the Engine writes for the chosen format: JSON (and the thesis' files, written here from the
// result), or the table of --quantity.
service::DocumentChoice documentChoice(const CliConfig& config);

// In --out: <name>.json, <name>_<quantity>[_<coordinate|component>].csv|.sto, or the folder <name>/.
std::filesystem::path outputPath(const CliConfig& config, const std::string& name);

// Writes the result to outputPath (each file whole or not at all: written beside it, then renamed), or to
// stdout without --out. Throws std::runtime_error when a file cannot be written.
void writeOutput(const CliConfig& config, const service::Engine& engine, const service::Computed& computed, const std::string& name);

}  // namespace lemmm::cli
