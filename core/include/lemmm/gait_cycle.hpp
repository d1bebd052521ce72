#pragma once
// Gait events and percent of gait cycle (DESIGN section 6a): 0 at each heel strike,
// ((t - hs_k) / (hs_{k+1} - hs_k)) * 100 between two heel strikes, the first cycle's period extended
// backwards before the first heel strike and the last cycle's forwards after the last, so every time gets
// a value in [0, 100).
#include <optional>
#include <string>
#include <vector>

namespace lemmm {

struct GaitEvents {
  std::vector<double> heel_strike_s;  // at least two, strictly increasing
  std::vector<double> toe_off_s;      // optional: each between two heel strikes, or outside their range
};

// Every problem of a set of events: which list ("heel_strike" or "toe_off"), the index (or none, for the
// list as a whole) and why. Events may lie outside the trial's time range (a cycle can extend beyond a
// recording). Empty: usable.
struct GaitEventProblem {
  enum class Kind {
    TooFew,         // fewer than two heel strikes (index: none)
    NotFinite,      // a time that is not a finite number
    NotIncreasing,  // a time not after the one before it
    Conflict,       // a toe-off on a heel strike, or two toe-offs in one cycle
  };
  Kind kind;
  std::string list;
  std::optional<std::size_t> index;
  std::string message;
};
std::vector<GaitEventProblem> checkGaitEvents(const GaitEvents& events);

// Percent of gait cycle of each time (events must pass checkGaitEvents).
std::vector<double> gaitCyclePercent(const GaitEvents& events, const std::vector<double>& time_s);

// The stance/swing split: whether each time lies in stance, from a cycle's heel strike to its toe-off.
// Cycles are those of gaitCyclePercent (the first and last extended outwards); a cycle's toe-off is the one
// inside it, and a cycle without one takes the mean toe-off percent of the cycles that have one. Empty
// without toe-offs. `gait_percent` is gaitCyclePercent(events, time_s), computed once by the caller.
std::vector<bool> stanceFrames(const GaitEvents& events, const std::vector<double>& time_s, const std::vector<double>& gait_percent);

}  // namespace lemmm
