#pragma once
// Stage 1, musculoskeletal geometry (Section 4.1.4-4.1.5; DESIGN section 3): musculotendon length,
// shortening velocity, generalized moment arms and the thesis' moment vectors of every muscle.
#include <vector>

#include "lemmm/kinematics.hpp"

namespace lemmm {

struct MomentVectors {
  Vec3 hip_m = Vec3::Zero();  // about the femur origin, pelvis axes: hip_x, hip_y, hip_z
  double knee_z_m = 0.0;      // about the tibia origin, femur axes
  double ankle_z_m = 0.0;     // about the talus origin, tibia axes, z component
  double subtalar_x_m = 0.0;  // same vector, x component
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
