#pragma once
// Stage 1, musculoskeletal geometry (Section 4.1.4-4.1.5; DESIGN section 3): musculotendon length,
// shortening velocity, generalized moment arms and the thesis' moment vectors of every muscle.
#include <vector>

#include "lemmm/kinematics.hpp"

namespace lemmm {

// ma = r x u (Eq. 4.22). The API reports hip_x/y/z, knee_z, ankle_z (= ankle.z) and subtalar_x (= ankle.x).
struct MomentVectors {
  Vec3 hip_m = Vec3::Zero();    // about the femur origin, pelvis axes
  Vec3 knee_m = Vec3::Zero();   // about the tibia origin, femur axes
  Vec3 ankle_m = Vec3::Zero();  // about the talus origin, tibia axes (ankle and subtalar, as the thesis does)
};

struct MuscleGeometry {
  double mt_length_m = 0.0;                // L^MT, Eq. 4.4
  double mt_shortening_velocity_m_s = 0.0; // V^MT = -dL^MT/dt = sum_q r_q qdot_q (shortening > 0)
  std::array<double, kNumCoords> moment_arm_m{};  // r_q = -dL^MT/dq; exactly 0 for coordinates not crossed
  MomentVectors moment_vectors;
  int active_points = 0;                   // points on the path at this knee angle
};

// Per-frame result of the geometry stage; construct once per model (sizes the muscle array), reuse.
struct GeometryData {
  explicit GeometryData(const Model& model) : muscles(model.muscles.size()) {}
  KinematicsData kin;
  std::vector<MuscleGeometry> muscles;
};

// Fills d for one frame. No allocation.
void computeGeometry(const Model& model, const FrameCoordinates& f, GeometryData& d) noexcept;
// Length only (used by finite-difference checks): L^MT of muscle i at q, with the path active at q.
double calcMtLength(const Model& model, int muscle, const std::array<double, kNumCoords>& q_rad);

}  // namespace lemmm
