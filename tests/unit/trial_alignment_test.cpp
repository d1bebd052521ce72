// The bundled trial (data/trials/winter_gait.json, the thesis' Appendix H) against Winter's published
// tables: Tables A.4 (angles) and A.5 (moments) of Winter's Appendix A, every third frame, as
// ../shared/data/winter2009_appendix_a_every_third_frame.json. The trial's rows are Winter's frames 1-69;
// the table has frames 28, 31, ..., 67 of this stride (frames 70-97 are the next stride), and at those 14
// rows the hip, knee and ankle angles and moments must be Winter's numbers to the printed precision
// (data/trials/PROVENANCE.md section 6b).
//
// This test must fail on the first transcription of the trial (commit 9cdcd10), whose torque blocks were
// misaligned: there 78 of the 84 comparisons match, and the 6 that fail are the ankle moment at frames
// 28, 31, 34, 37, 40 (4.6, 6.9, 2.6, -3.5, -10.5 N m against Winter's -1.7, 2.8, 5.0, 0.2, -6.6; rows
// 17-40 one frame early) and the hip moment at frame 49 (16.7 against 17.7; rows 49-51 one frame late).
// The same check in Python, `python3 data/trials/check_trial.py --alignment [trial.json]`, prints all 84
// comparisons and exits 1 on that file, 0 on the corrected one.
#include <gtest/gtest.h>

#include <cstddef>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "bundled_trial.hpp"

namespace lemmm {
namespace {

using nlohmann::json;

// LEMMM_DATA_DIR is <repo>/data; the shared material sits beside the repository, at <repo>/../shared.
std::string winterTablePath() { return std::string(LEMMM_DATA_DIR) + "/../../shared/data/winter2009_appendix_a_every_third_frame.json"; }

json winterTable() {
  std::ifstream in(winterTablePath());
  if (!in) return json();
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Winter prints angles to 0.1 deg and moments to 0.1 N m: equal to the printed precision means within half
// a unit of the last printed digit. The thesis converted Winter's degrees to radians printed with 5 or 6
// significant decimals, rounded or truncated (16.8 deg = 0.2932153 rad is printed 0.29321000), so the
// angles get one unit of the 5th decimal, 1e-5 rad = 0.00057 deg, on top. The moments were copied as
// printed (1e-9 only for the binary representation). Neighbouring 0.1-grid values are 0.1 apart, so this
// still singles out Winter's number.
constexpr double kHalfUnit = 0.05;
constexpr double kConversion_rad = 1e-5;
constexpr double kAngleTol_deg = kHalfUnit + kConversion_rad * kDegPerRad;
constexpr double kMomentTol_Nm = kHalfUnit + 1e-9;

// One compared quantity: the trial's series, its factor to Winter's units and sign convention, Winter's key.
// Winter ("conventions" of the shared file): degrees; hip flexion, knee flexion and ankle dorsiflexion
// positive; moments in N m on the distal segment, counterclockwise positive seen from the right. The trial
// (DESIGN, Table 4.3): radians; hip flexion positive, knee extension positive, ankle dorsiflexion positive;
// the thesis' torque convention is Winter's (Section 5.1), so the moments compare unchanged.
//
// The ankle angle: the trial holds the FILM angle alpha_ank ("foot_angles": "film"), which the server turns
// into the joint coordinate theta6 = atan(0.9904 tan alpha) (Eq. 4.1). Winter's ankle angle is the
// sagittal (camera-plane) angle computed from the film, i.e. a film angle, and it is what the thesis
// printed as alpha_ank (sign changed; PROVENANCE.md section 3). So alpha itself is compared with Winter.
// theta6 is not Winter's number: it differs from alpha by up to 0.110 deg at these frames (frame 67,
// alpha = -11.8 deg), more than the printed half unit, so comparing it would fail by construction.
struct Quantity {
  const char* block;
  const char* key;
  double to_winter;
  const char* winter_key;
  double tol;
};

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"coordinates", "hip_flexion", kDegPerRad, "hip_angle_deg", kAngleTol_deg},
      {"coordinates", "knee_angle", -kDegPerRad, "knee_angle_deg", kAngleTol_deg},
      {"coordinates", "ankle_angle", kDegPerRad, "ankle_angle_deg", kAngleTol_deg},  // film angle alpha_ank
      {"torques", "hip_flexion", 1.0, "hip_moment_on_thigh_Nm", kMomentTol_Nm},
      {"torques", "knee_angle", 1.0, "knee_moment_on_leg_Nm", kMomentTol_Nm},
      {"torques", "ankle_angle", 1.0, "ankle_moment_on_foot_Nm", kMomentTol_Nm},
  };
  return q;
}

// The 14 frames of Winter's table that have a row in the trial.
std::vector<int> alignedFrames() {
  std::vector<int> f;
  for (int frame = 28; frame <= 67; frame += 3) f.push_back(frame);
  return f;
}

// Winter's row for a frame, or null.
json winterFrame(const json& table, int frame) {
  for (const auto& row : table.at("frames"))
    if (row.at("frame").get<int>() == frame) return row;
  return json();
}

TEST(TrialAlignment, WinterTableHasTheFourteenFramesOfThisStride) {
  const json table = winterTable();
  ASSERT_TRUE(table.is_object()) << "cannot read " << winterTablePath();
  EXPECT_EQ(table.at("trial").at("events").at("heel_contact_right").at(0).get<int>(), 28);
  for (int frame : alignedFrames()) {
    const json row = winterFrame(table, frame);
    ASSERT_TRUE(row.is_object()) << "frame " << frame << " missing from " << winterTablePath();
    for (const Quantity& q : quantities())
      EXPECT_TRUE(row.contains(q.winter_key) && row.at(q.winter_key).is_number()) << frame << " " << q.winter_key;
  }
}

TEST(TrialAlignment, AnglesAndMomentsEqualWinterToThePrintedPrecision) {
  const json table = winterTable();
  ASSERT_TRUE(table.is_object()) << "cannot read " << winterTablePath();
  const json trial = test::bundledTrialJson();
  int compared = 0;
  for (int frame : alignedFrames()) {
    const json row = winterFrame(table, frame);
    ASSERT_TRUE(row.is_object()) << "frame " << frame;
    const auto i = static_cast<std::size_t>(frame - 1);  // trial row = Winter frame
    for (const Quantity& q : quantities()) {
      const json& series = trial.at(q.block).at(q.key);
      ASSERT_EQ(series.size(), 69u) << q.block << "." << q.key;
      const double ours = q.to_winter * series.at(i).get<double>();
      const double winter = row.at(q.winter_key).get<double>();
      EXPECT_NEAR(ours, winter, q.tol) << "frame " << frame << ": " << q.block << "." << q.key << " vs Winter's " << q.winter_key;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 14 * 6);
}

}  // namespace
}  // namespace lemmm
