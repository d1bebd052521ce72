#include "command_line.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <thread>

#include "lemmm/emg_timing.hpp"
#include "lemmm/model_io.hpp"
#include "lemmm/service/provenance.hpp"

namespace lemmm::cli {
namespace {

using service::Endpoint;
using Kind = OptionSetting::Kind;

// ---- values ----------------------------------------------------------------------------------------------
[[noreturn]] void badValue(const std::string& flag, const std::string& value, const std::string& why) {
  throw UsageError(flag + ": bad value \"" + value + "\": " + why);
}

double number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end || errno == ERANGE || !std::isfinite(v)) badValue(flag, text, "not a finite number");
  return v;
}

std::size_t count(const std::string& flag, const std::string& text, std::size_t min, std::size_t max) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end || errno || text[0] == '-' || v < min || v > max)
    badValue(flag, text, "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  return static_cast<std::size_t>(v);
}

std::vector<std::string> commaList(const std::string& flag, const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t comma = text.find(',', at);
    out.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (out.back().empty()) badValue(flag, text, "an empty item in a comma-separated list");
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

std::string oneOf(const std::string& flag, const std::string& text, std::initializer_list<const char*> choices) {
  std::string names;
  for (const char* c : choices) {
    if (text == c) return text;
    names += (names.empty() ? "" : ", ") + std::string(c);
  }
  badValue(flag, text, "must be one of " + names);
}

void set(CliConfig& c, OptionSetting s) { c.settings.push_back(std::move(s)); }
OptionSetting setting(std::string pointer, Kind kind, const std::string& origin) {
  OptionSetting s;
  s.pointer = std::move(pointer);
  s.kind = kind;
  s.origin = origin;
  return s;
}

// ---- the flags -------------------------------------------------------------------------------------------
struct Flag {
  std::string name;   // without "--"
  char shortName;     // 0: none
  const char* value;  // the value's placeholder; nullptr: the flag takes none
  std::string help;
  std::function<void(CliConfig&, const std::string& flag, const std::string& value)> apply;
};
struct FlagGroup {
  const char* title;
  std::vector<Flag> flags;
};

// Sets a string field of the config.
auto path(std::string CliConfig::*field) {
  return [field](CliConfig& c, const std::string& flag, const std::string& v) {
    if (v.empty()) badValue(flag, v, "an empty path");
    c.*field = v;
  };
}
// An option of the request's options part, with a value of one of `choices` (checked by the decoder).
auto word(const char* pointer) {
  return [pointer](CliConfig& c, const std::string& flag, const std::string& v) {
    OptionSetting s = setting(pointer, Kind::String, flag);
    s.text = v;
    set(c, std::move(s));
  };
}
auto times(std::string pointer) {
  return [pointer](CliConfig& c, const std::string& flag, const std::string& v) {
    OptionSetting s = setting(pointer, Kind::Numbers, flag);
    for (const std::string& t : commaList(flag, v)) s.numbers.push_back(number(flag, t));
    set(c, std::move(s));
  };
}

std::vector<FlagGroup> flagGroups() {
  std::vector<FlagGroup> g;
  g.push_back({"Trials (one trial by its files, or TRIAL... for a batch)",
               {
                   {"kinematics", 0, "FILE", "OpenSim IK .mot (or any Storage file of coordinates; degrees or rad as its inDegrees says)",
                    path(&CliConfig::kinematics)},
                   {"kinetics", 0, "FILE", "OpenSim ID .sto of <coordinate>_moment columns, N m (forces needs it)", path(&CliConfig::kinetics)},
                   {"trial", 0, "FILE", "a JSON trial, the body POST /forces takes (docs/api.md)", path(&CliConfig::trial_json)},
                   {"thesis-input", 0, "FILE", "the thesis' Appendix H input file (rad, rad/s, N m, s)", path(&CliConfig::thesis_input)},
               }});
  std::vector<Flag> opt = {
      {"options", 0, "FILE",
       "JSON object with the keys options, outputs, events, subject (the multipart options part); "
       "the flags below override its values",
       path(&CliConfig::options_file)},
      {"criterion", 0, "TYPE", "activation (sum (F/F^dyn)^p, default), stress (sum (F/F_o^M)^p) or minmax", word("/options/criterion/type")},
      {"exponent", 0, "P", "the criterion's exponent p, 1 to 10, dimensionless (default 2)",
       [](CliConfig& c, const std::string& flag, const std::string& v) {
         OptionSetting s = setting("/options/criterion/exponent", Kind::Number, flag);
         s.numbers = {number(flag, v)};
         set(c, std::move(s));
       }},
      {"solver", 0, "NAME", "dual_newton (default) or ipopt (the reference solver; one frame at a time)", word("/options/solver")},
      {"reserves", 0, nullptr, "add a reserve torque actuator to every constrained coordinate",
       [](CliConfig& c, const std::string& flag, const std::string&) {
         OptionSetting s = setting("/options/reserves/enabled", Kind::Bool, flag);
         s.flag = true;
         set(c, std::move(s));
       }},
      {"no-reserves", 0, nullptr, "no reserve actuators (the default)",
       [](CliConfig& c, const std::string& flag, const std::string&) {
         OptionSetting s = setting("/options/reserves/enabled", Kind::Bool, flag);
         set(c, std::move(s));
       }},
      {"reserve-torque", 0, "NM", "the reserves' optimal torque, N m, 0.001 to 10000 (default 1; implies --reserves)",
       [](CliConfig& c, const std::string& flag, const std::string& v) {
         OptionSetting s = setting("/options/reserves/optimal_torque_Nm", Kind::Number, flag);
         s.numbers = {number(flag, v)};
         set(c, std::move(s));
       }},
      {"outputs", 0, "LIST",
       "comma-separated quantities the JSON carries (default: dynamic_force,force,activation for forces, "
       "everything the command computes otherwise)",
       [](CliConfig& c, const std::string& flag, const std::string& v) {
         OptionSetting s = setting("/outputs", Kind::Strings, flag);
         s.strings = commaList(flag, v);
         set(c, std::move(s));
       }},
      {"subject", 0, "FILE|JSON",
       "scale the model: an OpenSim ScaleSet file, a JSON subject file, or inline JSON such as "
       "'{\"height_m\": 1.62}' (m, kg)",
       path(&CliConfig::subject)},
  };
  for (const char* side : {"", "-r", "-l"}) {
    const std::string suffix = side[0] ? std::string("_") + (side + 1) : "";
    const char* leg = side[0] == 0 ? "" : (side[1] == 'r' ? " of the right leg (OpenSim _r names)" : " of the left leg (OpenSim _l names)");
    opt.push_back({std::string("heel-strike") + side, 0, "TIMES",
                   std::string("heel strikes") + leg + ", s, comma-separated (at least two): gait-cycle percent, EMG timing",
                   times("/events/heel_strike" + suffix)});
    opt.push_back({std::string("toe-off") + side, 0, "TIMES", std::string("toe-offs") + leg + ", s, comma-separated: stance and swing",
                   times("/events/toe_off" + suffix)});
  }
  g.push_back({"Request options (as POST /forces' options, outputs, events and subject)", std::move(opt)});
  g.push_back(
      {"Output",
       {
           {"format", 0, "FORMAT",
            "json (default: the server's response), csv or sto (one quantity, OpenSim Storage), or thesis "
            "(the thesis' 16 output files as CSV, in a folder per trial; needs --out)",
            [](CliConfig& c, const std::string& flag, const std::string& v) {
              const std::string f = oneOf(flag, v, {"json", "csv", "sto", "thesis"});
              c.format = f == "json"  ? OutputFormat::Json
                         : f == "csv" ? OutputFormat::Csv
                         : f == "sto" ? OutputFormat::Storage
                                      : OutputFormat::Thesis;
            }},
           {"quantity", 0, "NAME", "csv and sto: the quantity (default force for forces, mt_length for geometry, static_force for muscle-state)",
            [](CliConfig&, const std::string&, const std::string&) {}},
           {"coordinate", 0, "NAME", "csv and sto of moment_arms: the coordinate (e.g. knee_angle)",
            [](CliConfig&, const std::string&, const std::string&) {}},
           {"component", 0, "NAME", "csv and sto of moment_vectors: hip_x, hip_y, hip_z, knee_z, ankle_z or subtalar_x",
            [](CliConfig&, const std::string&, const std::string&) {}},
           {"out", 'o', "DIR",
            "write <name>.json, <name>_<quantity>.csv|.sto or the folder <name>/ here (created if missing); "
            "without it one trial's result goes to stdout",
            path(&CliConfig::out_dir)},
       }});
  g.push_back({"Running",
               {
                   {"jobs", 'j', "N", "trials computed at once (default 1); they share the --threads workers",
                    [](CliConfig& c, const std::string& flag, const std::string& v) { c.jobs = count(flag, v, 1, 256); }},
                   {"threads", 0, "N", "worker threads computing the frames of every trial (default: hardware threads)",
                    [](CliConfig& c, const std::string& flag, const std::string& v) { c.threads = count(flag, v, 1, 1024); }},
                   {"model", 0, "FILE", "the model (default: the bundled data/models/lemmm.json)",
                    [](CliConfig& c, const std::string& flag, const std::string& v) {
                      path (&CliConfig::model_path)(c, flag, v);
                      c.model_given = true;
                    }},
                   {"emg-timing", 0, "FILE",
                    "normative EMG timing forces with heel strikes compares with (default: the bundled Perry 1992 "
                    "table; none: no comparison)",
                    [](CliConfig& c, const std::string& flag, const std::string& v) {
                      path (&CliConfig::emg_timing_path)(c, flag, v);
                      if (v == "none") c.emg_timing_path.clear();
                      c.emg_given = true;
                    }},
                   {"quiet", 'q', nullptr, "no progress and no warnings on stderr (errors and the summary still)",
                    [](CliConfig& c, const std::string&, const std::string&) { c.quiet = true; }},
                   {"help", 'h', nullptr, "this text", [](CliConfig&, const std::string&, const std::string&) {}},
                   {"version", 0, nullptr, "lemmm's version", [](CliConfig&, const std::string&, const std::string&) {}},
               }});
  return g;
}

const Flag* findFlag(const std::vector<FlagGroup>& groups, const std::string& arg) {
  for (const FlagGroup& g : groups)
    for (const Flag& f : g.flags)
      if (arg == "--" + f.name || (f.shortName && arg == std::string{'-', f.shortName})) return &f;
  return nullptr;
}

// The format, quantity, coordinate and component, checked as the server checks ?format=&quantity=...
void chooseTable(CliConfig& c, const std::string& quantity, const std::string& coordinate, const std::string& component) {
  if (c.format == OutputFormat::Json || c.format == OutputFormat::Thesis) {
    if (!quantity.empty() || !coordinate.empty() || !component.empty())
      throw UsageError(std::string(!quantity.empty()     ? "--quantity"
                                   : !coordinate.empty() ? "--coordinate"
                                                         : "--component") +
                       " applies to --format csv and sto only");
    return;
  }
  const service::ParameterNames flagNames{[](std::string_view p) { return "--" + std::string(p); },
                                          [](std::string_view p) { return "--" + std::string(p); }};
  try {
    c.table = service::parseTableChoice(c.endpoint, {quantity, coordinate, component}, flagNames);
  } catch (const service::RequestError& e) {
    throw UsageError(e.problem().errors.empty() ? e.problem().detail : e.problem().errors.front().message);
  }
}

void checkCombinations(const CliConfig& c) {
  const bool single = !c.kinematics.empty() || !c.kinetics.empty() || !c.trial_json.empty() || !c.thesis_input.empty();
  if (single && !c.inputs.empty())
    throw UsageError("give one trial by --kinematics/--kinetics, --trial or --thesis-input, or TRIAL... for a batch, not both");
  if (!single && c.inputs.empty())
    throw UsageError("no trial: give --kinematics FILE (--kinetics FILE), --trial FILE, --thesis-input FILE or TRIAL...");
  const int kinds = (!c.kinematics.empty() || !c.kinetics.empty()) + !c.trial_json.empty() + !c.thesis_input.empty();
  if (kinds > 1) throw UsageError("--kinematics/--kinetics, --trial and --thesis-input name one trial each: give one of them");
  if (!c.kinetics.empty() && c.kinematics.empty()) throw UsageError("--kinetics needs --kinematics");
  if (c.format == OutputFormat::Thesis && c.out_dir.empty()) throw UsageError("--format thesis writes a folder per trial: give --out DIR");
  if (c.format != OutputFormat::Json)
    for (const OptionSetting& s : c.settings)
      if (s.pointer == "/outputs") throw UsageError("--outputs applies to --format json (csv and sto carry --quantity, thesis its 16 files)");
}

}  // namespace

Parsed parseCommandLine(int argc, const char* const* argv) {
  Parsed p;
  CliConfig& c = p.config;
  const unsigned hw = std::thread::hardware_concurrency();
  c.threads = hw > 0 ? hw : 1;
  c.model_path = defaultModelPath();
  c.emg_timing_path = defaultEmgTimingPath();
  const std::vector<FlagGroup> groups = flagGroups();
  std::string quantity, coordinate, component;
  bool haveCommand = false;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    bool inlineValue = false;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      inlineValue = true;
    }
    if (arg.size() < 2 || arg[0] != '-') {
      if (haveCommand) {
        c.inputs.push_back(arg);
      } else {
        if (arg == "forces")
          c.endpoint = Endpoint::Forces;
        else if (arg == "geometry")
          c.endpoint = Endpoint::Geometry;
        else if (arg == "muscle-state")
          c.endpoint = Endpoint::MuscleState;
        else
          throw UsageError("unknown command \"" + arg + "\": lemmm runs forces, geometry or muscle-state");
        haveCommand = true;
      }
      continue;
    }
    if (arg == "--") {
      for (++i; i < argc; ++i) c.inputs.emplace_back(argv[i]);
      break;
    }
    const Flag* f = findFlag(groups, arg);
    if (!f) throw UsageError("unknown flag " + arg);
    const std::string name = "--" + f->name;
    if (name == "--help") p.action = Parsed::Action::Help;
    if (name == "--version" && p.action != Parsed::Action::Help) p.action = Parsed::Action::Version;
    if (f->value && !inlineValue) {
      if (i + 1 >= argc) throw UsageError(name + " needs a value (" + f->value + ")");
      value = argv[++i];
    } else if (!f->value && inlineValue) {
      throw UsageError(name + " takes no value");
    }
    if (name == "--quantity") quantity = value;
    if (name == "--coordinate") coordinate = value;
    if (name == "--component") component = value;
    f->apply(c, name, value);
  }
  if (p.action != Parsed::Action::Run) return p;
  if (!haveCommand) throw UsageError("no command: lemmm forces|geometry|muscle-state ...");
  chooseTable(c, quantity, coordinate, component);
  checkCombinations(c);
  return p;
}

namespace {

// The help's text columns: flags, then their descriptions wrapped at kHelpWidth.
constexpr std::size_t kHelpIndent = 30, kHelpWidth = 110;

std::string wrap(const std::string& text) {
  std::string out, line;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find(' ', at);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(at, end - at);
    if (!line.empty() && kHelpIndent + line.size() + 1 + word.size() > kHelpWidth) {
      out += line + "\n" + std::string(kHelpIndent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    at = end + 1;
  }
  return out + line;
}

}  // namespace

std::string helpText() {
  std::string s =
      "usage: lemmm forces|geometry|muscle-state [FLAG]... [TRIAL]...\n"
      "\n"
      "Computes a trial as the server's POST /forces, /geometry or /muscle-state does (the same decoder, pipeline\n"
      "and writers), for one trial or a batch. TRIAL is a folder, a file or a glob pattern: <name>_ik.mot pairs with\n"
      "<name>_id.sto beside it, <name>.json is a JSON trial. Exit status: 0 every trial done, 1 a trial failed (the\n"
      "others are still done), 2 a bad command line. docs/cli.md has the details.\n"
      "\n"
      "examples:\n"
      "  lemmm forces --kinematics walk_ik.mot --kinetics walk_id.sto > walk.json\n"
      "  lemmm forces --trial trial.json --format csv --quantity activation\n"
      "  lemmm forces trials/ --out results/ --jobs 2 --criterion activation --exponent 3\n";
  for (const FlagGroup& g : flagGroups()) {
    s += std::string("\n") + g.title + ":\n";
    for (const Flag& f : g.flags) {
      std::string left = "  " + (f.shortName ? std::string{'-', f.shortName} + ", " : "    ");
      left += "--" + f.name + (f.value ? std::string(" ") + f.value : "");
      s += left + std::string(left.size() < kHelpIndent ? kHelpIndent - left.size() : 1, ' ') + wrap(f.help) + "\n";
    }
  }
  return s;
}

// The same build facts as lemmm-server --version (service/src/provenance.cpp).
std::string versionText() { return service::versionText("lemmm") + "\n"; }

}  // namespace lemmm::cli
