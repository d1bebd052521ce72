#include "trial_sources.hpp"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <system_error>

#include "outputs.hpp"

namespace lemmm::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kIkSuffix = "_ik.mot", kIdSuffix = "_id.sto", kJsonSuffix = ".json";

bool endsWith(std::string_view s, std::string_view end) { return s.size() > end.size() && s.substr(s.size() - end.size()) == end; }

std::string stem(const std::string& path, std::string_view suffix) {
  const std::string file = fs::path(path).filename().string();
  if (endsWith(file, suffix)) return file.substr(0, file.size() - suffix.size());
  return fs::path(path).stem().string();
}

// The trials of a batch, keyed by their folder and name, as the files are found.
class Collector {
 public:
  explicit Collector(service::Endpoint endpoint) : endpoint_(endpoint) {}

  // A file of a trial; false if its name says no trial (<name>_ik.mot, <name>_id.sto, <name>.json).
  bool add(const fs::path& file) {
    const std::string f = file.filename().string();
    std::string TrialSource::*slot = nullptr;
    std::string_view suffix;
    if (endsWith(f, kIkSuffix))
      slot = &TrialSource::kinematics, suffix = kIkSuffix;
    else if (endsWith(f, kIdSuffix))
      slot = &TrialSource::kinetics, suffix = kIdSuffix;
    else if (endsWith(f, kJsonSuffix))
      slot = &TrialSource::json, suffix = kJsonSuffix;
    else
      return false;
    const std::string name = f.substr(0, f.size() - suffix.size());
    // A JSON trial and a pair of the same name in one folder are two trials (their names then collide).
    const std::string key = (file.parent_path() / name).lexically_normal().string() + (slot == &TrialSource::json ? "\x01json" : "");
    TrialSource& t = found_[key];
    t.name = name;
    t.*slot = file.string();
    return true;
  }

  // A folder: its trial files (not its subfolders).
  void addFolder(const fs::path& dir, const std::string& arg) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec)) files.push_back(it->path());
    if (ec) throw UsageError(arg + ": cannot read the folder: " + ec.message());
    std::sort(files.begin(), files.end());
    std::size_t n = 0;
    for (const fs::path& f : files) n += add(f) ? 1 : 0;
    if (n == 0) throw UsageError(arg + ": no trial in this folder (<name>_ik.mot with <name>_id.sto, or <name>.json)");
  }

  std::vector<TrialSource> trials() {
    std::vector<TrialSource> out;
    for (auto& [key, t] : found_) {
      if (!t.json.empty()) {
        // a JSON trial
      } else if (t.kinematics.empty()) {
        t.problem = "no kinematics file " + t.name + std::string(kIkSuffix) + " beside " + t.kinetics;
      } else if (t.kinetics.empty() && endpoint_ == service::Endpoint::Forces) {
        t.problem = "no kinetics file " + t.name + std::string(kIdSuffix) + " beside " + t.kinematics + " (forces needs the joint torques)";
      }
      out.push_back(std::move(t));
    }
    return out;
  }

 private:
  service::Endpoint endpoint_;
  std::map<std::string, TrialSource> found_;
};

bool isPattern(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> expand(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  if (out.empty()) throw UsageError(pattern + ": no file matches this pattern");
  return out;
}

void addPath(Collector& c, const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) return c.addFolder(path, path);
  if (!fs::exists(st)) throw UsageError(path + ": no such file or folder");
  if (!c.add(path))
    throw UsageError(path +
                     ": not a trial file: lemmm reads <name>_ik.mot (with <name>_id.sto beside it), <name>_id.sto or <name>.json; "
                     "use --kinematics, --trial or --thesis-input for other names");
}

TrialSource single(const CliConfig& c) {
  TrialSource t;
  t.kinematics = c.kinematics;
  t.kinetics = c.kinetics;
  t.json = c.trial_json;
  t.thesis = c.thesis_input;
  t.name = !t.kinematics.empty() ? stem(t.kinematics, kIkSuffix) : !t.json.empty() ? stem(t.json, kJsonSuffix) : stem(t.thesis, ".txt");
  for (const std::string* f : {&t.kinematics, &t.kinetics, &t.json, &t.thesis})
    if (!f->empty() && !fs::is_regular_file(*f)) throw UsageError(*f + ": no such file");
  return t;
}

// Two trials may not write the same output, nor an output its own input.
void checkOutputs(const CliConfig& c, const std::vector<TrialSource>& trials) {
  for (std::size_t i = 1; i < trials.size(); ++i)
    if (trials[i].name == trials[i - 1].name)
      throw UsageError("two trials are named " + trials[i].name + " (" +
                       (trials[i - 1].json.empty() ? trials[i - 1].kinematics + trials[i - 1].kinetics : trials[i - 1].json) + ", " +
                       (trials[i].json.empty() ? trials[i].kinematics + trials[i].kinetics : trials[i].json) +
                       "): their results would overwrite each other; rename one");
  if (c.out_dir.empty()) {
    if (trials.size() > 1) throw UsageError(std::to_string(trials.size()) + " trials: give --out DIR for their results (stdout holds one)");
    return;
  }
  for (const TrialSource& t : trials) {
    const fs::path out = outputPath(c, t.name);
    for (const std::string* f : {&t.kinematics, &t.kinetics, &t.json, &t.thesis}) {
      std::error_code ec;
      if (!f->empty() && fs::equivalent(out, *f, ec)) throw UsageError(out.string() + " would overwrite the trial's own file: choose another --out");
    }
  }
}

}  // namespace

std::vector<TrialSource> findTrials(const CliConfig& c) {
  std::vector<TrialSource> trials;
  if (c.inputs.empty()) {
    trials.push_back(single(c));
  } else {
    Collector collector(c.endpoint);
    for (const std::string& arg : c.inputs) {
      std::error_code ec;
      if (isPattern(arg) && !fs::exists(arg, ec)) {
        std::size_t n = 0;  // a pattern names files: the folders it matches are passed over
        for (const std::string& p : expand(arg))
          if (!fs::is_directory(p, ec) && collector.add(p)) ++n;
        if (n == 0) throw UsageError(arg + ": the pattern names no trial file (<name>_ik.mot, <name>_id.sto, <name>.json)");
      } else {
        addPath(collector, arg);
      }
    }
    trials = collector.trials();
  }
  std::stable_sort(trials.begin(), trials.end(), [](const TrialSource& a, const TrialSource& b) { return a.name < b.name; });
  checkOutputs(c, trials);
  return trials;
}

}  // namespace lemmm::cli
