#include "lemmm/service/trial_checks.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "lemmm/units.hpp"

namespace lemmm::service {
namespace {

// Physical plausibility limits (docs/api.md): far beyond human motion, they keep every computed quantity
// finite.
constexpr double kMaxSpeed_rad_s = 1000.0;  // 57 000 deg/s
constexpr double kMaxTorque_Nm = 1e5;
constexpr double kMaxAbsTime_s = 1e6;
constexpr double kMinTimeStep_s = 1e-6;

template <std::size_t N>
void limit(const std::array<std::vector<double>, N>& series, SeriesBlock block, Side side, const SeriesNamer& names, double maxAbs, const char* unit,
           ProblemList& problems) {
  for (std::size_t c = 0; c < N; ++c)
    for (std::size_t i = 0; i < series[c].size(); ++i)
      if (std::abs(series[c][i]) > maxAbs) {
        std::ostringstream m;
        m << "magnitude above the limit of " << maxAbs << " " << unit;
        problems.add(ItemCode::OutOfRange, names(block, static_cast<int>(c), side) + "/" + std::to_string(i), m.str());
      }
}

void checkTime(TrialDraft& d, ProblemList& problems) {
  if (!d.time_ok) return;
  for (std::size_t i = 0; i < d.frames; ++i) {
    if (std::abs(d.time_s[i]) > kMaxAbsTime_s) {
      problems.add(ItemCode::OutOfRange, "/time/" + std::to_string(i), "magnitude above the limit of 1e6 s");
      d.time_ok = false;
    } else if (i > 0 && d.time_s[i] - d.time_s[i - 1] < kMinTimeStep_s) {
      problems.add(ItemCode::OutOfRange, "/time/" + std::to_string(i), "time step below the limit of 1e-6 s");
      d.time_ok = false;
    }
  }
}

// Speeds for coordinates the trial does not give, and speeds that cannot be derived.
void checkSpeeds(const TrialDraft& d, Side side, const SeriesNamer& names, ProblemList& problems) {
  const std::size_t s = index(side);
  for (int c = 0; c < kNumCoords; ++c) {
    if (d.speed_given[s][c] && !d.coordinate_given[s][c])
      problems.add(ItemCode::Conflict, names(SeriesBlock::Speeds, c, side),
                   "speed given for a coordinate that /coordinates does not give (an absent coordinate is zero)");
    if (d.time_ok && d.frames == 1 && d.trials[s].coordinates_rad[c].size() == 1 && !d.speed_given[s][c])
      problems.add(ItemCode::Missing, names(SeriesBlock::Speeds, c, side),
                   "missing: with a single frame the speed of a given coordinate cannot be derived from the coordinates");
  }
}

// Range of every given coordinate, in the joint convention (film angles are converted first).
void checkRanges(const Model& model, const TrialDraft& d, Side side, const SeriesNamer& names, ProblemList& problems) {
  if (!d.time_ok) return;
  for (int c = 0; c < kNumCoords; ++c) {
    const auto& q = d.trials[index(side)].coordinates_rad[c];
    if (q.size() != d.frames) continue;
    const bool film = d.foot_angles == FootAngles::Film && c >= kAnkleAngle;
    const auto& info = model.coordinates[c];
    for (std::size_t i = 0; i < d.frames; ++i) {
      const std::string ptr = names(SeriesBlock::Coordinates, c, side) + "/" + std::to_string(i);
      if (film && !(std::abs(q[i]) < 0.5 * std::numbers::pi)) {
        problems.add(ItemCode::OutOfRange, ptr, "a film-plane angle must lie strictly between -90 and 90 degrees");
        continue;
      }
      const double v = toJointAngle(model, d.foot_angles, c, q[i]);
      if (v < info.min_rad || v > info.max_rad) {
        std::ostringstream m;
        m << "outside the model's range of " << info.id << ": " << v << " rad";
        if (d.degrees || film)
          m << " (given " << (d.degrees ? radToDeg(q[i]) : q[i]) << (d.degrees ? " deg" : " rad") << (film ? ", film-plane" : "") << ")";
        m << " is not in [" << info.min_rad << ", " << info.max_rad << "] rad";
        problems.add(ItemCode::OutOfRange, ptr, m.str());
      }
    }
  }
}

}  // namespace

std::string seriesKey(int coord, Side side, bool suffixed) { return sideKeyed(kCoordIds[coord], side, suffixed); }

std::string JsonSeriesNames::operator()(SeriesBlock block, int coord, Side side) const {
  static constexpr const char* kBlocks[] = {"/coordinates/", "/speeds/", "/torques/"};
  return kBlocks[static_cast<int>(block)] + seriesKey(coord, side, suffixed);
}

void checkTrial(const Model& model, TrialDraft& d, const SeriesNamer& names, ProblemList& problems) {
  for (Side side : kSides)
    if (d.present[index(side)]) {
      limit(d.trials[index(side)].speeds_rad_s, SeriesBlock::Speeds, side, names, kMaxSpeed_rad_s, "rad/s", problems);
      limit(d.trials[index(side)].torques_Nm, SeriesBlock::Torques, side, names, kMaxTorque_Nm, "N m", problems);
    }
  checkTime(d, problems);
  for (Side side : kSides)
    if (d.present[index(side)]) {
      checkSpeeds(d, side, names, problems);
      checkRanges(model, d, side, names, problems);
    }
}

}  // namespace lemmm::service
