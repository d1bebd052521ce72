#pragma once
// Shared fixtures for the unit tests: the bundled model (loaded once) and seeded random poses.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "lemmm/data.hpp"
#include "lemmm/kinematics.hpp"
#include "lemmm/model.hpp"
#include "lemmm/trial.hpp"
#include "bundled_trial.hpp"

namespace lemmm::test {

inline const Model& bundledModel() {
  static const std::shared_ptr<const Model> m = loadModel(defaultModelPath());
  return *m;
}

// A smooth trajectory through the bundled trial: natural cubic splines through each joint-convention
// coordinate (film angles converted first), with their analytic derivatives as speeds, so that finite
// differences along it can be compared with the analytic velocities.
class ResampledTrial {
 public:
  explicit ResampledTrial(const Model& m) {
    const Trial t = bundledTrial();
    const PreparedTrial p = prepareTrial(m, t);
    time_ = t.time_s;
    for (std::size_t c = 0; c < kNumCoords; ++c) {
      std::vector<double> q;
      for (const auto& f : p.frames) q.push_back(f.q_rad[c]);
      splines_[c] = NaturalCubicSpline(time_, q);
    }
  }
  [[nodiscard]] FrameCoordinates at(double t) const {
    FrameCoordinates f;
    for (std::size_t c = 0; c < kNumCoords; ++c) {
      const SplineValue v = splines_[c].eval(t);
      f.q_rad[c] = v.value;
      f.qdot_rad_s[c] = v.slope;
    }
    return f;
  }
  [[nodiscard]] double begin() const { return time_.front(); }
  [[nodiscard]] double end() const { return time_.back(); }

 private:
  std::vector<double> time_;
  std::array<NaturalCubicSpline, kNumCoords> splines_;
};

// True when some wrap point of the model switches between knee angles a and b.
inline bool wrapSwitchBetween(const Model& m, double a, double b);

// Visits samples t = begin + dt, begin + dt + step, ... of the resampled trial with the frames at t - dt,
// t and t + dt, skipping those where a wrap point switches in between (central differences across a
// switch measure the jump, not the rate).
template <class F>
void forEachResampledSample(const Model& m, const ResampledTrial& traj, double step, double dt, F&& visit) {
  for (double t = traj.begin() + dt; t < traj.end() - dt; t += step) {
    const FrameCoordinates f = traj.at(t), fp = traj.at(t + dt), fm = traj.at(t - dt);
    if (wrapSwitchBetween(m, fm.q_rad[kKneeAngle], fp.q_rad[kKneeAngle])) continue;
    visit(t, f, fp, fm);
  }
}

// True when some wrap point of the model switches between knee angles a and b.
inline bool wrapSwitchBetween(const Model& m, double a, double b) {
  for (const auto& mu : m.muscles)
    for (const auto& p : mu.path)
      if (p.active && p.active->contains(a) != p.active->contains(b)) return true;
  return false;
}

// A random pose inside the coordinate ranges, narrowed to a physiological box so that paths stay sensible,
// and knee angles at least `switch_margin` away from every wrap-point switch.
inline FrameCoordinates randomPose(std::mt19937_64& rng, const Model& m, double switch_margin = 0.01) {
  const double lo[kNumCoords] = {-0.4, -0.4, -0.5, -2.0, -0.6, -0.4, -0.5};
  const double hi[kNumCoords] = {1.6, 0.4, 0.5, 0.15, 0.4, 0.4, 0.6};
  FrameCoordinates f;
  for (;;) {
    for (int c = 0; c < kNumCoords; ++c) {
      std::uniform_real_distribution<double> u(std::max(lo[c], m.coordinates[static_cast<std::size_t>(c)].min_rad),
                                               std::min(hi[c], m.coordinates[static_cast<std::size_t>(c)].max_rad));
      f.q_rad[static_cast<std::size_t>(c)] = u(rng);
      f.qdot_rad_s[static_cast<std::size_t>(c)] = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    }
    bool nearSwitch = false;
    for (const auto& mu : m.muscles)
      for (const auto& p : mu.path)
        if (p.active) {
          const double k = f.q_rad[kKneeAngle];
          nearSwitch = nearSwitch || std::abs(k - p.active->min_rad) < switch_margin || std::abs(k - p.active->max_rad) < switch_margin;
        }
    if (!nearSwitch) return f;
  }
}

}  // namespace lemmm::test
