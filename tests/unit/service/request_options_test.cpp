// Outputs and options (service/src/request_options.cpp): the request keys every form of request shares,
// each refusal at its pointer.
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

TEST(RequestOptions, EventsAndSubjectsAtTheirPointers) {
  json e = smallTrial();
  e["events"] = {{"heel_strike", {0.0, 0.02}}, {"toe_off", {0.01}}};
  EXPECT_EQ(rejection(e.dump()).status, 200);
  e["events"] = {{"toe_off", {0.01}}};
  EXPECT_REJECTED(e.dump(), 422, "/events/heel_strike");  // the gait cycle needs heel strikes
  e["events"] = {{"heel_strike_l", {0.0, 0.02}}};
  EXPECT_REJECTED(e.dump(), 422, "/events/heel_strike_l");  // no left leg in the trial
  e["events"] = {{"heel_strike", {0.02, 0.0}}};
  EXPECT_REJECTED(e.dump(), 422, "/events/heel_strike/1");
  e["events"] = {{"stride", {0.0}}};
  EXPECT_REJECTED(e.dump(), 422, "/events/stride");
  json s = smallTrial();
  s["subject"] = {{"height_m", 1.7}, {"strength", "sometimes"}};
  EXPECT_REJECTED(s.dump(), 422, "/subject/strength");
  s["subject"] = {{"scale_factors", {{"femur_r", {1.0, 1.0, 1.0}}}}, {"height_m", 1.7}};
  EXPECT_REJECTED(s.dump(), 422, "/subject");  // one form only
}

}  // namespace
}  // namespace lemmm::service
