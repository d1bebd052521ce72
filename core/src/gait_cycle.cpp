#include "lemmm/gait_cycle.hpp"

#include <algorithm>
#include <cmath>

#include "lemmm/errors.hpp"

namespace lemmm {

std::vector<GaitEventProblem> checkGaitEvents(const GaitEvents& e) {
  std::vector<GaitEventProblem> out;
  const auto& hs = e.heel_strike_s;
  if (hs.size() < 2) out.push_back({GaitEventProblem::Kind::TooFew, "heel_strike", std::nullopt, "needs at least two heel strikes (one gait cycle)"});
  for (std::size_t i = 0; i < hs.size(); ++i) {
    if (!std::isfinite(hs[i]))
      out.push_back({GaitEventProblem::Kind::NotFinite, "heel_strike", i, "must be a finite time in seconds"});
    else if (i > 0 && !(hs[i] > hs[i - 1]))
      out.push_back({GaitEventProblem::Kind::NotIncreasing, "heel_strike", i, "heel strikes must be strictly increasing"});
  }
  const auto& to = e.toe_off_s;
  for (std::size_t i = 0; i < to.size(); ++i) {
    if (!std::isfinite(to[i])) {
      out.push_back({GaitEventProblem::Kind::NotFinite, "toe_off", i, "must be a finite time in seconds"});
      continue;
    }
    if (i > 0 && !(to[i] > to[i - 1])) out.push_back({GaitEventProblem::Kind::NotIncreasing, "toe_off", i, "toe-offs must be strictly increasing"});
    if (std::find(hs.begin(), hs.end(), to[i]) != hs.end())
      out.push_back({GaitEventProblem::Kind::Conflict, "toe_off", i, "a toe-off cannot coincide with a heel strike"});
  }
  // At most one toe-off per cycle (between two heel strikes, or in the cycles extended outwards).
  for (std::size_t i = 1; i < to.size(); ++i) {
    const auto cycle = [&](double t) { return std::upper_bound(hs.begin(), hs.end(), t) - hs.begin(); };
    if (hs.size() >= 2 && cycle(to[i]) == cycle(to[i - 1]) && cycle(to[i]) > 0 && cycle(to[i]) < static_cast<long>(hs.size()))
      out.push_back({GaitEventProblem::Kind::Conflict, "toe_off", i, "two toe-offs lie between the same two heel strikes"});
  }
  return out;
}

namespace {

// The cycle of time t: its start (a heel strike, or one extended outwards) and its period.
struct CycleAt {
  double start_s;
  double period_s;
};

CycleAt cycleAt(const std::vector<double>& hs, double t) {
  const std::size_t n = hs.size();
  if (t < hs.front()) {
    const double T = hs[1] - hs[0];
    return {hs[0] - std::ceil((hs[0] - t) / T) * T, T};
  }
  if (t >= hs.back()) {
    const double T = hs[n - 1] - hs[n - 2];
    return {hs[n - 1] + std::floor((t - hs[n - 1]) / T) * T, T};
  }
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(hs.begin(), hs.end(), t) - hs.begin()) - 1;
  return {hs[k], hs[k + 1] - hs[k]};
}

}  // namespace

std::vector<double> gaitCyclePercent(const GaitEvents& e, const std::vector<double>& time_s) {
  std::vector<double> out(time_s.size());
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const CycleAt c = cycleAt(e.heel_strike_s, time_s[i]);
    // Rounding can put a time just below an extended cycle's start: wrap into [0, 100).
    double pct = (time_s[i] - c.start_s) / c.period_s * 100.0;
    if (pct < 0.0) pct += 100.0;
    out[i] = pct >= 100.0 ? pct - 100.0 : pct;
  }
  return out;
}

std::vector<bool> stanceFrames(const GaitEvents& e, const std::vector<double>& time_s, const std::vector<double>& pct) {
  if (e.toe_off_s.empty()) return {};
  // Toe-off percent of each cycle that has one, and their mean for the others.
  const auto toePercent = [&](const CycleAt& c) -> double {
    for (double to : e.toe_off_s)
      if (to >= c.start_s && to < c.start_s + c.period_s) return (to - c.start_s) / c.period_s * 100.0;
    return -1.0;
  };
  double sum = 0.0;
  int count = 0;
  for (double to : e.toe_off_s) {
    const CycleAt c = cycleAt(e.heel_strike_s, to);
    sum += (to - c.start_s) / c.period_s * 100.0;
    ++count;
  }
  const double mean = sum / count;
  std::vector<bool> out(time_s.size());
  LEMMM_DEMAND(pct.size() == time_s.size(), "stanceFrames: one gait-cycle percent per time");
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const double p = toePercent(cycleAt(e.heel_strike_s, time_s[i]));
    out[i] = pct[i] < (p >= 0.0 ? p : mean);
  }
  return out;
}

}  // namespace lemmm
