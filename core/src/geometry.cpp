#include "lemmm/geometry.hpp"

#include <cmath>

#include "lemmm/data.hpp"

namespace lemmm {
namespace {

void computeMuscle(const Muscle& mu, const KinematicsData& k, double knee_rad, const FrameCoordinates* f, MuscleGeometry& out) noexcept {
  LEMMM_ASSERT(mu.path.size() <= static_cast<std::size_t>(kMaxPathPoints));
  // Active path points in pelvis axes.
  std::array<Vec3, kMaxPathPoints> x;
  std::array<Body, kMaxPathPoints> body{};
  int n = 0;
  for (const PathPoint& pt : mu.path) {
    if (pt.active && !pt.active->contains(knee_rad)) continue;
    const auto b = static_cast<std::size_t>(pt.body);
    x[n] = k.R[b] * pt.location_m + k.p[b];
    body[n] = pt.body;
    ++n;
  }
  out.active_points = n;
  out.moment_arm_m.fill(0.0);
  out.moment_vectors = MomentVectors{};
  std::array<bool, kNumMomentJoints> vectorDone{};

  double length = 0.0;
  for (int s = 0; s + 1 < n; ++s) {
    const Vec3 seg = x[s + 1] - x[s];
    const double len = seg.norm();
    length += len;
    const Body proximal = body[s], distal = body[s + 1];
    if (proximal == distal) continue;  // rigid segment: neither its length nor its direction's moment change
    const Vec3 e = seg / len;          // proximal -> distal along the path
    // Generalized moment arms, Eq. r_q = -dL/dq: only the two end bodies' relative motion matters.
    const auto& Ja = k.J[static_cast<std::size_t>(proximal)];
    const auto& Jb = k.J[static_cast<std::size_t>(distal)];
    for (std::size_t j = 0; j < kNumCoords; ++j) {
      if (!mu.crosses[j]) continue;
      const Vec3 dx = Jb[j].pointDerivative(x[s + 1]) - Ja[j].pointDerivative(x[s]);
      out.moment_arm_m[j] -= e.dot(dx);
    }
    // Thesis moment vectors ma = r x u (Eq. 4.22) from the first segment spanning each joint: r from the
    // joint centre to the segment's distal end, u from its distal towards its proximal end.
    for (MomentJoint jm : kMomentJoints) {
      if (vectorDone[index(jm)] || !mu.hasMomentVector(jm)) continue;
      const Body root = kMomentJointDistalBody[index(jm)];
      if (isAncestorOrSelf(root, proximal) || !isAncestorOrSelf(root, distal)) continue;
      vectorDone[index(jm)] = true;
      const Vec3 ma = (x[s + 1] - k.p[static_cast<std::size_t>(root)]).cross(-e);  // pelvis axes
      switch (jm) {
        case MomentJoint::Hip: out.moment_vectors[jm] = ma; break;
        case MomentJoint::Knee: out.moment_vectors[jm] = k.R[static_cast<std::size_t>(Body::Femur)].transpose() * ma; break;
        case MomentJoint::Ankle: out.moment_vectors[jm] = k.R[static_cast<std::size_t>(Body::Tibia)].transpose() * ma; break;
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

void computeGeometry(const Model& model, Data& d, const FrameCoordinates& f) {
  LEMMM_DEMAND(d.muscleCount() == model.muscles.size(), "the Data was built for a model with another number of muscles");
  computeKinematics(model, d.kinematics, f);
  const double knee = f.q_rad[kKneeAngle];
  for (std::size_t i = 0; i < model.muscles.size(); ++i) computeMuscle(model.muscles[i], d.kinematics, knee, &f, d.geometry[i]);
}

double calcMtLength(const Model& model, int muscle, const std::array<double, kNumCoords>& q_rad) {
  KinematicsData k;
  computePositionKinematics(model, k, q_rad);
  MuscleGeometry g;
  computeMuscle(model.muscles[static_cast<std::size_t>(muscle)], k, q_rad[kKneeAngle], nullptr, g);
  return g.mt_length_m;
}

}  // namespace lemmm
