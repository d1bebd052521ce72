// assembleTrial and toTrial (formats/src/trial_assembly.cpp): the fixtures against the bundled trial,
// sides and names, degrees, ignored columns, and the pairing of rows by time.
#include "lemmm/formats/trial_assembly.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "formats_fixtures.hpp"
#include "lemmm/units.hpp"
#include "test_support.hpp"

namespace lemmm::formats {
namespace {

using test::expectFormatError;
using test::readFixture;

constexpr std::size_t kShift = 34;  // the fixtures' left leg is the right leg shifted by 34 rows
// The IK fixture prints degrees with 8 decimals: half a unit of the last one, in radians, plus a few ulps.
constexpr double kDegreesPrintTol_rad = 0.5e-8 * std::numbers::pi / 180.0 + 1e-15;

struct Fixtures {
  StorageTable ik = readStorage(readFixture("opensim/gait2392_ik.mot"), "kinematics");
  StorageTable id = readStorage(readFixture("opensim/gait2392_id.sto"), "kinetics");
};

// The bundled trial's coordinates in the joint convention (its foot angles are film angles).
std::array<std::vector<double>, kNumCoords> bundledJointCoordinates() {
  const Model& m = lemmm::test::bundledModel();
  const Trial t = lemmm::test::bundledTrial();
  std::array<std::vector<double>, kNumCoords> q;
  for (std::size_t c = 0; c < kNumCoords; ++c)
    for (double v : t.coordinates_rad[c]) q[c].push_back(toJointAngle(m, t.foot_angles, static_cast<int>(c), v));
  return q;
}

TEST(TrialAssembly, TheFixturesGiveTheBundledTrialOnTheRightAndItsShiftOnTheLeft) {
  const Fixtures f;
  const AssembledTrial a = assembleTrial(f.ik, &f.id);
  const Trial bundled = lemmm::test::bundledTrial();
  const auto q = bundledJointCoordinates();
  EXPECT_EQ(a.time_s, bundled.time_s);  // "%16.8f" of a millisecond time prints it exactly
  EXPECT_TRUE(a.suffixed);
  ASSERT_TRUE(a.sides[0] && a.sides[1]);
  const std::size_t n = bundled.time_s.size();
  for (std::size_t c = 0; c < kNumCoords; ++c) {
    ASSERT_EQ(a.sides[0]->coordinates_rad[c].size(), n);
    ASSERT_EQ(a.sides[1]->coordinates_rad[c].size(), n);
    for (std::size_t r = 0; r < n; ++r) {
      EXPECT_NEAR(a.sides[0]->coordinates_rad[c][r], q[c][r], kDegreesPrintTol_rad) << kCoordIds[c] << " row " << r;
      EXPECT_NEAR(a.sides[1]->coordinates_rad[c][r], q[c][(r + kShift) % n], kDegreesPrintTol_rad) << kCoordIds[c] << " row " << r;
    }
  }
  // Torques print exactly ("%.8f" of one-decimal numbers) and are never scaled: equal, not near.
  for (std::size_t c = 0; c < kNumTorqueCoords; ++c)
    for (std::size_t r = 0; r < n; ++r) {
      EXPECT_EQ(a.sides[0]->torques_Nm[c][r], bundled.torques_Nm[c][r]) << kCoordIds[c] << " row " << r;
      EXPECT_EQ(a.sides[1]->torques_Nm[c][r], bundled.torques_Nm[c][(r + kShift) % n]) << kCoordIds[c] << " row " << r;
    }
}

TEST(TrialAssembly, DegreesAreConvertedAndTheTolerancesAreTight) {
  // The fixture's first hip flexion is -2.40012020 deg: exactly that times pi/180, and -0.04189 rad to
  // within the print's half unit (the bound kDegreesPrintTol_rad is met, and a wrong scale is not).
  const Fixtures f;
  const AssembledTrial a = assembleTrial(f.ik, nullptr);
  EXPECT_EQ(a.sides[0]->coordinates_rad[kHipFlexion][0], -2.4001202 * (std::numbers::pi / 180.0));
  EXPECT_NEAR(a.sides[0]->coordinates_rad[kHipFlexion][0], -0.04189, kDegreesPrintTol_rad);
  StorageTable radians = f.ik;
  radians.in_degrees = false;
  EXPECT_EQ(assembleTrial(radians, nullptr).sides[0]->coordinates_rad[kHipFlexion][0], -2.4001202);
}

TEST(TrialAssembly, IgnoredColumnsAreListedKinematicsFirst) {
  const Fixtures f;
  const AssembledTrial a = assembleTrial(f.ik, &f.id);
  const std::vector<std::string> expected = {"pelvis_tilt",
                                             "pelvis_list",
                                             "pelvis_rotation",
                                             "pelvis_tx",
                                             "pelvis_ty",
                                             "pelvis_tz",
                                             "knee_angle_r_beta",
                                             "knee_angle_l_beta",
                                             "lumbar_extension",
                                             "lumbar_bending",
                                             "lumbar_rotation",
                                             "arm_flex_r",
                                             "arm_add_r",
                                             "arm_rot_r",
                                             "elbow_flex_r",
                                             "pro_sup_r",
                                             "arm_flex_l",
                                             "arm_add_l",
                                             "arm_rot_l",
                                             "elbow_flex_l",
                                             "pro_sup_l",
                                             "pelvis_tilt_moment",
                                             "pelvis_list_moment",
                                             "pelvis_rotation_moment",
                                             "pelvis_tx_force",
                                             "pelvis_ty_force",
                                             "pelvis_tz_force",
                                             "lumbar_extension_moment",
                                             "lumbar_bending_moment",
                                             "lumbar_rotation_moment",
                                             "mtp_angle_r_moment",
                                             "mtp_angle_l_moment"};
  EXPECT_EQ(a.ignored_columns, expected);
}

TEST(TrialAssembly, ToTrialGivesOneLegInTheJointConventionWithoutSpeeds) {
  const Fixtures f;
  const AssembledTrial a = assembleTrial(f.ik, &f.id);
  const Trial left = toTrial(a, Side::Left);
  EXPECT_EQ(left.foot_angles, FootAngles::Joint);
  EXPECT_EQ(left.time_s, a.time_s);
  EXPECT_EQ(left.coordinates_rad[kKneeAngle], a.sides[1]->coordinates_rad[kKneeAngle]);
  EXPECT_EQ(left.torques_Nm[kAnkleAngle], a.sides[1]->torques_Nm[kAnkleAngle]);
  for (const auto& s : left.speeds_rad_s) EXPECT_TRUE(s.empty());
  // The core takes it as it is: the speeds are derived.
  EXPECT_TRUE(prepareTrial(lemmm::test::bundledModel(), left).anySpeedDerived());
}

TEST(TrialAssembly, UnsuffixedNamesMeanTheRightLeg) {
  const StorageTable ik = readStorage("x\ninDegrees=no\nendheader\ntime\tknee_angle\thip_flexion\n0\t-0.5\t0.2\n1\t-0.6\t0.3\n", "kinematics");
  const StorageTable id = readStorage("y\nendheader\ntime\tknee_angle_moment\n0\t10\n1\t11\n", "kinetics");
  const AssembledTrial a = assembleTrial(ik, &id);
  EXPECT_FALSE(a.suffixed);
  ASSERT_TRUE(a.sides[0]);
  EXPECT_FALSE(a.sides[1]);
  EXPECT_EQ(a.sides[0]->coordinates_rad[kKneeAngle], (std::vector<double>{-0.5, -0.6}));
  EXPECT_EQ(a.sides[0]->coordinates_rad[kHipFlexion], (std::vector<double>{0.2, 0.3}));
  EXPECT_TRUE(a.sides[0]->coordinates_rad[kAnkleAngle].empty());
  EXPECT_EQ(a.sides[0]->torques_Nm[kKneeAngle], (std::vector<double>{10.0, 11.0}));
  EXPECT_TRUE(a.sides[0]->torques_Nm[kHipFlexion].empty());
  expectFormatError([&] { toTrial(a, Side::Left); }, "kinematics", 0, 0, "no column of the left leg");
}

TEST(TrialAssembly, ASideIsPresentWhenOnlyItsMomentsAreGiven) {
  const StorageTable ik = readStorage("x\nendheader\ntime\tknee_angle_r\n0\t-0.5\n", "kinematics");
  const StorageTable id = readStorage("y\nendheader\ntime\tknee_angle_l_moment\n0\t3\n", "kinetics");
  const AssembledTrial a = assembleTrial(ik, &id);
  ASSERT_TRUE(a.sides[1]);
  EXPECT_TRUE(a.sides[1]->coordinates_rad[kKneeAngle].empty());
  EXPECT_EQ(a.sides[1]->torques_Nm[kKneeAngle], std::vector<double>{3.0});
}

TEST(TrialAssembly, MixingUnsuffixedAndRightNamesForOneCoordinateIsRefused) {
  const StorageTable ik = readStorage("x\nendheader\ntime\tknee_angle_r\thip_flexion\tknee_angle\n0\t1\t2\t3\n", "kinematics");
  expectFormatError([&] { assembleTrial(ik, nullptr); }, "kinematics", 3, 4,
                    "\"knee_angle\" and \"knee_angle_r\" (column 2) both give the right leg's knee_angle");
  const StorageTable ok = readStorage("x\nendheader\ntime\tknee_angle_r\n0\t1\n", "kinematics");
  const StorageTable id = readStorage("y\nendheader\ntime\tankle_angle_moment\tankle_angle_r_moment\n0\t1\t2\n", "kinetics");
  expectFormatError([&] { assembleTrial(ok, &id); }, "kinetics", 3, 3, "right leg's ankle_angle moment");
}

TEST(TrialAssembly, ARepeatedColumnTheTrialUsesIsRefused) {
  // readStorage lists the repeat (storage.hpp); the trial would read the column, so it is refused where it is.
  const StorageTable ik = readStorage("x\nendheader\ntime\tknee_angle_r\tx\tknee_angle_r\n0\t1\t2\t3\n", "kinematics");
  const std::string what = expectFormatError([&] { assembleTrial(ik, nullptr); }, "kinematics", 3, 4, "");
  EXPECT_EQ(what, "kinematics: line 3, column 4: column name \"knee_angle_r\" repeats column 2, and lemmm reads it as the right leg's knee_angle");
  const StorageTable q = readStorage("x\nendheader\ntime\tknee_angle_r\tankle_angle_l\tankle_angle_l\n0\t1\t2\t3\n", "kinematics");
  expectFormatError([&] { assembleTrial(q, nullptr); }, "kinematics", 3, 4,
                    "column name \"ankle_angle_l\" repeats column 3, and lemmm reads it as the left leg's ankle_angle");
  // A moment, in the kinetics table.
  const StorageTable ik1 = readStorage("x\nendheader\ntime\tknee_angle_r\n0\t1\n", "kinematics");
  const StorageTable id =
      readStorage("y\nversion=1\nendheader\ntime\thip_flexion_r_moment\tknee_angle_r_moment\thip_flexion_r_moment\n0\t1\t2\t3\n", "kinetics");
  expectFormatError([&] { assembleTrial(ik1, &id); }, "kinetics", 4, 4,
                    "column name \"hip_flexion_r_moment\" repeats column 2, and lemmm reads it as the right leg's hip_flexion moment");
  // An unsuffixed name repeated: the right leg.
  const StorageTable u = readStorage("x\nendheader\ntime\thip_flexion\thip_flexion\n0\t1\t2\n", "kinematics");
  expectFormatError([&] { assembleTrial(u, nullptr); }, "kinematics", 3, 3, "repeats column 2, and lemmm reads it as the right leg's hip_flexion");
}

TEST(TrialAssembly, ARepeatedColumnTheTrialDoesNotUseIsIgnoredAndNamed) {
  // A coordinate repeated in the kinetics table is not read there: ignored, as are pelvis_tx and its repeat.
  const StorageTable ik = readStorage("x\nendheader\ntime\tpelvis_tx\tknee_angle_r\tpelvis_tx\n0\t1\t2\t3\n0.01\t4\t5\t6\n", "kinematics");
  const StorageTable id = readStorage("y\nendheader\ntime\tknee_angle_r\tknee_angle_r_moment\tknee_angle_r\n0\t1\t2\t3\n0.01\t4\t5\t6\n", "kinetics");
  const AssembledTrial a = assembleTrial(ik, &id);
  EXPECT_EQ(a.ignored_columns, (std::vector<std::string>{"pelvis_tx", "pelvis_tx (column 4, repeats column 2)", "knee_angle_r",
                                                         "knee_angle_r (column 4, repeats column 2)"}));
  ASSERT_TRUE(a.sides[0]);
  EXPECT_EQ(a.sides[0]->coordinates_rad[kKneeAngle], (std::vector<double>{2.0, 5.0}));
  EXPECT_EQ(a.sides[0]->torques_Nm[kKneeAngle], (std::vector<double>{2.0, 5.0}));
}

TEST(TrialAssembly, AnIkFileWithTwoPlatesOfGroundReactionsUnderRepeatedLabels) {
  // The Visual3D export: an IK .mot whose header lines end in tabs, with each force plate's
  // columns appended under the same labels. OpenSim reads it; the coordinates are read, the plates ignored.
  const std::string plate = "\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\tground_force_py\tground_force_pz";
  const StorageTable ik = readStorage(
      "Coordinates\t\t\nversion=1\t\nnRows=2\t\nnColumns=16\t\ninDegrees=yes\t\nendheader\t\t\ntime\thip_flexion_r\tknee_angle_r\tankle_angle_r" +
          plate + plate +
          "\t\n0\t10\t-20\t5\t1\t700\t2\t0.1\t0\t0.2\t-1\t20\t-2\t0.5\t0\t0.6\n"
          "0.01\t11\t-21\t6\t1.5\t710\t2.5\t0.11\t0\t0.21\t-1.5\t21\t-2.5\t0.51\t0\t0.61\n",
      "kinematics");
  ASSERT_EQ(ik.repeated_columns.size(), 6u);
  const AssembledTrial a = assembleTrial(ik, nullptr);
  EXPECT_EQ(a.ignored_columns, (std::vector<std::string>{
                                   "ground_force_vx", "ground_force_vy", "ground_force_vz", "ground_force_px", "ground_force_py", "ground_force_pz",
                                   "ground_force_vx (column 11, repeats column 5)", "ground_force_vy (column 12, repeats column 6)",
                                   "ground_force_vz (column 13, repeats column 7)", "ground_force_px (column 14, repeats column 8)",
                                   "ground_force_py (column 15, repeats column 9)", "ground_force_pz (column 16, repeats column 10)"}));
  ASSERT_TRUE(a.sides[0]);
  EXPECT_FALSE(a.sides[1]);
  EXPECT_EQ(a.time_s, (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(a.sides[0]->coordinates_rad[kHipFlexion], (std::vector<double>{10.0 * kRadPerDeg, 11.0 * kRadPerDeg}));
  EXPECT_EQ(a.sides[0]->coordinates_rad[kKneeAngle], (std::vector<double>{-20.0 * kRadPerDeg, -21.0 * kRadPerDeg}));
  EXPECT_EQ(a.sides[0]->coordinates_rad[kAnkleAngle], (std::vector<double>{5.0 * kRadPerDeg, 6.0 * kRadPerDeg}));
}

TEST(TrialAssembly, FilesThatNameNoCoordinateAreRefused) {
  const StorageTable ik = readStorage("x\nendheader\ntime\tpelvis_tilt\n0\t1\n", "kinematics");
  expectFormatError([&] { assembleTrial(ik, nullptr); }, "kinematics", 3, 0, "no column names a coordinate");
}

// ---- pairing by time ------------------------------------------------------------------------------------

StorageTable kinematicsAt(const std::vector<double>& times) {
  StorageTable t;
  t.columns = {"time", "knee_angle_r"};
  for (double x : times) t.values.insert(t.values.end(), {x, -x});
  t.rows = times.size();
  return t;
}
StorageTable kineticsAt(const std::vector<double>& times) {
  StorageTable t = kinematicsAt(times);
  t.columns = {"time", "knee_angle_r_moment"};
  for (std::size_t r = 0; r < t.rows; ++r) t.values[2 * r + 1] = 100.0 + static_cast<double>(r);
  return t;
}

TEST(TrialAssemblyPairing, RowsWithinATenthOfAMillisecondAreOneFrameAndUsedAsTheyAre) {
  // Kinetics rows: -0.00000050 (frame 0), 0.39999934... (frame 1), 0.80009 (frame 2, 0.09 ms late), and
  // extra rows before, between and after that pair with nothing.
  const StorageTable ik = kinematicsAt({0.0, 0.4, 0.8});
  const StorageTable id = kineticsAt({-0.2, -0.0000005, 0.2, 0.39999934, 0.6, 0.80009, 1.0});
  const AssembledTrial a = assembleTrial(ik, &id);
  EXPECT_EQ(a.time_s, (std::vector<double>{0.0, 0.4, 0.8}));
  EXPECT_EQ(a.sides[0]->torques_Nm[kKneeAngle], (std::vector<double>{101.0, 103.0, 105.0}));
}

TEST(TrialAssemblyPairing, TheNearestKineticsRowWins) {
  const StorageTable ik = kinematicsAt({0.0, 1.0});
  const StorageTable id = kineticsAt({-0.00009, 0.00002, 0.00008, 0.99995, 1.00001});
  EXPECT_EQ(assembleTrial(ik, &id).sides[0]->torques_Nm[kKneeAngle], (std::vector<double>{101.0, 104.0}));
}

TEST(TrialAssemblyPairing, ExactlyTheToleranceStillPairs) {
  const StorageTable ik = kinematicsAt({0.4, 1000.0});
  const StorageTable id = kineticsAt({0.4001, 1000.0001});  // each 1e-4 s as printed (not as stored)
  EXPECT_EQ(assembleTrial(ik, &id).sides[0]->torques_Nm[kKneeAngle], (std::vector<double>{100.0, 101.0}));
  const StorageTable far = kineticsAt({0.40011, 1000.0});
  expectFormatError([&] { assembleTrial(ik, &far); }, "kinetics", 0, 0, "no row within 1e-4 s of kinematics time 0.4 s (nearest 0.40011 s)");
}

TEST(TrialAssemblyPairing, AnUnpairedKinematicsRowNamesBothTimesAndLines) {
  const StorageTable ik = readStorage("x\nendheader\ntime\tknee_angle_r\n0.4\t1\n0.45\t2\n0.5\t3\n", "kinematics");
  const StorageTable id = readStorage("y\nendheader\ntime\tknee_angle_r_moment\n0.4\t1\n0.4567\t2\n0.5\t3\n", "kinetics");
  const std::string what = expectFormatError([&] { assembleTrial(ik, &id); }, "kinetics", 0, 0, "");
  EXPECT_EQ(what, "kinetics: no row within 1e-4 s of kinematics time 0.45 s, kinematics line 5 (nearest 0.4567 s, kinetics line 5)");
}

TEST(TrialAssemblyPairing, KineticsThatCannotBePairedAtAll) {
  const StorageTable ik = kinematicsAt({0.0, 0.01, 0.02});
  const StorageTable id = kineticsAt({5.0, 6.0});
  expectFormatError([&] { assembleTrial(ik, &id); }, "kinetics", 0, 0,
                    "no row pairs with a kinematics row: kinetics times 5 s to 6 s, kinematics times 0 s to 0.02 s");
}

TEST(TrialAssemblyPairing, KineticsWithoutMomentsNeedNoPairing) {
  const StorageTable ik = kinematicsAt({0.0, 0.01});
  StorageTable id = kineticsAt({5.0});
  id.columns = {"time", "pelvis_tx_force"};
  const AssembledTrial a = assembleTrial(ik, &id);
  EXPECT_EQ(a.ignored_columns, std::vector<std::string>{"pelvis_tx_force"});
  EXPECT_TRUE(a.sides[0]->torques_Nm[kKneeAngle].empty());
}

TEST(TrialAssembly, TablesNotOfReadStoragesShapeAreAProgrammingError) {
  StorageTable t = kinematicsAt({0.0, 1.0});
  t.values.pop_back();
  EXPECT_THROW(assembleTrial(t, nullptr), std::invalid_argument);
  const StorageTable ok = kinematicsAt({0.0});
  StorageTable empty = kineticsAt({});
  EXPECT_THROW(assembleTrial(ok, &empty), std::invalid_argument);
}

}  // namespace
}  // namespace lemmm::formats
