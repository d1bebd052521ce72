#pragma once
// Joint kinematics of the LEMMM (Section 4.1.1, Appendices A-C, E): shifters, body poses in the pelvis
// frame, their partial derivatives with respect to every generalized coordinate (as twists), and the
// angular velocities. Free functions (Model, workspace, inputs), allocation-free.
#include <array>

#include "lemmm/model.hpp"

namespace lemmm {

// One frame's generalized coordinates in the joint convention (theta1..theta4, theta6..theta8 of
// Table 4.3), radians, and their rates, rad/s. Film angles are converted before this point.
struct FrameCoordinates {
  std::array<double, kNumCoords> q_rad{};
  std::array<double, kNumCoords> qdot_rad_s{};
};

// A twist column of the body Jacobian: a point fixed in the body, at position x in pelvis axes, moves by
// d x / d q_j = w x x + v  (w, v in pelvis axes).
struct Twist {
  Vec3 w = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  [[nodiscard]] Vec3 pointDerivative(const Vec3& x) const { return w.cross(x) + v; }
};

struct KinematicsData {
  // Knee kinematic functions at this knee angle (Appendix A) and their slopes d/d(knee_angle).
  double theta5_rad = 0.0;                                                         // patella angle (Fig. A.5)
  double dtheta5_dknee = 0.0;                                                      // slope of Fig. A.5
  double theta5_dot_rad_s = 0.0;                                                   // Eq. E.7
  Vec3 r_femur_tibia_m = Vec3::Zero(), dr_femur_tibia_dknee_m = Vec3::Zero();      // ^f r^t (femur axes)
  Vec3 r_tibia_patella_m = Vec3::Zero(), dr_tibia_patella_dknee_m = Vec3::Zero();  // ^t r^pa (tibia axes)

  // Relative shifters (Appendix B/C): S_parent_child maps child-frame components to parent-frame components.
  Mat3 S_PF = Mat3::Identity(), S_FT = Mat3::Identity(), S_TPa = Mat3::Identity();
  Mat3 S_TTa = Mat3::Identity(), S_TaC = Mat3::Identity(), S_CTo = Mat3::Identity();

  // Every body's pose in the pelvis frame: R[b] = [SPB] (chain rule, Eq. B.15), p[b] its origin.
  std::array<Mat3, kNumBodies> R;
  std::array<Vec3, kNumBodies> p;
  // Jacobian twists J[b][j] for body b and coordinate j (zero where q_j does not move b).
  std::array<std::array<Twist, kNumCoords>, kNumBodies> J;
  // Angular velocity of every body relative to the pelvis, pelvis axes (Eqs. E.1-E.13, 4.17-4.18).
  std::array<Vec3, kNumBodies> omega_rad_s;
};

// Shifters of Appendix B/C (also used directly by tests).
Mat3 shifterHip312(double theta1, double theta2, double theta3) noexcept;  // Eq. B.17
Mat3 shifterZ(double angle) noexcept;                                      // Eqs. B.19, B.21
Mat3 shifterEuler(const Vec3& unit_axis, double angle) noexcept;           // Eq. C.5 with Eqs. C.1-C.2

// Positions and twists (everything but the velocities) of one frame.
void computePositionKinematics(const Model& model, KinematicsData& d, const std::array<double, kNumCoords>& q_rad) noexcept;
// Positions, twists, and angular velocities (the first part of computeGeometry).
void computeKinematics(const Model& model, KinematicsData& d, const FrameCoordinates& f) noexcept;

// Film-plane angle conversion (Eqs. 4.1-4.3) and its exact rate (DESIGN section 2).
double filmToJointAngle(double k, double alpha_rad) noexcept;
double filmToJointRate(double k, double alpha_rad, double alpha_dot_rad_s) noexcept;

}  // namespace lemmm
