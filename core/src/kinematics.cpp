#include "lemmm/kinematics.hpp"

#include <cmath>

namespace lemmm {

Mat3 shifterHip312(double theta1, double theta2, double theta3) noexcept {
  const double c1 = std::cos(theta1), s1 = std::sin(theta1);
  const double c2 = std::cos(theta2), s2 = std::sin(theta2);
  const double c3 = std::cos(theta3), s3 = std::sin(theta3);
  Mat3 S;
  S << c1 * c3 - s1 * s2 * s3, -s1 * c2, c1 * s3 + s1 * s2 * c3,  //
      s1 * c3 + c1 * s2 * s3, c1 * c2, s1 * s3 - c1 * s2 * c3,    //
      -c2 * s3, s2, c2 * c3;
  return S;
}

Mat3 shifterZ(double angle) noexcept {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 S;
  S << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return S;
}

Mat3 shifterEuler(const Vec3& lambda, double angle) noexcept {
  // Euler parameters (Eqs. C.1-C.2) and the shifter of routine EulerShft (the code's form of Eq. C.5).
  const double sh = std::sin(0.5 * angle);
  const double e1 = lambda.x() * sh, e2 = lambda.y() * sh, e3 = lambda.z() * sh, e4 = std::cos(0.5 * angle);
  Mat3 S;
  S << e1 * e1 - e2 * e2 - e3 * e3 + e4 * e4, 2.0 * (e1 * e2 - e3 * e4), 2.0 * (e1 * e3 + e2 * e4),  //
      2.0 * (e1 * e2 + e3 * e4), -e1 * e1 + e2 * e2 - e3 * e3 + e4 * e4, 2.0 * (e2 * e3 - e1 * e4),  //
      2.0 * (e1 * e3 - e2 * e4), 2.0 * (e2 * e3 + e1 * e4), -e1 * e1 - e2 * e2 + e3 * e3 + e4 * e4;
  return S;
}

double filmToJointAngle(double k, double alpha) noexcept { return std::atan(k * std::tan(alpha)); }

double filmToJointRate(double k, double alpha, double alpha_dot) noexcept {
  // d/dt atan(k tan a) = k sec^2 a / (1 + k^2 tan^2 a) * a_dot, written with cos/sin so that it stays
  // finite at a = +-90 deg: k / (cos^2 a + k^2 sin^2 a).
  const double c = std::cos(alpha), s = std::sin(alpha);
  return k / (c * c + k * k * s * s) * alpha_dot;
}

void computePositionKinematics(const Model& m, KinematicsData& d, const std::array<double, kNumCoords>& q) noexcept {
  constexpr int P = 0, F = 1, T = 2, Pa = 3, Ta = 4, C = 5, To = 6;
  const double knee = q[kKneeAngle];

  // Knee kinematic functions (Appendix A) with analytic slopes (Eqs. 4.13-4.16, E.7).
  const SplineValue ftx = m.knee.femur_tibia_x.eval(knee), fty = m.knee.femur_tibia_y.eval(knee);
  const SplineValue tpx = m.knee.tibia_patella_x.eval(knee), tpy = m.knee.tibia_patella_y.eval(knee);
  const SplineValue tprz = m.knee.tibia_patella_rz.eval(knee);
  d.r_femur_tibia_m = Vec3(ftx.value, fty.value, m.knee.femur_tibia_z_m);
  d.dr_femur_tibia_dknee_m = Vec3(ftx.slope, fty.slope, 0.0);
  d.r_tibia_patella_m = Vec3(tpx.value, tpy.value, m.knee.tibia_patella_z_m);
  d.dr_tibia_patella_dknee_m = Vec3(tpx.slope, tpy.slope, 0.0);
  d.theta5_rad = tprz.value;
  d.dtheta5_dknee = tprz.slope;

  d.S_PF = shifterHip312(q[kHipFlexion], q[kHipAdduction], q[kHipRotation]);
  d.S_FT = shifterZ(knee);
  d.S_TPa = shifterZ(d.theta5_rad);
  d.S_TTa = shifterEuler(m.ankle_axis, q[kAnkleAngle]);
  d.S_TaC = shifterEuler(m.subtalar_axis, q[kSubtalarAngle]);
  d.S_CTo = shifterEuler(m.mtp_axis, q[kMtpAngle]);

  // Poses by the chain rule (Eq. B.15) and vector addition of the translations (Table 4.2).
  d.R[P] = Mat3::Identity();
  d.p[P] = Vec3::Zero();
  d.R[F] = d.S_PF;
  d.p[F] = m.hip_translation_m;
  d.R[T] = d.R[F] * d.S_FT;
  d.p[T] = d.p[F] + d.R[F] * d.r_femur_tibia_m;
  d.R[Pa] = d.R[T] * d.S_TPa;
  d.p[Pa] = d.p[T] + d.R[T] * d.r_tibia_patella_m;
  d.R[Ta] = d.R[T] * d.S_TTa;
  d.p[Ta] = d.p[T] + d.R[T] * m.ankle_translation_m;
  d.R[C] = d.R[Ta] * d.S_TaC;
  d.p[C] = d.p[Ta] + d.R[Ta] * m.subtalar_translation_m;
  d.R[To] = d.R[C] * d.S_CTo;
  d.p[To] = d.p[C] + d.R[C] * m.mtp_translation_m;

  for (auto& body : d.J)
    for (auto& t : body) t = Twist{};

  // Hip: rotation axes of the 3-1-2 sequence in pelvis axes (Eqs. E.1-E.3), through the femoral head.
  const double c1 = std::cos(q[kHipFlexion]), s1 = std::sin(q[kHipFlexion]);
  const double c2 = std::cos(q[kHipAdduction]), s2 = std::sin(q[kHipAdduction]);
  const Vec3 hipAxes[3] = {Vec3(0.0, 0.0, 1.0), Vec3(c1, s1, 0.0), Vec3(-s1 * c2, c1 * c2, s2)};
  for (int j = 0; j < 3; ++j) {
    const Twist tw{hipAxes[j], -hipAxes[j].cross(d.p[F])};
    for (int b = F; b < kNumBodies; ++b) d.J[b][j] = tw;
  }

  // Knee: the tibia turns about its own z axis and slides along ^f r^t(knee) (Eq. 4.16).
  const Vec3 zKnee = d.R[F].col(2);  // femur z == tibia z == patella z
  const Twist kneeTw{zKnee, d.R[F] * d.dr_femur_tibia_dknee_m - zKnee.cross(d.p[T])};
  for (int b : {T, Pa, Ta, C, To}) d.J[b][kKneeAngle] = kneeTw;
  // The patella additionally turns by theta5(knee) about its own origin and slides along ^t r^pa(knee).
  {
    const Vec3 w5 = d.dtheta5_dknee * zKnee;
    Twist& pa = d.J[Pa][kKneeAngle];
    pa.w += w5;
    pa.v += d.R[T] * d.dr_tibia_patella_dknee_m - w5.cross(d.p[Pa]);
  }

  // Ankle, subtalar, MTP: single revolutes about fixed Euler axes through the child's origin (Appendix C).
  const Twist ankleTw = [&] {
    const Vec3 w = d.R[T] * m.ankle_axis;
    return Twist{w, -w.cross(d.p[Ta])};
  }();
  const Twist subtTw = [&] {
    const Vec3 w = d.R[Ta] * m.subtalar_axis;
    return Twist{w, -w.cross(d.p[C])};
  }();
  const Twist mtpTw = [&] {
    const Vec3 w = d.R[C] * m.mtp_axis;
    return Twist{w, -w.cross(d.p[To])};
  }();
  for (int b : {Ta, C, To}) d.J[b][kAnkleAngle] = ankleTw;
  for (int b : {C, To}) d.J[b][kSubtalarAngle] = subtTw;
  d.J[To][kMtpAngle] = mtpTw;
}

void computeKinematics(const Model& m, KinematicsData& d, const FrameCoordinates& f) noexcept {
  computePositionKinematics(m, d, f.q_rad);
  d.theta5_dot_rad_s = d.dtheta5_dknee * f.qdot_rad_s[kKneeAngle];  // Eq. E.7
  // Addition theorem of angular velocities (Eqs. 4.17-4.18): the sum of the twists' rotational parts.
  for (std::size_t b = 0; b < kNumBodies; ++b) {
    Vec3 w = Vec3::Zero();
    for (std::size_t j = 0; j < kNumCoords; ++j) w += d.J[b][j].w * f.qdot_rad_s[j];
    d.omega_rad_s[b] = w;
  }
}

}  // namespace lemmm
