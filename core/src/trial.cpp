#include "lemmm/trial.hpp"

#include <string>

namespace lemmm {
namespace {
bool isFootCoordinate(int c) noexcept { return c >= kAnkleAngle && c <= kMtpAngle; }
}  // namespace

double toJointAngle(const Model& model, FootAngles conv, int c, double v) noexcept {
  if (conv == FootAngles::Film && isFootCoordinate(c)) return filmToJointAngle(model.film_factor[c - kAnkleAngle], v);
  return v;
}

PreparedTrial prepareTrial(const Model& model, const Trial& t) {
  const std::size_t n = t.frameCount();
  if (n == 0) throw TrialError("/time", "the trial has no frames");
  for (std::size_t i = 1; i < n; ++i)
    if (!(t.time_s[i] > t.time_s[i - 1])) throw TrialError("/time/" + std::to_string(i), "time must be strictly increasing");
  PreparedTrial out;
  out.frames.resize(n);
  for (int c = 0; c < kNumCoords; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    const std::string id(kCoordIds[uc]);
    const auto& q = t.coordinates_rad[uc];
    const auto& qd = t.speeds_rad_s[uc];
    if (!q.empty() && q.size() != n) throw TrialError("/coordinates/" + id, "series length differs from time");
    if (!qd.empty() && qd.size() != n) throw TrialError("/speeds/" + id, "series length differs from time");
    const bool film = t.foot_angles == FootAngles::Film && isFootCoordinate(c);
    const double k = film ? model.film_factor[c - kAnkleAngle] : 1.0;

    std::vector<double> rate;  // in the trial's convention (film-angle rates for film angles)
    if (!qd.empty()) {
      rate = qd;
    } else if (!q.empty()) {
      if (n < 2) throw TrialError("/speeds/" + id, "speeds cannot be derived from a single frame");
      const NaturalCubicSpline s(t.time_s, q);
      rate.resize(n);
      for (std::size_t i = 0; i < n; ++i) rate[i] = s.eval(t.time_s[i]).slope;
      out.speed_derived[uc] = true;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double a = q.empty() ? 0.0 : q[i];
      const double ad = rate.empty() ? 0.0 : rate[i];
      out.frames[i].q_rad[uc] = film ? filmToJointAngle(k, a) : a;
      out.frames[i].qdot_rad_s[uc] = film ? filmToJointRate(k, a, ad) : ad;
    }
  }
  return out;
}

FrameTorques frameTorques(const Trial& trial, std::size_t i) noexcept {
  FrameTorques t;
  for (std::size_t q = 0; q < kNumTorqueCoords; ++q) {
    t.given[q] = !trial.torques_Nm[q].empty();
    t.torque_Nm[q] = t.given[q] ? trial.torques_Nm[q][i] : 0.0;
  }
  return t;
}

}  // namespace lemmm
