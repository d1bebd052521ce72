// The body's one parse under limits (service/src/json_document.cpp): malformed JSON, duplicate keys,
// nesting, NUL bytes, numbers beyond double range, the frame budget; each refusal with its status and pointer.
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

TEST(Validator, MalformedJsonIs400AndPointsWhereItBreaks) {
  EXPECT_REJECTED("{\"time\": [0.0, ", 400, "/time/1");
  EXPECT_REJECTED("{\"time\": [0.0], \"coordinates\": {\"knee_angle\": [0.1,, 0.2]}}", 400, "/coordinates/knee_angle/1");
  EXPECT_REJECTED("not json", 400, "");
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
}  // namespace
}  // namespace lemmm::service
