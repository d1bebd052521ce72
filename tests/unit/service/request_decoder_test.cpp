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

bool hasPointer(const Problem& p, const std::string& ptr) {
  for (const auto& e : p.errors)
    if (e.pointer == ptr) return true;
  return false;
}

#define EXPECT_REJECTED(body_, status_, pointer_)                                                              \
  do {                                                                                                         \
    const Problem p_ = rejection(body_);                                                                       \
    EXPECT_EQ(p_.status, status_);                                                                             \
    EXPECT_TRUE(hasPointer(p_, pointer_)) << "pointer " << (pointer_) << " missing; got "                      \
                                          << (p_.errors.empty() ? std::string("none") : p_.errors[0].pointer); \
  } while (0)

TEST(Validator, MalformedJsonIs400AndPointsWhereItBreaks) {
  EXPECT_REJECTED("{\"time\": [0.0, ", 400, "/time/1");
  EXPECT_REJECTED("{\"time\": [0.0], \"coordinates\": {\"knee_angle\": [0.1,, 0.2]}}", 400, "/coordinates/knee_angle/1");
  EXPECT_REJECTED("not json", 400, "");
}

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

TEST(Validator, OutputsAndOptions) {
  json j = smallTrial();
  j["outputs"] = {"mt_length", "force"};
  EXPECT_REJECTED(j.dump(), 422, "/outputs/1");  // /geometry does not compute forces
  json o = smallTrial();
  o["options"] = {{"criterion", {{"type", "activation"}, {"exponent", 11}}}};
  EXPECT_TRUE(hasPointer(rejection(o.dump(), Endpoint::Forces), "/options/criterion/exponent"));
  json s = smallTrial();
  s["options"] = {{"solver", "snopt"}};
  EXPECT_TRUE(hasPointer(rejection(s.dump(), Endpoint::Forces), "/options/solver"));
  json x = smallTrial();
  x["options"] = {{"tolerance", 1e-3}};
  EXPECT_TRUE(hasPointer(rejection(x.dump(), Endpoint::Forces), "/options/tolerance"));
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

TEST(Validator, DuplicateKeysAre422AtTheRepeatedKey) {
  EXPECT_REJECTED(R"({"time": [0, 1], "time": [0, 2]})", 422, "/time");
  EXPECT_REJECTED(R"({"time": [0, 1], "coordinates": {"knee_angle": [0, 0], "knee_angle": [-1, -1]}})", 422, "/coordinates/knee_angle");
  // The same key in two different objects is not a duplicate.
  EXPECT_EQ(rejection(R"({"time": [0, 1], "coordinates": {"knee_angle": [0, 0]}, "speeds": {"knee_angle": [0, 0]}})").status, 200);
}

TEST(Validator, DeepNestingIs400BeforeAnythingIsBuilt) {
  std::string deep = R"({"time": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const Problem p = rejection(deep);
  EXPECT_EQ(p.status, 400);
  ASSERT_EQ(p.errors.size(), 1u);
  EXPECT_EQ(p.errors[0].pointer.rfind("/time/0/0/0", 0), 0u) << p.errors[0].pointer;
  // 31 levels are allowed (a trial nests 4 deep; this is only refused as a trial).
  EXPECT_EQ(rejection(R"({"time": )" + std::string(30, '[') + std::string(30, ']') + "}").status, 422);
}

TEST(Validator, NulByteIsMalformedNotTheEndOfTheBody) {
  // nlohmann's lexer stops at a NUL: the garbage after it must not be silently dropped.
  const std::string body = std::string(R"({"time": [0], "speeds": {}})") + '\0' + "garbage";
  const Problem p = rejection(body);
  EXPECT_EQ(p.status, 400);
  EXPECT_NE(p.detail.find("offset 27"), std::string::npos) << p.detail;
}

TEST(Validator, DepthLimitHoldsWhenTheBodyAlsoOverflowsANumber) {
  const std::string body = R"({"time": [1e400], "a": )" + std::string(100000, '[');
  const Problem p = rejection(body);
  EXPECT_EQ(p.status, 400);
  EXPECT_EQ(p.title, "JSON nested too deeply");
  ASSERT_EQ(p.errors.size(), 1u);
  EXPECT_LT(p.errors[0].pointer.size(), 200u);  // not a pointer of 100 000 tokens
  EXPECT_EQ(p.errors[0].pointer.rfind("/a/0/0", 0), 0u) << p.errors[0].pointer;
}

TEST(Validator, TooManyFramesIs413AtTime) {
  json j;
  j["time"] = std::vector<double>(1001, 0.0);
  try {
    decodeRequest(test::bundledModel(), Endpoint::Geometry, j.dump(), RequestLimits{1000});
    FAIL() << "accepted";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.problem().status, 413);
    ASSERT_FALSE(e.problem().errors.empty());
    EXPECT_EQ(e.problem().errors[0].pointer, "/time");
  }
  json ok = smallTrial();
  EXPECT_NO_THROW(decodeRequest(test::bundledModel(), Endpoint::Geometry, ok.dump(), RequestLimits{3}));
  // Many small values anywhere (here one unknown key) are refused before the document grows past what
  // a trial of max_frames frames can hold: 1000 frames allow 1000 * 21 + 4096 values.
  json many = smallTrial();
  many["padding"] = std::vector<int>(1000 * 23 + 4096, 0);
  try {
    decodeRequest(test::bundledModel(), Endpoint::Geometry, many.dump(), RequestLimits{1000});
    FAIL() << "accepted";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.problem().status, 413);
    EXPECT_EQ(e.problem().title, "Too many values");
  }
  many["padding"] = std::vector<int>(1000 * 23, 0);  // within the budget: refused as a trial (unknown key)
  EXPECT_EQ(rejection(many.dump()).status, 422);
}

TEST(Validator, EveryNumberBeyondDoubleRangeIsListedInOnePass) {
  // 1000 overflowing numbers among ordinary ones: a 422 listing the first 50 (in body order) and counting
  // all, each with code overflow (the body is read once more, with every one of them neutralised, not once
  // per number).
  std::string body = R"({"time": [0)";
  for (int i = 1; i <= 2000; ++i) body += i % 2 ? ", 1e400" : ", 0.5";
  body += R"(], "x": -1.5e309})";
  const Problem p = rejection(body);
  ASSERT_EQ(p.status, 422);
  EXPECT_EQ(p.title, "The trial is not valid");
  ASSERT_EQ(p.errors.size(), 50u);
  for (std::size_t k = 0; k < p.errors.size(); ++k) {
    EXPECT_EQ(p.errors[k].pointer, "/time/" + std::to_string(2 * k + 1));
    EXPECT_EQ(p.errors[k].code, ItemCode::Overflow);
  }
  EXPECT_EQ(p.detail, "1001 number(s) in the body beyond the range of double precision (the first 50 are listed)");
  // Repeated keys of the same body join the list, in body order.
  const Problem both = rejection(R"({"time": [1e400, 0], "time": [2e400], "b": 1})");
  ASSERT_EQ(both.status, 422);
  ASSERT_EQ(both.errors.size(), 3u);
  EXPECT_EQ(both.errors[0].pointer, "/time/0");
  EXPECT_EQ(both.errors[1].code, ItemCode::DuplicateKey);
  EXPECT_EQ(both.errors[1].pointer, "/time");
  EXPECT_EQ(both.errors[2].pointer, "/time/0");
  EXPECT_EQ(both.errors[2].code, ItemCode::Overflow);
  // A syntax error after the overflows is still a 400, at its place (offsets unchanged: column 26).
  const Problem broken = rejection(R"({"time": [1e400, 1e400, ]})");
  EXPECT_EQ(broken.status, 400);
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_EQ(broken.errors[0].pointer, "/time/2");
  EXPECT_EQ(broken.errors[0].code, ItemCode::Syntax);
  EXPECT_NE(broken.detail.find("column 25"), std::string::npos) << broken.detail;
  // Strings that look like overflowing numbers are left alone; an overflowing key is only a key.
  EXPECT_EQ(rejection(R"({"time": [0], "outputs": ["1e400"], "1e400": 1})").errors.size(), 2u);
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

TEST(Validator, ASolverTheServerRefusesIs422AtOptionsSolver) {
  const std::string body = R"({"time": [0], "torques": {"knee_angle": [1]}, "options": {"solver": "ipopt"}, "x": 1})";
  RequestLimits limits;
  EXPECT_NO_THROW(decodeRequest(test::bundledModel(), Endpoint::Forces, R"({"time": [0], "coordinates": {"knee_angle": [0]},
    "speeds": {"knee_angle": [0]}, "torques": {"knee_angle": [1]}, "options": {"solver": "ipopt"}})",
                                limits));
  limits.allow_ipopt = false;
  try {
    decodeRequest(test::bundledModel(), Endpoint::Forces, body, limits);
    FAIL() << "accepted";
  } catch (const RequestError& e) {
    ASSERT_EQ(e.problem().status, 422);
    ASSERT_EQ(e.problem().errors.size(), 2u);  // with the other problem of the body
    EXPECT_EQ(e.problem().errors[1].pointer, "/options/solver");
    EXPECT_EQ(e.problem().errors[1].code, ItemCode::SolverNotAllowed);
  }
}

}  // namespace
}  // namespace lemmm::service
