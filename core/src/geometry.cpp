#include "lemmm/geometry.hpp"

#include <cmath>

namespace lemmm {
namespace {

// Joint centre and the body whose subtree lies distal to each moment joint (DESIGN section 3).
constexpr Body kDistalRoot[kNumMomentJoints] = {Body::Femur, Body::Tibia, Body::Talus};

void computeMuscle(const Muscle& mu, const KinematicsData& k, double knee_rad, const FrameCoordinates* f,
                   MuscleGeometry& out) noexcept {
  // Active path points in pelvis axes.
  std::array<Vec3, kMaxPathPoints> x;
  std::array<Body, kMaxPathPoints> body{};
  int n = 0;
  for (const PathPoint& pt : mu.path) {
    if (pt.active && !pt.active->contains(knee_rad)) continue;
    const auto b = static_cast<std::size_t>(pt.body);
    x[static_cast<std::size_t>(n)] = k.R[b] * pt.location_m + k.p[b];
    body[static_cast<std::size_t>(n)] = pt.body;
    ++n;
  }
  out.active_points = n;
  out.moment_arm_m.fill(0.0);
  out.moment_vectors = MomentVectors{};
  std::array<bool, kNumMomentJoints> vectorDone{};

  double length = 0.0;
  for (int s = 0; s + 1 < n; ++s) {
    const auto a = static_cast<std::size_t>(s), b = a + 1;
    const Vec3 seg = x[b] - x[a];
    const double len = seg.norm();
    length += len;
    if (body[a] == body[b]) continue;  // rigid segment: neither its length nor its direction's moment change
    const Vec3 e = seg / len;          // proximal -> distal along the path
    // Generalized moment arms, Eq. r_q = -dL/dq: only the two end bodies' relative motion matters.
    const auto& Ja = k.J[static_cast<std::size_t>(body[a])];
    const auto& Jb = k.J[static_cast<std::size_t>(body[b])];
    for (std::size_t j = 0; j < kNumCoords; ++j) {
      if (!mu.crosses[j]) continue;
      const Vec3 dx = Jb[j].pointDerivative(x[b]) - Ja[j].pointDerivative(x[a]);
      out.moment_arm_m[j] -= e.dot(dx);
    }
    // Thesis moment vectors ma = r x u (Eq. 4.22) from the first segment spanning each joint: r from the
    // joint centre to the segment's distal end, u from its distal towards its proximal end.
    for (int jm = 0; jm < kNumMomentJoints; ++jm) {
      const auto ujm = static_cast<std::size_t>(jm);
      if (vectorDone[ujm] || !mu.has_moment_vector[ujm]) continue;
      const Body root = kDistalRoot[jm];
      if (isAncestorOrSelf(root, body[a]) || !isAncestorOrSelf(root, body[b])) continue;
      vectorDone[ujm] = true;
      const Vec3 r = x[b] - k.p[static_cast<std::size_t>(root)];
      const Vec3 ma = r.cross(-e);
      switch (jm) {
        case 0: out.moment_vectors.hip_m = ma; break;  // pelvis axes
        case 1: out.moment_vectors.knee_m = k.R[static_cast<std::size_t>(Body::Femur)].transpose() * ma; break;
        default: out.moment_vectors.ankle_m = k.R[static_cast<std::size_t>(Body::Tibia)].transpose() * ma;
      }
    }
  }
  out.mt_length_m = length;
  if (f) {
    double v = 0.0;
    for (std::size_t j = 0; j < kNumCoords; ++j) v += out.moment_arm_m[j] * f->qdot_rad_s[j];
    out.mt_shortening_velocity_m_s = v;  // -dL/dt = sum_q (-dL/dq) qdot
  }
}

}  // namespace

void computeGeometry(const Model& model, const FrameCoordinates& f, GeometryData& d) noexcept {
  computeKinematics(model, f, d.kin);
  const double knee = f.q_rad[kKneeAngle];
  for (std::size_t i = 0; i < model.muscles.size(); ++i) computeMuscle(model.muscles[i], d.kin, knee, &f, d.muscles[i]);
}

double calcMtLength(const Model& model, int muscle, const std::array<double, kNumCoords>& q_rad) {
  KinematicsData k;
  computePositionKinematics(model, q_rad, k);
  MuscleGeometry g;
  computeMuscle(model.muscles[static_cast<std::size_t>(muscle)], k, q_rad[kKneeAngle], nullptr, g);
  return g.mt_length_m;
}

}  // namespace lemmm
