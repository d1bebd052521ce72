#pragma once
// The command line of `lemmm` (docs/cli.md): the command (forces, geometry, muscle-state), the trials, the
// request options as flags, the output format and place, and how much runs at once. Parsing only: what
// the values mean is checked by the server's own decoder (request_building.hpp) and negotiation.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lemmm/service/api.hpp"
#include "lemmm/service/tables.hpp"

namespace lemmm::cli {

// A command line that cannot be run: the message is printed with the usage hint, and lemmm exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OutputFormat { Json, Csv, Storage, Thesis };

// One value an option flag puts into the request's options part (the JSON a multipart `options` part
// holds): at `pointer` (e.g. /options/criterion/exponent), a string, a number, a list of numbers or of
// strings, or a boolean.
struct OptionSetting {
  enum class Kind { String, Number, Numbers, Strings, Bool };
  std::string pointer;
  Kind kind = Kind::String;
  std::string text;             // String
  std::vector<double> numbers;  // Number (one), Numbers
  std::vector<std::string> strings;
  bool flag = false;   // Bool
  std::string origin;  // the flag that set it, for messages ("--exponent")
};

struct CliConfig {
  service::Endpoint endpoint = service::Endpoint::Forces;
  // One trial named by its files ...
  std::string kinematics, kinetics, trial_json, thesis_input;
  // ... or a batch: files, folders and glob patterns.
  std::vector<std::string> inputs;
  std::string options_file;             // a JSON object with the keys options, outputs, events, subject
  std::string subject;                  // an OpenSim ScaleSet file, a JSON subject file, or inline JSON ({...})
  std::vector<OptionSetting> settings;  // in command-line order; a later one wins
  OutputFormat format = OutputFormat::Json;
  service::TableChoice table;               // csv and sto: the quantity (and its coordinate or component)
  std::string out_dir;                      // empty: stdout (one trial only)
  std::size_t jobs = 1;                     // trials at once
  std::size_t threads = 1;                  // worker threads shared by every trial (default: hardware threads)
  std::string model_path, emg_timing_path;  // emg_timing_path empty: no EMG comparison
  bool model_given = false, emg_given = false;
  bool quiet = false;  // no progress and no warnings (errors and the summary still)
};

// What the command line asks for: run, or print help or the version and exit 0.
struct Parsed {
  enum class Action { Run, Help, Version } action = Action::Run;
  CliConfig config;
};

// Parses argv. Throws UsageError for an unknown command or flag, a missing or malformed value, or flags
// that contradict each other.
Parsed parseCommandLine(int argc, const char* const* argv);

// The text of --help: every flag, with its value and unit.
std::string helpText();
std::string versionText();

}  // namespace lemmm::cli
