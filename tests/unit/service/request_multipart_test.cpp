// decodeParts and decodeOptions (service/src/request_multipart.cpp): OpenSim files as parts, and the
// options decoded once and alone, the command line's way.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lemmm/service/request_decoder.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

std::string fixture(const std::string& name) {
  std::ifstream in(std::string(LEMMM_SOURCE_DIR) + "/tests/data/opensim/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<RequestPart> trialParts() {
  return {{"kinematics", "gait2392_ik.mot", fixture("gait2392_ik.mot")}, {"kinetics", "gait2392_id.sto", fixture("gait2392_id.sto")}};
}

const char* kOptions = R"({"outputs": ["force"], "options": {"criterion": {"type": "activation", "exponent": 3}},
  "events": {"heel_strike_r": [0.1, 1.2], "toe_off_r": [0.7]}})";

Problem refusalOf(const std::vector<RequestPart>& parts) {
  try {
    (void)decodeOptions(Endpoint::Forces, parts);
  } catch (const RequestError& e) {
    return e.problem();
  }
  return {};
}

TEST(DecodeOptions, DecodedOnceTheyGiveTheRequestTheirPartsGive) {
  const Model& m = test::bundledModel();
  std::vector<RequestPart> withOptions = trialParts();
  withOptions.push_back({"options", "flags", kOptions});
  withOptions.push_back({"subject", "flags", R"({"height_m": 1.62})"});
  const Request direct = decodeParts(m, Endpoint::Forces, withOptions);
  const DecodedOptions once = decodeOptions(Endpoint::Forces, {{"options", "flags", kOptions}, {"subject", "flags", R"({"height_m": 1.62})"}});
  const Request pre = decodeParts(m, Endpoint::Forces, trialParts(), {}, &once);
  EXPECT_EQ(pre.outputs, direct.outputs);
  ASSERT_EQ(pre.outputs.size(), 1u);
  EXPECT_EQ(pre.outputs[0], Quantity::Force);
  EXPECT_EQ(pre.options.criterion.exponent, 3.0);
  EXPECT_EQ(pre.options.criterion.exponent, direct.options.criterion.exponent);
  ASSERT_TRUE(pre.subject && direct.subject);
  EXPECT_EQ(pre.subject->key, direct.subject->key);
  EXPECT_EQ(*pre.subject->height_m, 1.62);
  ASSERT_EQ(pre.sides.size(), 2u);
  ASSERT_TRUE(pre.sides[0].events);
  EXPECT_EQ(pre.sides[0].events->heel_strike_s, (std::vector<double>{0.1, 1.2}));
  EXPECT_EQ(pre.sides[0].events->toe_off_s, direct.sides[0].events->toe_off_s);
  EXPECT_FALSE(pre.sides[1].events);
}

TEST(DecodeOptions, ProblemsOfTheOptionsAloneAtTheirPointers) {
  const Problem exponent = refusalOf({{"options", "flags", R"({"options": {"criterion": {"exponent": 12}}})"}});
  ASSERT_EQ(exponent.status, 422);
  ASSERT_EQ(exponent.errors.size(), 1u);
  EXPECT_EQ(exponent.errors[0].pointer, "/options/criterion/exponent");
  const Problem events = refusalOf({{"options", "flags", R"({"events": {"heel_strike_l": [1.0, 0.5], "heel_stroke": [1]}})"}});
  ASSERT_EQ(events.errors.size(), 2u);
  EXPECT_EQ(events.errors[0].pointer, "/events/heel_stroke");
  EXPECT_EQ(events.errors[1].pointer, "/events/heel_strike_l/1");
  const Problem subject = refusalOf({{"subject", "s.xml", "<ScaleSet>\n<objects>\n<Scale><segment>femur_r</segment></Scale>"}});
  ASSERT_EQ(subject.errors.size(), 1u);
  EXPECT_EQ(subject.errors[0].pointer, "/subject");
  EXPECT_EQ(subject.errors[0].part, "subject");
  EXPECT_GT(subject.errors[0].line, 0u);
  EXPECT_EQ(refusalOf({{"kinematics", "x.mot", ""}}).errors.at(0).pointer, "/kinematics");
}

TEST(DecodeOptions, EventsForALegTheTrialLacksAreTheTrialsProblem) {
  const Model& m = test::bundledModel();
  std::vector<RequestPart> rightOnly = {{"kinematics", "k.mot", "k\ninDegrees=yes\nendheader\ntime\tknee_angle\n0\t-10\n0.01\t-11\n"}};
  const DecodedOptions once = decodeOptions(Endpoint::Geometry, {{"options", "flags", R"({"events": {"heel_strike_l": [0, 1]}})"}});
  try {
    (void)decodeParts(m, Endpoint::Geometry, rightOnly, {}, &once);
    FAIL() << "accepted";
  } catch (const RequestError& e) {
    ASSERT_EQ(e.problem().errors.size(), 1u);
    EXPECT_EQ(e.problem().errors[0].pointer, "/events/heel_strike_l");
  }
  rightOnly.push_back({"options", "flags", "{}"});
  EXPECT_THROW((void)decodeParts(m, Endpoint::Geometry, rightOnly, {}, &once), RequestError);  // options given twice
}

}  // namespace
}  // namespace lemmm::service
