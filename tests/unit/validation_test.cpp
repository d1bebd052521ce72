// The thesis' Chapter 5 claims (Figures 5.4-5.12) on the bundled trial, under one criterion, against the
// verdicts recorded in docs/validation/claims.json (the one source of truth; docs/validation.md's table is
// generated from it and from the service by scripts/plot_validation.py).
//
// The criterion (claims.json "criterion"): per muscle, never per group sum; a muscle is on in a window when
// its mean force over the frames whose gait-cycle percent lies in the window (ends included) exceeds 10 % of
// its own peak over the cycle; contraction from the sign of the mean fiber shortening velocity. Every claim
// is evaluated four times: as is (p = 2, no reserves) and with reserves, each with all 69 frames and without
// Winter's heel-strike impact frame (row 28). Each measured verdict must equal the file's, so a claim whose
// outcome changes (or a verdict edited in the file) fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "lemmm/emg_timing.hpp"
#include "lemmm/gait_cycle.hpp"
#include "lemmm/pipeline.hpp"
#include "test_support.hpp"

namespace lemmm {
namespace {

using nlohmann::json;

constexpr double kCycle_s = 69.0 / 69.9;  // DESIGN section 7: 69 frames at 69.9 frames/s
constexpr double kHeelStrike_s = 0.386;   // row 28

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string claimsPath() { return std::string(LEMMM_DATA_DIR) + "/../docs/validation/claims.json"; }

const json& claimsFile() {
  static const json j = json::parse(readText(claimsPath()));
  return j;
}

GaitEvents fileEvents() {
  const json& ev = claimsFile().at("criterion").at("events");
  GaitEvents e;
  e.heel_strike_s = ev.at("heel_strike").get<std::vector<double>>();
  e.toe_off_s = ev.at("toe_off").get<std::vector<double>>();
  return e;
}

// One computed trial: per muscle and frame, in model order.
struct TrialRun {
  std::vector<double> pct;
  std::vector<std::vector<double>> force_N, velocity_m_s, length_norm;
  std::vector<FrameStatus> status;
};

TrialRun computeRun(bool reserves, bool reversed_ankle = false) {
  const Model& m = test::bundledModel();
  Trial t = test::bundledTrial();
  if (reversed_ankle) {  // the thesis' own run: the printed plantarflexion-positive film angle (PROVENANCE section 3)
    for (double& v : t.coordinates_rad[kAnkleAngle]) v = -v;
    for (double& v : t.speeds_rad_s[kAnkleAngle]) v = -v;
  }
  const PreparedTrial p = prepareTrial(m, t);
  ForceOptions opt;
  opt.reserves.enabled = reserves;
  const std::size_t nm = m.muscles.size(), nf = p.frames.size();
  TrialRun r;
  r.pct = gaitCyclePercent(fileEvents(), t.time_s);
  r.force_N.assign(nm, std::vector<double>(nf));
  r.velocity_m_s = r.force_N;
  r.length_norm = r.force_N;
  Data d(m);
  for (std::size_t i = 0; i < nf; ++i) {
    computeFrame(m, d, p.frames[i], reversed_ankle ? Stage::MuscleState : Stage::Forces, frameTorques(t, i), opt);
    if (!reversed_ankle) r.status.push_back(d.forces.status);
    for (std::size_t k = 0; k < nm; ++k) {
      r.force_N[k][i] = reversed_ankle ? 0.0 : d.forces.force_N[k];
      r.velocity_m_s[k][i] = d.states[k].fiber_shortening_velocity_m_s;
      r.length_norm[k][i] = d.states[k].fiber_length_m / m.muscles[k].params.optimal_fiber_length_m;
    }
  }
  return r;
}

const TrialRun& asIs() {
  static const TrialRun r = computeRun(false);
  return r;
}
const TrialRun& withReserves() {
  static const TrialRun r = computeRun(true);
  return r;
}
const TrialRun& reversedAnkle() {
  static const TrialRun r = computeRun(false, true);
  return r;
}

const EmgTiming& perry() {
  static const std::shared_ptr<const EmgTiming> e = loadEmgTiming(defaultEmgTimingPath());
  return *e;
}

std::size_t muscle(const std::string& id) {
  const auto k = test::bundledModel().muscleIndex(id);
  if (!k) throw std::runtime_error("claims.json names an unknown muscle: " + id);
  return static_cast<std::size_t>(*k);
}

// One evaluation: a run, with or without the heel-strike frame.
struct Evaluation {
  const TrialRun& run;
  bool drop_heel_strike;
  std::vector<std::size_t> frames;  // the frames kept, in gait-cycle order
  Evaluation(const TrialRun& r, bool drop) : run(r), drop_heel_strike(drop) {
    const std::size_t hs = claimsFile().at("heel_strike_frame").at("index").get<std::size_t>();
    for (std::size_t i = 0; i < r.pct.size(); ++i)
      if (!(drop && i == hs)) frames.push_back(i);
    std::stable_sort(frames.begin(), frames.end(), [&](std::size_t a, std::size_t b) { return r.pct[a] < r.pct[b]; });
  }
  [[nodiscard]] std::vector<std::size_t> window(double lo, double hi) const {
    std::vector<std::size_t> w;
    for (std::size_t i : frames)
      if (run.pct[i] >= lo && run.pct[i] <= hi) w.push_back(i);
    return w;
  }
  [[nodiscard]] double peak(std::size_t k) const {
    double p = 0.0;
    for (std::size_t i : frames) p = std::max(p, run.force_N[k][i]);
    return p;
  }
};

double meanOver(const std::vector<double>& v, const std::vector<std::size_t>& w) {
  double s = 0.0;
  for (std::size_t i : w) s += v[i];
  return s / static_cast<double>(w.size());
}

bool contractionHolds(const std::string& type, const std::vector<double>& v, const std::vector<std::size_t>& w, std::ostringstream& why) {
  const double mean = meanOver(v, w);
  why << ", mean V^M " << mean * 1e3 << " mm/s";
  if (type == "concentric") return mean > 0.0;
  if (type == "eccentric") return mean < 0.0;
  if (type == "eccentric_then_concentric") {
    const auto first = std::find_if(w.begin(), w.end(), [&](std::size_t i) { return v[i] < 0.0; });
    return first != w.end() && std::any_of(first + 1, w.end(), [&](std::size_t i) { return v[i] > 0.0; });
  }
  throw std::runtime_error("unknown contraction: " + type);
}

// Whether a claim holds in an evaluation; `why` collects the measured numbers. Empty windows fail the test.
bool claimHolds(const json& claim, const Evaluation& ev, std::ostringstream& why, bool contraction_only = false) {
  const double thr = claimsFile().at("criterion").at("threshold").get<double>();
  bool holds = true;
  for (const json& check : claim.at("checks")) {
    const json& ids = check.contains("muscles") ? check.at("muscles") : claim.at("muscles");
    if (check.contains("emg_phases")) {
      if (contraction_only) continue;
      std::vector<double> pct;
      for (std::size_t i : ev.frames) pct.push_back(ev.run.pct[i]);
      const EmgConcordance c = computeEmgConcordance(
          perry(), test::bundledModel(), pct, [&](std::size_t k, std::size_t j) { return ev.run.force_N[k][ev.frames[j]]; }, thr);
      for (const json& id : ids) {
        const std::size_t k = muscle(id.get<std::string>());
        const auto em = std::find_if(c.muscles.begin(), c.muscles.end(), [&](const EmgMuscle& x) { return x.muscle == k; });
        if (em == c.muscles.end()) {
          ADD_FAILURE() << id << " has no EMG timing";
          return false;
        }
        for (const json& ph : check.at("emg_phases")) {
          const auto p = std::find_if(perry().phases.begin(), perry().phases.end(), [&](const EmgPhase& x) { return x.id == ph; });
          if (p == perry().phases.end()) throw std::runtime_error("unknown Perry phase " + ph.get<std::string>());
          const auto& cell = em->cells[static_cast<std::size_t>(p - perry().phases.begin())];
          if (!cell) {
            ADD_FAILURE() << claim.at("id") << ": Perry phase " << ph << " has no frame";
            return false;
          }
          if (!cell->agree()) {
            holds = false;
            why << "\n  " << id << " " << ph << ": predicted " << (cell->predicted ? "on" : "off") << ", EMG " << (cell->emg ? "on" : "off");
          }
        }
      }
      continue;
    }
    const double lo = check.at("window")[0], hi = check.at("window")[1];
    const std::vector<std::size_t> w = ev.window(lo, hi);
    if (w.empty()) {
      ADD_FAILURE() << claim.at("id") << ": window [" << lo << ", " << hi << "] has no frame";
      return false;
    }
    for (const json& id : ids) {
      const std::size_t k = muscle(id.get<std::string>());
      why << "\n  " << id << " [" << lo << ", " << hi << "] (" << w.size() << " frames)";
      bool ok = true;
      if (check.contains("expect")) {
        if (!contraction_only) {
          const double mean = meanOver(ev.run.force_N[k], w), limit = thr * ev.peak(k);
          const bool on = mean > limit;
          why << ": mean force " << mean << " N vs " << limit << " N (" << (on ? "on" : "off") << ")";
          ok = on == (check.at("expect") == "on");
        }
        if (check.contains("contraction")) ok = contractionHolds(check.at("contraction").get<std::string>(), ev.run.velocity_m_s[k], w, why) && ok;
      } else if (contraction_only) {
        continue;
      } else if (check.value("stretched_past_optimum", false)) {
        const double l = meanOver(ev.run.length_norm[k], w);
        why << ": mean L^M/L_o^M " << l;
        ok = l > 1.0;
      } else if (check.contains("peak_at")) {
        const std::size_t at =
            *std::max_element(w.begin(), w.end(), [&](std::size_t a, std::size_t b) { return ev.run.force_N[k][a] < ev.run.force_N[k][b]; });
        why << ": largest force at " << ev.run.pct[at] << " %";
        ok = std::abs(ev.run.pct[at] - check.at("peak_at").get<double>()) <= check.at("tolerance").get<double>();
      } else {
        throw std::runtime_error("unknown check in claim " + claim.at("id").get<std::string>());
      }
      if (!ok) why << "  <- fails";
      holds = holds && ok;
    }
  }
  return holds;
}

const char* kEvaluations[] = {"as_is", "as_is_without_heel_strike", "reserves", "reserves_without_heel_strike"};

std::string verdictOf(const json& claim, const std::string& evaluation, std::ostringstream& why) {
  if (claim.at("checks").empty()) return "not assessable";
  const bool drop = evaluation.ends_with("_without_heel_strike");
  const Evaluation ev(evaluation.starts_with("reserves") ? withReserves() : asIs(), drop);
  return claimHolds(claim, ev, why) ? "reproduced" : "not reproduced";
}

// ---- the gait cycle and the runs -------------------------------------------------------------------------

TEST(GaitCycle, PercentFromTheEventsIsDesignSectionSevensFormula) {
  const GaitEvents e = fileEvents();
  ASSERT_EQ(e.heel_strike_s.size(), 2u);
  EXPECT_DOUBLE_EQ(e.heel_strike_s[0], kHeelStrike_s);
  EXPECT_NEAR(e.heel_strike_s[1], kHeelStrike_s + kCycle_s, 1e-12);
  const Trial t = test::bundledTrial();
  const std::vector<double> pct = gaitCyclePercent(e, t.time_s);
  ASSERT_EQ(pct.size(), 69u);
  for (std::size_t i = 0; i < pct.size(); ++i)
    EXPECT_NEAR(pct[i], std::fmod(t.time_s[i] - kHeelStrike_s + kCycle_s, kCycle_s) / kCycle_s * 100.0, 1e-9) << "row " << i + 1;
  EXPECT_NEAR(pct[27], 0.0, 1e-9);   // row 28: right heel contact
  EXPECT_NEAR(pct[0], 60.9, 0.01);   // row 1: right toe-off (the thesis quotes 61.83 %)
  EXPECT_NEAR(pct[68], 59.4, 0.05);  // row 69, the last frame of stance, from another stride than row 1
  EXPECT_EQ(claimsFile().at("heel_strike_frame").at("index").get<std::size_t>(), 27u);
  EXPECT_DOUBLE_EQ(t.time_s[27], claimsFile().at("heel_strike_frame").at("time_s").get<double>());
}

TEST(GaitCycle, HeelStrikeFrameIsWintersImpact) {
  const Trial t = test::bundledTrial();
  EXPECT_NEAR(t.torques_Nm[kHipFlexion][27], -54.4, 1e-9);
  EXPECT_NEAR(t.torques_Nm[kKneeAngle][27], -33.8, 1e-9);
}

TEST(Validation, InfeasibleFramesAreTheRecordedSet) {
  const json& rec = claimsFile().at("infeasible_frames");
  const auto infeasible = [](const TrialRun& r) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < r.status.size(); ++i) {
      if (r.status[i] == FrameStatus::Infeasible) out.push_back(i);
      EXPECT_TRUE(r.status[i] == FrameStatus::Optimal || r.status[i] == FrameStatus::Infeasible) << "frame " << i;
    }
    return out;
  };
  EXPECT_EQ(infeasible(asIs()), rec.at("as_is").get<std::vector<std::size_t>>());
  EXPECT_EQ(infeasible(withReserves()), rec.at("reserves").get<std::vector<std::size_t>>());
}

TEST(Validation, EmgConcordanceIsTheRecordedOne) {
  const json& rec = claimsFile().at("emg_concordance_percent");
  const double thr = claimsFile().at("criterion").at("threshold").get<double>();
  for (const auto& [name, run] : {std::pair<const char*, const TrialRun*>{"as_is", &asIs()}, {"reserves", &withReserves()}}) {
    const EmgConcordance c = computeEmgConcordance(
        perry(), test::bundledModel(), run->pct, [&](std::size_t k, std::size_t i) { return run->force_N[k][i]; }, thr);
    EXPECT_NEAR(c.concordancePercent(), rec.at(name).get<double>(), 0.005) << name;
  }
}

// ---- the file ---------------------------------------------------------------------------------------------

TEST(Claims, AreWellFormed) {
  const json& claims = claimsFile().at("claims");
  ASSERT_GE(claims.size(), 30u);
  std::vector<std::string> ids;
  for (const json& c : claims) {
    const std::string id = c.at("id");
    SCOPED_TRACE(id);
    ids.push_back(id);
    EXPECT_FALSE(c.at("sentence").get<std::string>().empty());
    EXPECT_FALSE(c.at("muscles").empty());
    for (const json& m : c.at("muscles")) EXPECT_TRUE(test::bundledModel().muscleIndex(m.get<std::string>()).has_value()) << m;
    bool any_not = false;
    for (const char* e : kEvaluations) {
      const std::string v = c.at("verdicts").at(e);
      EXPECT_TRUE(v == "reproduced" || v == "not reproduced" || v == "not assessable") << e << ": " << v;
      EXPECT_EQ(v == "not assessable", c.at("checks").empty()) << e;
      any_not = any_not || v == "not reproduced";
    }
    if (any_not) {
      EXPECT_FALSE(c.value("reason", std::string()).empty()) << "a claim not reproduced must say why";
    }
    if (c.at("checks").empty()) {
      EXPECT_FALSE(c.value("not_assessable", std::string()).empty());
    }
    for (const json& ch : c.at("checks")) {
      if (ch.contains("emg_phases")) continue;
      const double lo = ch.at("window")[0], hi = ch.at("window")[1];
      EXPECT_TRUE(0.0 <= lo && lo < hi && hi <= 100.0) << lo << "-" << hi;
      EXPECT_TRUE(ch.contains("expect") || ch.contains("stretched_past_optimum") || ch.contains("peak_at"));
      if (ch.contains("expect")) {
        EXPECT_TRUE(ch.at("expect") == "on" || ch.at("expect") == "off");
      }
      if (ch.contains("contraction")) {
        EXPECT_EQ(ch.at("expect"), "on") << "a contraction is claimed of an active muscle";
      }
    }
  }
  std::vector<std::string> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "ids must be unique";
}

// Every row quotes its sentence from the seed text at the lines it names (a sentence running over a page
// break starts on its first line and ends on its last).
TEST(Claims, QuoteTheSeedText) {
  const std::string seed = readText(std::string(LEMMM_DATA_DIR) + "/../../shared/seed/000_cc9188e2bd694c66.txt");
  if (seed.empty()) GTEST_SKIP() << "the seed text (../shared/seed) is not beside the repository";
  std::vector<std::string> lines;
  std::istringstream in(seed);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (const json& c : claimsFile().at("claims")) {
    const std::string s = c.at("sentence");
    const auto& at = c.at("seed_lines");
    const std::string first = lines.at(at.front().get<std::size_t>() - 1), last = lines.at(at.back().get<std::size_t>() - 1);
    bool found = false;
    if (at.size() == 1) {
      found = first.find(s) != std::string::npos;
    } else {
      for (std::size_t k = 1; k < s.size() && !found; ++k) {
        if (s[k] != ' ') continue;
        const std::string head = s.substr(0, k), tail = s.substr(k + 1);
        std::string f = first;
        while (!f.empty() && f.back() == ' ') f.pop_back();
        found = f.ends_with(head) && last.starts_with(tail);
      }
    }
    EXPECT_TRUE(found) << c.at("id") << " is not quoted from seed line(s) " << at;
  }
}

// ---- the claims -------------------------------------------------------------------------------------------

class ChapterFiveClaim : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ChapterFiveClaim, VerdictsAreTheRecordedOnes) {
  const json& claim = claimsFile().at("claims").at(GetParam());
  for (const char* e : kEvaluations) {
    std::ostringstream why;
    const std::string measured = verdictOf(claim, e, why);
    EXPECT_EQ(measured, claim.at("verdicts").at(e).get<std::string>())
        << claim.at("id").get<std::string>() << ", " << e << ": " << claim.at("sentence").get<std::string>() << why.str();
  }
}

std::vector<std::size_t> claimIndices() {
  std::vector<std::size_t> v(claimsFile().at("claims").size());
  std::iota(v.begin(), v.end(), 0);
  return v;
}

INSTANTIATE_TEST_SUITE_P(Chapter5, ChapterFiveClaim, ::testing::ValuesIn(claimIndices()), [](const ::testing::TestParamInfo<std::size_t>& p) {
  std::string id = "fig" + claimsFile().at("claims").at(p.param).at("id").get<std::string>();
  for (char& ch : id)
    if (ch == '.' || ch == '-') ch = '_';
  return id;
});

// Where a reason says the thesis' contraction comes from its reversed ankle sign, the same model with the
// ankle angle and rate negated gives the thesis' contraction for every muscle of the claim.
TEST(Claims, ReversedAnkleDiagnosticsHold) {
  int n = 0;
  for (const json& c : claimsFile().at("claims")) {
    if (!c.value("reversed_ankle_gives_the_thesis_contraction", false)) continue;
    ++n;
    std::ostringstream why;
    const Evaluation ev(reversedAnkle(), false);
    EXPECT_TRUE(claimHolds(c, ev, why, true)) << c.at("id") << why.str();
    std::ostringstream ours;
    EXPECT_FALSE(claimHolds(c, Evaluation(asIs(), false), ours, true)) << c.at("id") << ": our own contraction already agrees";
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace lemmm
