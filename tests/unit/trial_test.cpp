// The bundled trial file (Appendix H) and the conversion of a trial into per-frame joint coordinates.
#include "lemmm/trial.hpp"

#include <cmath>

#include "test_support.hpp"

namespace lemmm {
namespace {

TEST(BundledTrial, HasSixtyNineFramesInEverySeries) {
  const auto j = test::bundledTrialJson();
  ASSERT_EQ(j["time"].size(), 69u);
  EXPECT_DOUBLE_EQ(j["time"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["time"][68].get<double>(), 0.972);
  EXPECT_EQ(j["foot_angles"], "film");
  EXPECT_EQ(j["units"]["angle"], "rad");
  for (const char* block : {"coordinates", "speeds"}) {
    EXPECT_EQ(j[block].size(), 7u) << block;
    for (auto it = j[block].begin(); it != j[block].end(); ++it) EXPECT_EQ(it.value().size(), 69u) << block << "/" << it.key();
  }
  EXPECT_EQ(j["torques"].size(), 6u);
  for (auto it = j["torques"].begin(); it != j["torques"].end(); ++it) EXPECT_EQ(it.value().size(), 69u) << it.key();
}

TEST(BundledTrial, SpotValuesOfAppendixH) {
  const auto j = test::bundledTrialJson();
  const auto& c = j["coordinates"];
  const auto& s = j["speeds"];
  const auto& t = j["torques"];
  // Hip angle block, column 1 (theta1), rows 1 and 14: -0.04189000, 0.42062400.
  EXPECT_DOUBLE_EQ(c["hip_flexion"][0].get<double>(), -0.04189);
  EXPECT_DOUBLE_EQ(c["hip_flexion"][13].get<double>(), 0.420624);
  // Knee angle block, rows 1 and 26: -0.81506900, 0.04014000.
  EXPECT_DOUBLE_EQ(c["knee_angle"][0].get<double>(), -0.815069);
  EXPECT_DOUBLE_EQ(c["knee_angle"][25].get<double>(), 0.04014);
  // Ankle film block row 1: 0.26529000 0.00000000 0.39554206 (D/PFlex printed plantarflexion-positive,
  // negated to Table 4.3's dorsiflexion-positive; MTP as printed).
  EXPECT_DOUBLE_EQ(c["ankle_angle"][0].get<double>(), -0.26529);
  EXPECT_DOUBLE_EQ(c["subtalar_angle"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(c["mtp_angle"][0].get<double>(), 0.39554206);
  // Hip velocity row 1: 2.39; MTP film velocity row 1: -0.76686001; ankle film velocity row 1: 2.29 -> -2.29.
  EXPECT_DOUBLE_EQ(s["hip_flexion"][0].get<double>(), 2.39);
  EXPECT_DOUBLE_EQ(s["mtp_angle"][0].get<double>(), -0.76686001);
  EXPECT_DOUBLE_EQ(s["ankle_angle"][0].get<double>(), -2.29);
  // Hip torque block is X, Y, Z: the flexion torque is the third column (row 1: 0 0 22.9).
  EXPECT_DOUBLE_EQ(t["hip_flexion"][0].get<double>(), 22.9);
  EXPECT_DOUBLE_EQ(t["hip_adduction"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t["hip_rotation"][0].get<double>(), 0.0);
  // Knee torque row 1: 7.0. Ankle torque block (D/PFlex, Inv/Ev, MTP) row 1: 1.6; peak plantarflexor moment
  // -89.8 N m in late stance (rows 60-61).
  EXPECT_DOUBLE_EQ(t["knee_angle"][0].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(t["ankle_angle"][0].get<double>(), 1.6);
  double minAnkle = 0.0;
  for (const auto& v : t["ankle_angle"]) minAnkle = std::min(minAnkle, v.get<double>());
  EXPECT_DOUBLE_EQ(minAnkle, -89.8);
}

TEST(BundledTrial, FootStartsPlantarflexedAtToeOffAndDorsiflexesInLateStance) {
  // The sign trap of Appendix H: the printed D/PFlex film angle is plantarflexion-positive (+15 deg at
  // toe-off). After the flip the foot is plantarflexed (negative) at toe-off (row 1) and dorsiflexed
  // (positive, about +7 deg) in late stance, as in Winter's data.
  const auto j = test::bundledTrialJson();
  const auto& a = j["coordinates"]["ankle_angle"];
  EXPECT_LT(a[0].get<double>() * 180 / M_PI, -14.0);
  double maxDorsi = -1.0;
  for (std::size_t i = 40; i < 60; ++i) maxDorsi = std::max(maxDorsi, a[i].get<double>());
  EXPECT_NEAR(maxDorsi * 180 / M_PI, 6.9, 1.0);
}

TEST(BundledTrial, PrintedSpeedsAgreeWithTheAngles) {
  // Central differences of the printed angles against the printed speeds (a misread digit shows as a spike).
  const Trial t = test::bundledTrial();
  for (int c : {kHipFlexion, kKneeAngle, kAnkleAngle, kMtpAngle}) {
    const auto& q = t.coordinates_rad[static_cast<std::size_t>(c)];
    const auto& qd = t.speeds_rad_s[static_cast<std::size_t>(c)];
    double rms = 0.0;
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
      const double fd = (q[i + 1] - q[i - 1]) / (2.0 / 69.9);
      EXPECT_LT(std::abs(fd - qd[i]), 0.13) << kCoordIds[static_cast<std::size_t>(c)] << " row " << i + 1;
      rms += (fd - qd[i]) * (fd - qd[i]);
    }
    EXPECT_LT(std::sqrt(rms / 67.0), 0.035) << kCoordIds[static_cast<std::size_t>(c)];
  }
}

TEST(PrepareTrial, ConvertsFilmAnglesAndTheirRatesExactly) {
  const Model& m = test::bundledModel();
  const Trial t = test::bundledTrial();
  const PreparedTrial p = prepareTrial(m, t);
  ASSERT_EQ(p.frames.size(), 69u);
  EXPECT_FALSE(p.anySpeedDerived());
  for (std::size_t i = 0; i < 69; ++i) {
    const double a = t.coordinates_rad[kAnkleAngle][i], ad = t.speeds_rad_s[kAnkleAngle][i];
    EXPECT_DOUBLE_EQ(p.frames[i].q_rad[kAnkleAngle], std::atan(0.9904 * std::tan(a)));
    const double k = 0.9904;
    const double exact = k / (std::cos(a) * std::cos(a)) / (1.0 + k * k * std::tan(a) * std::tan(a)) * ad;
    EXPECT_NEAR(p.frames[i].qdot_rad_s[kAnkleAngle], exact, 1e-12);
    EXPECT_DOUBLE_EQ(p.frames[i].q_rad[kHipFlexion], t.coordinates_rad[kHipFlexion][i]);
  }
}

TEST(PrepareTrial, DerivesMissingSpeedsFromTheCoordinates) {
  const Model& m = test::bundledModel();
  Trial t = test::bundledTrial();
  t.speeds_rad_s[kKneeAngle].clear();
  t.speeds_rad_s[kMtpAngle].clear();
  const PreparedTrial p = prepareTrial(m, t);
  EXPECT_TRUE(p.speed_derived[kKneeAngle]);
  EXPECT_TRUE(p.speed_derived[kMtpAngle]);
  EXPECT_FALSE(p.speed_derived[kHipFlexion]);
  // The derivative of the natural spline through the knee angles is close to Winter's printed speeds (his
  // own differentiation of smoothed data; the printed times are rounded to 1 ms).
  const Trial given = test::bundledTrial();
  double worst = 0.0, sq = 0.0;
  for (std::size_t i = 2; i + 2 < 69; ++i) {
    const double d = p.frames[i].qdot_rad_s[kKneeAngle] - given.speeds_rad_s[kKneeAngle][i];
    worst = std::max(worst, std::abs(d));
    sq += d * d;
  }
  EXPECT_LT(worst, 0.35);
  EXPECT_LT(std::sqrt(sq / 65.0), 0.12);
  // Film-angle rates are derived as film-angle rates, then converted.
  const NaturalCubicSpline s(t.time_s, t.coordinates_rad[kMtpAngle]);
  const double a = t.coordinates_rad[kMtpAngle][30];
  EXPECT_NEAR(p.frames[30].qdot_rad_s[kMtpAngle], filmToJointRate(1.2280, a, s.eval(t.time_s[30]).slope), 1e-14);
}

TEST(PrepareTrial, AbsentCoordinatesAreZero) {
  const Model& m = test::bundledModel();
  Trial t;
  t.time_s = {0.0, 0.1, 0.2};
  t.coordinates_rad[kKneeAngle] = {-0.1, -0.2, -0.3};
  const PreparedTrial p = prepareTrial(m, t);
  for (const auto& f : p.frames) {
    EXPECT_EQ(f.q_rad[kHipFlexion], 0.0);
    EXPECT_EQ(f.qdot_rad_s[kHipFlexion], 0.0);
  }
  EXPECT_NEAR(p.frames[1].qdot_rad_s[kKneeAngle], -1.0, 1e-12);  // linear data: exact slope
  Trial single;
  single.time_s = {0.0};
  single.coordinates_rad[kKneeAngle] = {-0.3};
  EXPECT_THROW(prepareTrial(m, single), std::invalid_argument);
}

}  // namespace
}  // namespace lemmm
