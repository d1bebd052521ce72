// Geometry stage against the identities of DESIGN section 3, the muscle actions of thesis Section 3.4,
// and the size of Delp's wrap-point switches.
#include "lemmm/geometry.hpp"

#include <cstdint>

#include <cmath>

#include "lemmm/model_transforms.hpp"
#include "test_support.hpp"

namespace lemmm {
namespace {

constexpr int kPoses = 60;  // >= 50 random poses (issue 3)

// Moment arms are -dL/dq (DESIGN section 3) at kPoses random poses of `m`; returns the worst error (m).
double checkMomentArmsAgainstFiniteDifferences(const Model& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Data g(m);
  double worst = 0.0;
  for (int t = 0; t < kPoses; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m);
    computeGeometry(m, g, f);
    for (int i = 0; i < static_cast<int>(m.muscles.size()); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      for (int c = 0; c < kNumCoords; ++c) {
        const auto uc = static_cast<std::size_t>(c);
        if (!m.muscles[ui].crosses[uc]) {
          EXPECT_EQ(g.geometry[ui].moment_arm_m[uc], 0.0) << m.muscles[ui].id << " does not cross " << kCoordIds[uc];
          continue;
        }
        const double h = 1e-6;  // central difference: truncation ~h^2 L''' ~ 1e-13 m, rounding ~1e-16/h
        auto qp = f.q_rad, qm = f.q_rad;
        qp[uc] += h;
        qm[uc] -= h;
        const double fd = -(calcMtLength(m, i, qp) - calcMtLength(m, i, qm)) / (2 * h);
        const double err = std::abs(fd - g.geometry[ui].moment_arm_m[uc]);
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-6) << m.muscles[ui].id << " " << kCoordIds[uc];
      }
    }
  }
  return worst;
}

TEST(Geometry, MomentArmsAreMinusTheDerivativeOfLength) {
  const double worst = checkMomentArmsAgainstFiniteDifferences(test::bundledModel(), 1993);
  EXPECT_LT(worst, 1e-8) << "worst moment-arm error " << worst << " m";
}

// The identities hold for any model (issue 13): a subject scaled non-uniformly, every segment with three
// different factors, so that no error can hide behind a factor that commutes with the rotations.
SegmentScales nonUniformScales() {
  SegmentScales f;
  f[Body::Pelvis] = Vec3(1.08, 0.93, 1.12);
  f[Body::Femur] = Vec3(0.91, 1.17, 1.04);
  f[Body::Patella] = Vec3(1.05, 0.97, 0.9);
  f[Body::Tibia] = Vec3(1.1, 0.86, 0.95);
  f[Body::Talus] = Vec3(0.94, 1.06, 1.13);
  f[Body::Calcaneus] = Vec3(1.15, 0.9, 1.02);
  f[Body::Toes] = Vec3(0.88, 1.1, 0.97);
  return f;
}

TEST(Geometry, MomentArmsAreMinusTheDerivativeOfLengthOnANonUniformlyScaledModel) {
  const auto scaled = scaleModel(test::bundledModel(), nonUniformScales());
  const double worst = checkMomentArmsAgainstFiniteDifferences(*scaled, 2024);
  EXPECT_LT(worst, 1e-8) << "worst moment-arm error " << worst << " m";
}

TEST(Geometry, ShorteningVelocityIsTheRateOfLengthAlongTheMotion) {
  const Model& m = test::bundledModel();
  std::mt19937_64 rng(42);
  Data g(m);
  for (int t = 0; t < kPoses; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m);
    computeGeometry(m, g, f);
    const double h = 1e-6;
    auto qp = f.q_rad, qm = f.q_rad;
    for (std::size_t c = 0; c < kNumCoords; ++c) {
      qp[c] += h * f.qdot_rad_s[c];
      qm[c] -= h * f.qdot_rad_s[c];
    }
    for (int i = 0; i < static_cast<int>(m.muscles.size()); ++i) {
      const auto& mg = g.geometry[static_cast<std::size_t>(i)];
      double sum = 0.0;
      for (std::size_t c = 0; c < kNumCoords; ++c) sum += mg.moment_arm_m[c] * f.qdot_rad_s[c];
      EXPECT_NEAR(mg.mt_shortening_velocity_m_s, sum, 1e-15);
      const double fd = -(calcMtLength(m, i, qp) - calcMtLength(m, i, qm)) / (2 * h);
      EXPECT_NEAR(mg.mt_shortening_velocity_m_s, fd, 1e-7) << m.muscles[static_cast<std::size_t>(i)].id;
    }
  }
}

TEST(Geometry, ShorteningVelocityMatchesLengthChangesAlongTheResampledTrial) {
  const Model& m = test::bundledModel();
  const test::ResampledTrial traj(m);
  Data g(m), gp(m), gm(m);
  const double dt = 2e-6;
  int compared = 0;
  test::forEachResampledSample(m, traj, 0.0013, dt, [&](double t, const FrameCoordinates& f, const FrameCoordinates& fp, const FrameCoordinates& fm) {
    computeGeometry(m, g, f);
    computeGeometry(m, gp, fp);
    computeGeometry(m, gm, fm);
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      const double fd = -(gp.geometry[i].mt_length_m - gm.geometry[i].mt_length_m) / (2 * dt);
      // Truncation (dt^2/6) L''' : the spline's third derivative jumps at the trial's knots, where |L'''|
      // reaches ~1e3 m/s^3: < 1e-9 m/s; rounding 1e-16 m / dt: 5e-11 m/s.
      EXPECT_NEAR(g.geometry[i].mt_shortening_velocity_m_s, fd, 1e-8) << m.muscles[i].id << " t=" << t;
      ++compared;
    }
  });
  EXPECT_GT(compared, 43 * 600);
}

TEST(Geometry, AnkleMomentArmIsTheMomentVectorOnTheAnkleAxis) {
  const Model& m = test::bundledModel();
  std::mt19937_64 rng(6);
  Data g(m);
  for (int t = 0; t < kPoses; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m);
    computeGeometry(m, g, f);
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      if (!m.muscles[i].crosses[kAnkleAngle]) continue;
      // The moment vector is in tibia axes, where the ankle axis (Eq. C.6) is fixed.
      EXPECT_NEAR(g.geometry[i].moment_vectors[MomentJoint::Ankle].dot(m.ankle_axis), g.geometry[i].moment_arm_m[kAnkleAngle], 1e-14)
          << m.muscles[i].id;
    }
  }
}

TEST(Geometry, HipMomentArmsAreTheMomentVectorOnTheEulerAxes) {
  const Model& m = test::bundledModel();
  std::mt19937_64 rng(8);
  Data g(m);
  for (int t = 0; t < kPoses; ++t) {
    const FrameCoordinates f = test::randomPose(rng, m);
    computeGeometry(m, g, f);
    const double t1 = f.q_rad[0], t2 = f.q_rad[1];
    // The 3-1-2 sequence's axes in pelvis axes (Eqs. E.1-E.3).
    const Vec3 axes[3] = {Vec3::UnitZ(), Vec3(std::cos(t1), std::sin(t1), 0.0),
                          Vec3(-std::sin(t1) * std::cos(t2), std::cos(t1) * std::cos(t2), std::sin(t2))};
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      if (!m.muscles[i].crosses[kHipFlexion]) continue;
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(g.geometry[i].moment_vectors[MomentJoint::Hip].dot(axes[a]), g.geometry[i].moment_arm_m[static_cast<std::size_t>(a)], 1e-14)
            << m.muscles[i].id << " axis " << a;
    }
  }
}

// Section 3.4's description of each muscle, as (muscle, coordinate, sign of the moment arm). Signs follow
// Table 4.3: flexion, adduction, internal rotation, knee extension, dorsiflexion, inversion, MTP extension
// are positive.
struct Action {
  const char* muscle;
  int coord;
  int sign;
  const char* text;
};
constexpr Action kActions[] = {
    {"glut_med1", kHipAdduction, -1, "abducts"},
    {"glut_med1", kHipRotation, +1, "medially rotates"},
    {"glut_med2", kHipAdduction, -1, "abducts"},
    {"glut_med2", kHipRotation, +1, "medially rotates"},
    {"glut_med3", kHipAdduction, -1, "abducts"},
    {"glut_med3", kHipRotation, +1, "medially rotates"},
    {"glut_min1", kHipAdduction, -1, "abducts"},
    {"glut_min1", kHipRotation, +1, "medially rotates"},
    {"glut_min2", kHipAdduction, -1, "abducts"},
    {"glut_min2", kHipRotation, +1, "medially rotates"},
    {"glut_min3", kHipAdduction, -1, "abducts"},
    {"glut_min3", kHipRotation, +1, "medially rotates"},
    {"glut_max1", kHipFlexion, -1, "extends"},
    {"glut_max1", kHipRotation, -1, "laterally rotates"},
    {"glut_max2", kHipFlexion, -1, "extends"},
    {"glut_max2", kHipRotation, -1, "laterally rotates"},
    {"glut_max3", kHipFlexion, -1, "extends"},
    {"glut_max3", kHipRotation, -1, "laterally rotates"},
    {"add_mag1", kHipAdduction, +1, "adducts"},
    {"add_mag2", kHipAdduction, +1, "adducts"},
    {"add_mag3", kHipAdduction, +1, "adducts"},
    {"add_long", kHipAdduction, +1, "adducts"},
    {"add_long", kHipFlexion, +1, "flexes"},
    {"add_long", kHipRotation, +1, "medially rotates"},
    {"add_brev", kHipAdduction, +1, "adducts"},
    {"pect", kHipFlexion, +1, "flexes"},
    {"pect", kHipAdduction, +1, "adducts"},
    {"pect", kHipRotation, +1, "medially rotates"},
    {"iliacus", kHipFlexion, +1, "flexes"},
    {"psoas", kHipFlexion, +1, "flexes"},
    {"quad_fem", kHipAdduction, +1, "adducts"},
    {"quad_fem", kHipRotation, -1, "rotates laterally"},
    {"gem", kHipRotation, -1, "rotates laterally"},
    {"peri", kHipRotation, -1, "laterally rotates"},
    {"peri", kHipAdduction, +1, "adducts"},
    {"rect_fem", kKneeAngle, +1, "extends the lower leg"},
    {"rect_fem", kHipFlexion, +1, "flexes the thigh"},
    {"semimem", kKneeAngle, -1, "flexes the lower leg"},
    {"semimem", kHipFlexion, -1, "extends the thigh"},
    {"semimem", kHipAdduction, +1, "adducts the thigh"},
    {"semimem", kHipRotation, +1, "medially rotates the thigh"},
    {"semiten", kKneeAngle, -1, "flexes the lower leg"},
    {"semiten", kHipFlexion, -1, "extends the thigh"},
    {"semiten", kHipAdduction, +1, "adducts the thigh"},
    {"semiten", kHipRotation, +1, "medially rotates the thigh"},
    {"bifemlh", kKneeAngle, -1, "flexes the lower leg"},
    {"bifemlh", kHipFlexion, -1, "extends the thigh"},
    {"bifemlh", kHipAdduction, +1, "adducts the thigh"},
    {"grac", kKneeAngle, -1, "flexes the lower leg"},
    {"grac", kHipAdduction, +1, "adducts the thigh"},
    {"sar", kKneeAngle, -1, "flexes the lower leg"},
    {"sar", kHipFlexion, +1, "flexes the thigh"},
    {"sar", kHipRotation, -1, "laterally rotates the thigh"},
    {"tfl", kHipFlexion, +1, "flexes"},
    {"tfl", kHipAdduction, -1, "abducts"},
    {"tfl", kHipRotation, +1, "medially rotates"},
    {"vas_med", kKneeAngle, +1, "extends"},
    {"vas_int", kKneeAngle, +1, "extends"},
    {"vas_lat", kKneeAngle, +1, "extends"},
    {"bifemsh", kKneeAngle, -1, "flexes"},
    {"med_gas", kKneeAngle, -1, "flexes leg"},
    {"med_gas", kAnkleAngle, -1, "plantar flexes"},
    {"lat_gas", kKneeAngle, -1, "flexes leg"},
    {"lat_gas", kAnkleAngle, -1, "plantar flexes"},
    {"soleus", kAnkleAngle, -1, "plantar flexes"},
    {"tib_post", kSubtalarAngle, +1, "inverts"},
    {"flex_dig", kMtpAngle, -1, "flexes toes"},
    {"flex_hal", kMtpAngle, -1, "flexes the big toe"},
    {"per_brev", kSubtalarAngle, -1, "everts"},
    {"per_long", kSubtalarAngle, -1, "everts"},
    {"per_long", kAnkleAngle, -1, "plantar flexes"},
    {"tib_ant", kAnkleAngle, +1, "dorsiflexes"},
    {"per_tert", kSubtalarAngle, -1, "everts"},
    {"per_tert", kAnkleAngle, +1, "dorsiflexes"},
    {"ext_dig", kMtpAngle, +1, "extends toes"},
    {"ext_hal", kMtpAngle, +1, "extends the big toe"},
};

// Where Delp's geometry disagrees with the textbook description, with the measured moment arm (m) at the
// neutral pose and at 60 deg of knee flexion, checked against gait2392's points (the hip-only muscles'
// points are identical there and give the same arms to 0.1 mm).
struct Exception {
  const char* muscle;
  int coord;
  double neutral_m;  // NaN: the description holds at this pose
  double knee60_m;
  const char* reason;
};
constexpr double kNo = std::numeric_limits<double>::quiet_NaN();
constexpr Exception kExceptions[] = {
    {"glut_med2", kHipRotation, -0.00730, -0.00730,
     "middle compartment lies behind the rotation axis in Delp's geometry: external rotator (gait2392: -0.0073 m)"},
    {"glut_med3", kHipRotation, -0.02966, -0.02966, "posterior compartment rotates the hip externally in this geometry (gait2392: -0.0297 m)"},
    {"glut_min3", kHipRotation, -0.00777, -0.00777, "posterior compartment rotates the hip externally in this geometry (gait2392: -0.0078 m)"},
    {"peri", kHipAdduction, -0.01978, -0.01978, "piriformis abducts at a neutral hip; it adducts only in flexion (gait2392: -0.0198 m)"},
    {"semiten", kHipRotation, -0.00019, -0.00160,
     "rotation arm below 2 mm either way: Delp's points put the line just lateral of the axis; gait2392's "
     "revised hamstring points give +0.0005 m"},
    {"sar", kKneeAngle, +0.00037, kNo, "sartorius runs almost through the knee's axis at full extension (0.4 mm); it flexes from about 5 deg on"},
};

TEST(Geometry, PrimaryActionsHaveTheSignsOfSection34) {
  const Model& m = test::bundledModel();
  Data g(m);
  for (double knee : {0.0, -60.0 * M_PI / 180.0}) {
    FrameCoordinates f;
    f.q_rad[kKneeAngle] = knee;
    computeGeometry(m, g, f);
    for (const Action& a : kActions) {
      const auto idx = m.muscleIndex(a.muscle);
      ASSERT_TRUE(idx) << a.muscle;
      const double r = g.geometry[static_cast<std::size_t>(*idx)].moment_arm_m[static_cast<std::size_t>(a.coord)];
      const Exception* ex = nullptr;
      for (const Exception& e : kExceptions)
        if (std::string(e.muscle) == a.muscle && e.coord == a.coord) ex = &e;
      const double expected = ex ? (knee == 0.0 ? ex->neutral_m : ex->knee60_m) : kNo;
      if (!std::isnan(expected)) {
        EXPECT_NEAR(r, expected, 5e-6) << a.muscle << " " << kCoordIds[static_cast<std::size_t>(a.coord)] << ": " << ex->reason;
        EXPECT_LT(r * a.sign, 0.0) << "exception no longer needed: " << a.muscle;
      } else {
        EXPECT_GT(r * a.sign, 0.0) << a.muscle << " " << a.text << " (" << kCoordIds[static_cast<std::size_t>(a.coord)] << " moment arm " << r
                                   << " m at knee " << knee << " rad)";
      }
    }
  }
}

// Delp's conditional wrap points make L^MT jump where they switch: the jump is the difference between
// passing through the wrap point and the straight segment it replaces. Every switch inside the knee's range
// is listed with its bound (the largest jump over random poses, measured, is below it):
//  - the flexion-side switches: 0.2 mm, under 0.5 % of the shortest optimal fiber length of these muscles
//    (the gastrocnemii's 4.5 cm): Delp put those points within digitizing accuracy of the straight path;
//  - the gastrocnemii's switch at +0.10 rad (5.7 deg of hyperextension), where the femoral wrap point is
//    dropped: 4.2 mm measured, bound 5 mm. It lies beyond the thesis' gait trial (knee at most +0.04 rad)
//    and is Delp's data, kept as it is; docs/deviations.md records it.
struct WrapSwitch {
  const char* muscle;
  double knee_rad;
  double bound_m;
};
constexpr WrapSwitch kSwitches[] = {
    {"rect_fem", -1.46, 2e-4}, {"vas_med", -1.21, 2e-4}, {"vas_med", -1.78, 2e-4}, {"vas_int", -1.42, 2e-4}, {"vas_lat", -1.21, 2e-4},
    {"vas_lat", -1.92, 2e-4},  {"med_gas", -0.77, 2e-4}, {"lat_gas", -0.77, 2e-4}, {"med_gas", 0.10, 5e-3},  {"lat_gas", 0.10, 5e-3},
};

TEST(Geometry, WrapSwitchJumpsStayBelowTheirBounds) {
  const Model& m = test::bundledModel();
  const auto& knee = m.coordinates[kKneeAngle];
  // Every switch of the model inside the knee range is in the table.
  int switches = 0;
  for (const Muscle& mu : m.muscles)
    for (const PathPoint& p : mu.path)
      if (p.active)
        for (double edge : {p.active->min_rad, p.active->max_rad})
          if (edge >= knee.min_rad && edge <= knee.max_rad) {
            ++switches;
            bool listed = false;
            for (const WrapSwitch& w : kSwitches) listed = listed || (mu.id == w.muscle && w.knee_rad == edge);
            EXPECT_TRUE(listed) << mu.id << " switch at " << edge;
          }
  EXPECT_EQ(switches, static_cast<int>(std::size(kSwitches)));
  std::mt19937_64 rng(99);
  for (const WrapSwitch& w : kSwitches) {
    const int i = *m.muscleIndex(w.muscle);
    double worst = 0.0;
    for (int pose = 0; pose < 50; ++pose) {
      auto q = test::randomPose(rng, m, 0.0).q_rad;
      if (pose == 0) q.fill(0.0);
      q[kKneeAngle] = w.knee_rad - 1e-9;
      const double below = calcMtLength(m, i, q);
      q[kKneeAngle] = w.knee_rad + 1e-9;
      worst = std::max(worst, std::abs(calcMtLength(m, i, q) - below));
    }
    EXPECT_LT(worst, w.bound_m) << w.muscle << " at " << w.knee_rad;
    EXPECT_GT(worst, 0.0) << w.muscle << " at " << w.knee_rad << ": the switch should be visible";
  }
}

TEST(Geometry, OnlyTheMuscleCrossingAJointHasAMomentVectorThere) {
  const Model& m = test::bundledModel();
  for (const Muscle& mu : m.muscles) {
    EXPECT_EQ(mu.has_moment_vector[0], mu.number <= 27) << mu.id;
    EXPECT_EQ(mu.has_moment_vector[1], mu.number >= 21 && mu.number <= 33) << mu.id;
    EXPECT_EQ(mu.has_moment_vector[2], mu.number >= 32) << mu.id;
  }
}

}  // namespace
}  // namespace lemmm
