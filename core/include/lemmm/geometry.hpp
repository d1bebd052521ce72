#pragma once
// Stage 1, musculoskeletal geometry (Section 4.1.4-4.1.5; DESIGN section 3): musculotendon length,
// shortening velocity, generalized moment arms and the thesis' moment vectors of every muscle.
#include <array>

#include "lemmm/kinematics.hpp"

namespace lemmm {

struct Data;

// ma = r x u (Eq. 4.22), one vector per MomentJoint (kMomentComponents names the reported components).
struct MomentVectors {
  // Hip: about the femur origin, pelvis axes. Knee: about the tibia origin, femur axes. Ankle: about the
  // talus origin, tibia axes (ankle and subtalar, as the thesis does). Metres.
  std::array<Vec3, kNumMomentJoints> about_m = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  [[nodiscard]] const Vec3& operator[](MomentJoint j) const noexcept { return about_m[index(j)]; }
  [[nodiscard]] Vec3& operator[](MomentJoint j) noexcept { return about_m[index(j)]; }
  [[nodiscard]] double component(const MomentComponent& c) const noexcept { return about_m[index(c.joint)][c.axis]; }
};

struct MuscleGeometry {
  double mt_length_m = 0.0;                       // L^MT, Eq. 4.4
  double mt_shortening_velocity_m_s = 0.0;        // V^MT = -dL^MT/dt = sum_q r_q qdot_q (shortening > 0)
  std::array<double, kNumCoords> moment_arm_m{};  // r_q = -dL^MT/dq; exactly 0 for coordinates not crossed
  MomentVectors moment_vectors;
  int active_points = 0;  // points on the path at this knee angle
};

// Stage 1 of a frame: the kinematics (data.kinematics), then every muscle's path (data.geometry). No
// allocation. Demands a Data built for a model of this many muscles.
void computeGeometry(const Model& model, Data& data, const FrameCoordinates& f);
// Length only (used by finite-difference checks): L^MT of muscle i at q, with the path active at q.
double calcMtLength(const Model& model, int muscle, const std::array<double, kNumCoords>& q_rad);

}  // namespace lemmm
