// The trial validator (DESIGN section 6): every rejection with its status and pointer, and the decoding
// of valid bodies.
#include "lemmm/service/request_decoder.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "requests.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

using requests::rejection;
using requests::smallTrial;

using nlohmann::json;

using requests::hasPointer;

TEST(Validator, NonObjectBody) { EXPECT_REJECTED("[1, 2, 3]", 422, ""); }

TEST(Validator, MissingTime) {
  json j = smallTrial();
  j.erase("time");
  EXPECT_REJECTED(j.dump(), 422, "/time");
}

TEST(Validator, NonIncreasingTime) {
  json j = smallTrial();
  j["time"][2] = 0.01;
  EXPECT_REJECTED(j.dump(), 422, "/time/2");
}

TEST(Validator, NonFiniteTime) { EXPECT_REJECTED(R"({"time": [0.0, 1e999]})", 422, "/time/1"); }

TEST(Validator, SeriesLengthDiffersFromTime) {
  json j = smallTrial();
  j["coordinates"]["hip_flexion"].push_back(0.4);
  EXPECT_REJECTED(j.dump(), 422, "/coordinates/hip_flexion");
}

TEST(Validator, NonNumericAndNonFiniteValues) {
  json j = smallTrial();
  j["coordinates"]["knee_angle"][1] = "fast";
  EXPECT_REJECTED(j.dump(), 422, "/coordinates/knee_angle/1");
  json k = smallTrial();
  k["coordinates"]["knee_angle"][2] = nullptr;
  EXPECT_REJECTED(k.dump(), 422, "/coordinates/knee_angle/2");
  EXPECT_REJECTED(R"({"time": [0, 1], "speeds": {"hip_flexion": [0, -1e400]}, "coordinates": {"hip_flexion": [0, 0]}})", 422,
                  "/speeds/hip_flexion/1");
}

TEST(Validator, UnknownCoordinateAndTorqueKeys) {
  json j = smallTrial();
  j["coordinates"]["knee"] = {0, 0, 0};
  EXPECT_REJECTED(j.dump(), 422, "/coordinates/knee");
  json t = smallTrial();
  t["torques"]["mtp_angle"] = {0, 0, 0};
  EXPECT_REJECTED(t.dump(), 422, "/torques/mtp_angle");
}

TEST(Validator, UnknownTopLevelKey) {
  json j = smallTrial();
  j["subject"] = "S01";
  EXPECT_REJECTED(j.dump(), 422, "/subject");
}

TEST(Validator, UnknownUnitsAndFootAngles) {
  json j = smallTrial();
  j["units"] = {{"angle", "grad"}};
  EXPECT_REJECTED(j.dump(), 422, "/units/angle");
  json f = smallTrial();
  f["foot_angles"] = "camera";
  EXPECT_REJECTED(f.dump(), 422, "/foot_angles");
  json u = smallTrial();
  u["units"] = {{"torque", "Nm"}};
  EXPECT_REJECTED(u.dump(), 422, "/units/torque");
}

TEST(Validator, CoordinateOutsideItsRange) {
  json j = smallTrial();
  j["coordinates"]["knee_angle"][1] = 0.5;  // 29 deg of hyperextension; the range ends at 0.1745 rad
  const Problem p = rejection(j.dump());
  EXPECT_EQ(p.status, 422);
  ASSERT_TRUE(hasPointer(p, "/coordinates/knee_angle/1"));
  EXPECT_NE(p.errors[0].message.find("knee_angle"), std::string::npos);
  json d = smallTrial();
  d["units"] = {{"angle", "deg"}};
  d["coordinates"]["knee_angle"] = {-30, -60, -130};
  EXPECT_REJECTED(d.dump(), 422, "/coordinates/knee_angle/2");
  json f = smallTrial();
  f["foot_angles"] = "film";
  f["coordinates"]["ankle_angle"] = {0.1, 1.6, 0.1};  // beyond 90 deg: tan undefined
  EXPECT_REJECTED(f.dump(), 422, "/coordinates/ankle_angle/1");
}

TEST(Validator, EmptyTrial) { EXPECT_REJECTED(R"({"time": []})", 422, "/time"); }

TEST(Validator, ForcesNeedTorques) {
  json j = smallTrial();
  j.erase("torques");
  const Problem p = rejection(j.dump(), Endpoint::Forces);
  EXPECT_EQ(p.status, 422);
  EXPECT_TRUE(hasPointer(p, "/torques"));
  json e = smallTrial();
  e["torques"] = json::object();
  EXPECT_TRUE(hasPointer(rejection(e.dump(), Endpoint::Forces), "/torques"));
  EXPECT_EQ(rejection(j.dump(), Endpoint::Geometry).status, 200);  // geometry needs none
}

TEST(Validator, SpeedsThatCannotBeUsed) {
  json j = smallTrial();
  j["speeds"] = {{"ankle_angle", {0, 0, 0}}};  // no ankle coordinate given
  EXPECT_REJECTED(j.dump(), 422, "/speeds/ankle_angle");
  EXPECT_REJECTED(R"({"time": [0.0], "coordinates": {"knee_angle": [-0.3]}})", 422, "/speeds/knee_angle");
}

TEST(Validator, ReportsEveryProblemAtOnce) {
  json j = smallTrial();
  j["coordinates"]["knee_angle"][0] = "x";
  j["coordinates"]["hip_flexion"][1] = "y";
  j["bogus"] = 1;
  EXPECT_EQ(rejection(j.dump()).errors.size(), 3u);
}

TEST(Decoder, BundledTrialDecodes) {
  const Model& m = test::bundledModel();
  std::ifstream in(test::bundledTrialPath());
  std::stringstream ss;
  ss << in.rdbuf();
  const Request r = decodeRequest(m, Endpoint::Forces, ss.str());
  EXPECT_EQ(r.trial().frameCount(), 69u);
  EXPECT_EQ(r.trial().foot_angles, FootAngles::Film);
  EXPECT_EQ(r.outputs.size(), 3u);  // dynamic_force, force, activation
  for (std::size_t q = 0; q < kNumTorqueCoords; ++q) EXPECT_EQ(r.trial().torques_Nm[q].size(), 69u);
}

TEST(Decoder, DegreesAreConvertedOnce) {
  json j = smallTrial();
  j["units"] = {{"angle", "deg"}};
  j["coordinates"]["knee_angle"] = {-30, -60, -90};
  j["speeds"] = {{"knee_angle", {180, 0, -180}}, {"hip_flexion", {0, 0, 0}}};
  const Request r = decodeRequest(test::bundledModel(), Endpoint::Geometry, j.dump());
  EXPECT_NEAR(r.trial().coordinates_rad[kKneeAngle][1], -M_PI / 3, 1e-15);
  EXPECT_NEAR(r.trial().speeds_rad_s[kKneeAngle][0], M_PI, 1e-15);
  EXPECT_DOUBLE_EQ(r.trial().torques_Nm[kHipFlexion][2], 3.0);  // torques are never scaled
}

TEST(Validator, EveryItemHasTheCodeOfItsProblem) {
  const auto codeAt = [](const std::string& body, const std::string& pointer, Endpoint e = Endpoint::Geometry) {
    const Problem p = rejection(body, e);
    for (const auto& item : p.errors)
      if (item.pointer == pointer) return std::string(itemCodeName(item.code));
    return std::string("(no item at ") + pointer + ")";
  };
  EXPECT_EQ(codeAt(R"({"coordinates": {}})", "/time"), "missing");
  EXPECT_EQ(codeAt(R"({"time": []})", "/time"), "empty");
  EXPECT_EQ(codeAt(R"({"time": [0, 0]})", "/time/1"), "not_increasing");
  EXPECT_EQ(codeAt(R"({"time": [0, 1], "coordinates": {"knee_angle": [0]}})", "/coordinates/knee_angle"), "length_mismatch");
  EXPECT_EQ(codeAt(R"({"time": [0, 1], "coordinates": {"knee_angle": [0, "x"]}})", "/coordinates/knee_angle/1"), "not_a_number");
  EXPECT_EQ(codeAt(R"({"time": [0, 1], "coordinates": {"knee_angle": [0, 3]}})", "/coordinates/knee_angle/1"), "out_of_range");
  EXPECT_EQ(codeAt(R"({"time": [0], "speeds": {"knee_angle": [2000]}, "coordinates": {"knee_angle": [0]}})", "/speeds/knee_angle/0"), "out_of_range");
  EXPECT_EQ(codeAt(R"({"time": [0], "coordinates": {"knee_angel": [0]}})", "/coordinates/knee_angel"), "unknown_key");
  EXPECT_EQ(codeAt(R"({"time": [0], "colour": 1})", "/colour"), "unknown_key");
  EXPECT_EQ(codeAt(R"({"time": "0"})", "/time"), "wrong_type");
  EXPECT_EQ(codeAt(R"({"time": [0], "units": {"angle": "grad"}})", "/units/angle"), "invalid_value");
  EXPECT_EQ(codeAt(R"({"time": [0], "outputs": ["force"]})", "/outputs/0"), "not_computed");
  EXPECT_EQ(codeAt(R"({"time": [0, 1], "speeds": {"knee_angle": [0, 0]}})", "/speeds/knee_angle"), "conflict");
  EXPECT_EQ(codeAt(R"({"time": [0], "coordinates": {"knee_angle": [0]}})", "/speeds/knee_angle"), "missing");
  EXPECT_EQ(codeAt(R"({"time": [0, 1]})", "/torques", Endpoint::Forces), "missing");
  EXPECT_EQ(codeAt(R"({"time": [0], "torques": {"knee_angle": [1]}, "options": {"criterion": {"exponent": 11}}})", "/options/criterion/exponent",
                   Endpoint::Forces),
            "out_of_range");
  // Gait events (the core's checkGaitEvents says which kind of problem; the server maps it to the code).
  const std::string legs = R"("time": [0, 1], "coordinates": {"knee_angle": [0, 0]}, )";
  EXPECT_EQ(codeAt("{" + legs + R"("events": {"heel_strike": [0.5]}})", "/events/heel_strike"), "missing");
  EXPECT_EQ(codeAt("{" + legs + R"("events": {"heel_strike": [0.5, 0.2]}})", "/events/heel_strike/1"), "not_increasing");
  EXPECT_EQ(codeAt("{" + legs + R"("events": {"heel_strike": [0, 1], "toe_off": [1]}})", "/events/toe_off/0"), "conflict");
  EXPECT_EQ(codeAt("{" + legs + R"("events": {"heel_strike": [0, 1], "toe_off": [0.2, 0.6]}})", "/events/toe_off/1"), "conflict");
  EXPECT_EQ(codeAt("{" + legs + R"("events": {"heel_strike_l_r": [0, 1]}})", "/events/heel_strike_l_r"), "unknown_key");
  EXPECT_EQ(codeAt("{" + legs + R"("events": {"heel_strike_l": [0, 1]}})", "/events/heel_strike_l"), "conflict");  // no left leg
  EXPECT_EQ(codeAt(R"({"time": [0], "a": 1, "a": 2})", "/a"), "duplicate_key");
  EXPECT_EQ(codeAt(R"({"time": [0, 1e400]})", "/time/1"), "overflow");
  EXPECT_EQ(codeAt(R"({"time": [0, )", "/time/1"), "syntax");
  EXPECT_EQ(codeAt(std::string(40, '['), "/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0"), "too_deep");
}
}  // namespace
}  // namespace lemmm::service
