#pragma once
// Predicted on/off timing against normative EMG (Perry 1992; data/emg/perry1992_emg_timing.json), the
// concordance index of DESIGN section 6a:
//  - a muscle's force is "on" in a phase when its mean force over the frames whose gait-cycle percent lies
//    in the phase (ends included) exceeds `threshold` (10 %) of its peak over the trial;
//  - EMG is "on" in a phase when the on-intervals cover at least half of the phase;
//  - concordance is the percentage of (muscle, phase) cells that agree, overall and per muscle; phases
//    with no frame are skipped.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/model.hpp"

namespace lemmm {

struct EmgPhase {
  std::string id;    // "LR", "MSt", ... in cycle order
  std::string name;  // "loading response", ...
  double start_percent = 0.0, end_percent = 0.0;
};

struct EmgTiming {
  std::string source;
  std::vector<EmgPhase> phases;
  // On-intervals in percent of the gait cycle, by muscle id (the muscles the data cover).
  std::vector<std::pair<std::string, std::vector<std::array<double, 2>>>> on;
  [[nodiscard]] const std::vector<std::array<double, 2>>* intervals(std::string_view muscle_id) const noexcept;
};

// Reads and validates the EMG timing file (JSON). Throws ModelError naming the field.
std::shared_ptr<const EmgTiming> parseEmgTiming(std::string_view json_text);
std::shared_ptr<const EmgTiming> loadEmgTiming(const std::string& path);
std::string defaultEmgTimingPath();

// Fraction of [start, end] that a set of intervals covers.
double coverage(const std::vector<std::array<double, 2>>& intervals, double start, double end) noexcept;

struct EmgCell {
  bool predicted = false, emg = false;
  [[nodiscard]] bool agree() const noexcept { return predicted == emg; }
};
struct EmgMuscle {
  std::size_t muscle = 0;  // index in the model
  const std::vector<std::array<double, 2>>* on = nullptr;
  std::vector<std::optional<EmgCell>> cells;  // by phase; empty optional: the phase has no frame
  double peak_N = 0.0;
  int agree = 0, total = 0;
  [[nodiscard]] double concordancePercent() const noexcept { return total ? 100.0 * agree / total : 0.0; }
};
struct EmgConcordance {
  double threshold = 0.1;
  std::vector<int> phase_frames;   // frames in each phase
  std::vector<EmgMuscle> muscles;  // model order, the muscles with EMG data
  int agree = 0, total = 0;
  [[nodiscard]] double concordancePercent() const noexcept { return total ? 100.0 * agree / total : 0.0; }
};

// force(muscle, frame) in N; gait_percent per frame (gaitCyclePercent).
EmgConcordance computeEmgConcordance(const EmgTiming& emg, const Model& model, const std::vector<double>& gait_percent,
                                     const std::function<double(std::size_t muscle, std::size_t frame)>& force, double threshold = 0.1);

}  // namespace lemmm
