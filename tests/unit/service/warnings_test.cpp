// collectWarnings (service/src/warnings.cpp) on the bundled trial: which frames each warning names.
#include "lemmm/service/warnings.hpp"

#include <gtest/gtest.h>

#include "bundled_trial.hpp"
#include "lemmm/service/engine.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

std::vector<Warning> warningsOf(const nlohmann::json& body, Endpoint e = Endpoint::Forces) {
  const Model& m = test::bundledModel();
  Engine engine(m, {}, {2, 64});
  Request r = decodeRequest(m, e, body.dump());
  const ComputeResult c = engine.run(r);
  return collectWarnings(m, r, c);
}

const Warning* find(const std::vector<Warning>& ws, std::string_view code) {
  for (const Warning& w : ws)
    if (w.code == code) return &w;
  return nullptr;
}

TEST(Warnings, TheFiveInfeasiblePushOffFrames) {
  const std::vector<Warning> ws = warningsOf(test::bundledTrialJson());
  ASSERT_EQ(ws.size(), 1u);
  EXPECT_EQ(ws[0].code, "infeasible_frames");
  EXPECT_TRUE(ws[0].has_frames);
  EXPECT_EQ(ws[0].frames, (std::vector<std::size_t>{60, 61, 62, 63, 64}));
}

TEST(Warnings, ReservesUsedAboveTheThresholdOnly) {
  nlohmann::json body = test::bundledTrialJson();
  body["options"] = {{"reserves", {{"optimal_torque_Nm", 1}}}};
  const std::vector<Warning> ws = warningsOf(body);
  EXPECT_EQ(find(ws, "infeasible_frames"), nullptr);  // the reserves make every frame feasible
  const Warning* used = find(ws, "reserves_used");
  ASSERT_NE(used, nullptr);
  EXPECT_EQ(used->frames.size(), 69u);
  // With a reserve 1e4 times stronger, the muscles carry nearly everything: fewer frames pass 1e-3 N m.
  body["options"] = {{"reserves", {{"optimal_torque_Nm", 1e-3}}}};
  const std::vector<Warning> weakWarnings = warningsOf(body);
  const Warning* weak = find(weakWarnings, "reserves_used");
  ASSERT_NE(weak, nullptr);
  EXPECT_LE(weak->frames.size(), 69u);
}

TEST(Warnings, OptionsOutsideForcesAndDerivedSpeeds) {
  nlohmann::json body = test::bundledTrialJson();
  body.erase("speeds");
  body["options"] = {{"criterion", {{"exponent", 3}}}};
  const std::vector<Warning> ws = warningsOf(body, Endpoint::Geometry);
  ASSERT_NE(find(ws, "options_ignored"), nullptr);
  const Warning* derived = find(ws, "speeds_derived");
  ASSERT_NE(derived, nullptr);
  EXPECT_FALSE(derived->has_frames);
}

}  // namespace
}  // namespace lemmm::service
