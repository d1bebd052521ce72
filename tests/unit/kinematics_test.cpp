// Shifters (Appendix B/C), knee kinematic functions (Appendix A), Jacobian twists and angular velocities
// (Appendix E) against their definitions and finite differences.
#include "lemmm/kinematics.hpp"

#include "test_support.hpp"

namespace lemmm {
namespace {

Vec3 vee(const Mat3& W) { return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) * 0.5; }

TEST(KneeSplines, PassThroughTheirControlPoints) {
  const Model& m = test::bundledModel();
  for (const NaturalCubicSpline* s :
       {&m.knee.femur_tibia_x, &m.knee.femur_tibia_y, &m.knee.tibia_patella_x, &m.knee.tibia_patella_y, &m.knee.tibia_patella_rz}) {
    for (std::size_t i = 0; i < s->knots().size(); ++i) EXPECT_NEAR(s->value(s->knots()[i]), s->values()[i], 1e-15);
  }
}

TEST(KneeSplines, FemurTibiaYIsACubicSplineNotTheThesisLinearInterpolation) {
  // DESIGN section 10 item 3: CreateSplines never builds FemTibty's spline, so the thesis interpolates it
  // linearly; we use the natural cubic spline FemTib intends. Between knots the two differ.
  const Model& m = test::bundledModel();
  const auto& s = m.knee.femur_tibia_y;
  const double a = s.knots()[0], b = s.knots()[1];
  const double mid = 0.5 * (a + b);
  const double linear = 0.5 * (s.values()[0] + s.values()[1]);
  EXPECT_GT(std::abs(s.value(mid) - linear), 1e-5);
  EXPECT_NE(s.secondDerivatives()[2], 0.0);
}

TEST(Shifters, HipShifterIsTheThreeOneTwoSequence) {
  for (double t1 : {-0.3, 0.2, 1.1})
    for (double t2 : {-0.4, 0.05})
      for (double t3 : {-0.2, 0.6}) {
        const Mat3 S = shifterHip312(t1, t2, t3);
        const Mat3 R =
            (Eigen::AngleAxisd(t1, Vec3::UnitZ()) * Eigen::AngleAxisd(t2, Vec3::UnitX()) * Eigen::AngleAxisd(t3, Vec3::UnitY())).toRotationMatrix();
        EXPECT_TRUE(S.isApprox(R, 1e-14));
      }
}

TEST(Shifters, EulerShifterIsARotationAboutItsAxis) {
  const Vec3 axis = Vec3(-0.105, -0.174, 0.979).normalized();
  for (double a : {-0.7, 0.0, 0.3, 1.2}) {
    const Mat3 S = shifterEuler(axis, a);
    EXPECT_TRUE(S.isApprox(Eigen::AngleAxisd(a, axis).toRotationMatrix(), 1e-14));
    EXPECT_TRUE((S * axis).isApprox(axis, 1e-14));
  }
}

TEST(Shifters, AreOrthonormalWithDeterminantOneAtRandomPoses) {
  const Model& m = test::bundledModel();
  std::mt19937_64 rng(20261214);
  KinematicsData k;
  for (int t = 0; t < 60; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m, 0.0);
    computeKinematics(m, k, f);
    for (const Mat3* S : {&k.S_PF, &k.S_FT, &k.S_TPa, &k.S_TTa, &k.S_TaC, &k.S_CTo}) {
      EXPECT_LT((S->transpose() * *S - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_NEAR(S->determinant(), 1.0, 1e-14);
    }
    for (const Mat3& R : k.R) {
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    }
  }
}

TEST(Shifters, ThePrintedSubtalarAxisWouldNotBeOrthogonal) {
  // Why the loader normalises the Euler axes (DESIGN section 2, section 10 item 2).
  const Mat3 S = shifterEuler(Vec3(0.781, 0.600, -0.120), 0.5);
  EXPECT_GT((S.transpose() * S - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Kinematics, TwistsAreThePartialDerivativesOfPointPositions) {
  const Model& m = test::bundledModel();
  std::mt19937_64 rng(7);
  const Vec3 local(0.031, -0.052, 0.017);
  KinematicsData k, kp, km;
  for (int t = 0; t < 40; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m, 0.0);
    computePositionKinematics(m, k, f.q_rad);
    for (int j = 0; j < kNumCoords; ++j) {
      auto qp = f.q_rad, qm = f.q_rad;
      const double h = 1e-6;
      qp[static_cast<std::size_t>(j)] += h;
      qm[static_cast<std::size_t>(j)] -= h;
      computePositionKinematics(m, kp, qp);
      computePositionKinematics(m, km, qm);
      for (int b = 0; b < kNumBodies; ++b) {
        const auto ub = static_cast<std::size_t>(b);
        const Vec3 fd = ((kp.R[ub] * local + kp.p[ub]) - (km.R[ub] * local + km.p[ub])) / (2 * h);
        const Vec3 an = k.J[ub][static_cast<std::size_t>(j)].pointDerivative(k.R[ub] * local + k.p[ub]);
        EXPECT_LT((fd - an).norm(), 1e-8) << "body " << b << " coordinate " << j;
      }
    }
  }
}

TEST(Kinematics, AngularVelocitiesMatchFiniteDifferencesOfTheShifters) {
  const Model& m = test::bundledModel();
  std::mt19937_64 rng(11);
  KinematicsData k, kp, km;
  for (int t = 0; t < 40; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m, 0.0);
    computeKinematics(m, k, f);
    const double h = 1e-6;
    auto qp = f.q_rad, qm = f.q_rad;
    for (std::size_t j = 0; j < kNumCoords; ++j) {
      qp[j] += h * f.qdot_rad_s[j];
      qm[j] -= h * f.qdot_rad_s[j];
    }
    computePositionKinematics(m, kp, qp);
    computePositionKinematics(m, km, qm);
    for (std::size_t b = 0; b < kNumBodies; ++b) {
      const Mat3 Rdot = (kp.R[b] - km.R[b]) / (2 * h);
      EXPECT_LT((vee(Rdot * k.R[b].transpose()) - k.omega_rad_s[b]).norm(), 1e-7) << "body " << b;
    }
    // Eq. E.4: femur relative to pelvis in pelvis axes.
    const double t1 = f.q_rad[0], t2 = f.q_rad[1];
    const auto& qd = f.qdot_rad_s;
    const Vec3 e4(qd[1] * std::cos(t1) - qd[2] * std::sin(t1) * std::cos(t2), qd[1] * std::sin(t1) + qd[2] * std::cos(t1) * std::cos(t2),
                  qd[0] + qd[2] * std::sin(t2));
    EXPECT_LT((k.omega_rad_s[1] - e4).norm(), 1e-13);
    // Eq. E.7: theta5-dot from the patella spline's slope.
    EXPECT_NEAR(k.theta5_dot_rad_s, m.knee.tibia_patella_rz.eval(f.q_rad[kKneeAngle]).slope * qd[kKneeAngle], 1e-15);
  }
}

TEST(FilmAngles, RateIsTheExactDerivativeNotTheThesisFormula) {
  for (double k : {0.9904, 1.2517, 1.2280})
    for (double a : {-0.9, -0.3, 0.0, 0.2, 0.7}) {
      const double ad = 1.7, h = 1e-6;
      const double fd = (filmToJointAngle(k, a + h * ad) - filmToJointAngle(k, a - h * ad)) / (2 * h);
      EXPECT_NEAR(filmToJointRate(k, a, ad), fd, 1e-8);
      // Eq. E.9 as printed and coded: k sec^2 a / (1 + k tan a) — wrong except where tan a = 0 or 1/k... .
      const double thesis = k / (std::cos(a) * std::cos(a)) / (1.0 + k * std::tan(a)) * ad;
      if (std::abs(a) > 0.1) {
        EXPECT_GT(std::abs(thesis - fd), 1e-3) << k << " " << a;
      }
    }
}

}  // namespace
}  // namespace lemmm
