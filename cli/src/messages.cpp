#include "messages.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace lemmm::cli {
namespace {

constexpr std::size_t kFramesListed = 12;  // a warning lists at most this many of its frames

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", s);
  return buf;
}

// The file a problem item is about: its part's file, or the file its pointer reaches into.
std::string fileOf(const service::ProblemItem& item, const TrialSource& t) {
  std::string part = item.part;
  if (part.empty() && item.pointer.size() > 1) part = item.pointer.substr(1, item.pointer.find('/', 1) - 1);
  if (part == "kinematics" && !t.kinematics.empty()) return t.kinematics;
  if (part == "kinetics" && !t.kinetics.empty()) return t.kinetics;
  if (part == "thesis" && !t.thesis.empty()) return t.thesis;
  if (!t.json.empty()) return t.json;
  if (part == "subject") return "--subject";
  if (part == "options" || part == "outputs" || part == "events") return "options";
  return !t.kinematics.empty() ? t.kinematics : t.thesis;  // e.g. the kinetics the trial lacks
}

}  // namespace

std::vector<std::string> problemLines(const service::Problem& problem, const TrialSource& t) {
  std::vector<std::string> lines;
  const std::string head = t.name + ": error: ";
  for (const service::ProblemItem& item : problem.errors) {
    if (!item.part.empty()) {
      std::string where = "part " + item.part;
      if (item.line) where += ", line " + std::to_string(item.line);
      if (item.column) where += ", column " + std::to_string(item.column);
      lines.push_back(head + fileOf(item, t) + ": " + item.message + " (" + where + ", pointer " + item.pointer + ")");
    } else {
      lines.push_back(head + fileOf(item, t) + ": " + (item.pointer.empty() ? "" : item.pointer + ": ") + item.message);
    }
  }
  if (lines.empty()) lines.push_back(head + problem.title + (problem.detail.empty() ? "" : ": " + problem.detail));
  return lines;
}

std::vector<std::string> warningLines(const std::vector<service::Warning>& warnings, const std::string& trial) {
  std::vector<std::string> lines;
  for (const service::Warning& w : warnings) {
    std::string line = trial + ": warning: " + w.code + ": " + w.message;
    std::vector<std::string> about;
    if (!w.muscle.empty()) about.push_back("muscle " + w.muscle);
    if (!w.side.empty()) about.push_back("side " + w.side);
    if (w.has_frames && !w.frames.empty()) {
      std::string f = w.frames.size() == 1 ? "frame " : "frames ";
      for (std::size_t i = 0; i < w.frames.size() && i < kFramesListed; ++i) f += (i ? ", " : "") + std::to_string(w.frames[i]);
      if (w.frames.size() > kFramesListed) f += ", ... (" + std::to_string(w.frames.size()) + " in all)";
      about.push_back(f);
    }
    for (std::size_t i = 0; i < about.size(); ++i) line += (i ? ", " : " (") + about[i] + (i + 1 == about.size() ? ")" : "");
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string outcomeLine(const TrialOutcome& o) {
  if (!o.ok) return o.name + ": failed, " + seconds(o.seconds) + " s";
  std::string s = o.name + ": " + std::to_string(o.frames) + " frames (" + o.legs + ")";
  if (o.infeasible) s += ", " + std::to_string(*o.infeasible) + " infeasible";
  return s + ", " + seconds(o.seconds) + " s";
}

std::string summaryTable(const std::vector<TrialOutcome>& outcomes, double wall_seconds, std::size_t jobs, std::size_t threads) {
  using Row = std::array<std::string, 6>;
  std::vector<Row> rows = {{"trial", "status", "legs", "frames", "infeasible", "time_s"}};
  std::size_t failed = 0;
  for (const TrialOutcome& o : outcomes) {
    failed += o.ok ? 0 : 1;
    rows.push_back({o.name, o.ok ? "ok" : "failed", o.legs.empty() ? "-" : o.legs, o.legs.empty() ? "-" : std::to_string(o.frames),
                    o.ok && o.infeasible ? std::to_string(*o.infeasible) : "-", seconds(o.seconds)});
  }
  std::array<std::size_t, 6> width{};
  for (const Row& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::string out;
  for (const Row& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) {
      const std::string pad(width[c] - r[c].size(), ' ');
      const bool right = c >= 3;  // numbers right-aligned
      out += (c ? "  " : "") + (right ? pad + r[c] : (c + 1 == r.size() ? r[c] : r[c] + pad));
    }
    out += "\n";
  }
  out += std::to_string(outcomes.size()) + (outcomes.size() == 1 ? " trial: " : " trials: ") + std::to_string(outcomes.size() - failed) + " ok, " +
         std::to_string(failed) + " failed; " + seconds(wall_seconds) + " s (--jobs " + std::to_string(jobs) + ", --threads " +
         std::to_string(threads) + ")\n";
  return out;
}

}  // namespace lemmm::cli
