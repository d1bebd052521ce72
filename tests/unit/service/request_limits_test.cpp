// The request bounds have one source, request_limits.hpp: api/openapi.yaml must state each bound as its
// schema's minimum/maximum (or exclusiveMinimum), and the decoder must refuse just outside and accept at
// the bounds, quoting them.
#include "lemmm/service/request_limits.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "requests.hpp"

namespace lemmm::service {
namespace {

std::string spec() {
  std::ifstream in(std::string(LEMMM_SOURCE_DIR) + "/api/openapi.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t indentOf(const std::string& line) { return line.find_first_not_of(' '); }

// The lines of components/schemas/<schema>'s property (its own key line excluded), as the spec writes them.
std::vector<std::string> propertyLines(const std::string& yaml, std::string_view schema, std::string_view property) {
  std::istringstream in(yaml);
  std::string line;
  bool inSchema = false;
  std::size_t propIndent = std::string::npos;
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    const std::size_t ind = indentOf(line);
    if (ind == 4) {
      if (inSchema && propIndent != std::string::npos) break;
      inSchema = line == "    " + std::string(schema) + ":";
      continue;
    }
    if (!inSchema) continue;
    if (propIndent != std::string::npos) {
      if (ind <= propIndent) break;
      out.push_back(line.substr(ind));
    } else if (line.substr(ind) == std::string(property) + ":") {
      propIndent = ind;
    }
  }
  return out;
}

bool has(const std::vector<std::string>& lines, const std::string& l) { return std::find(lines.begin(), lines.end(), l) != lines.end(); }

TEST(RequestLimits, TheSpecStatesEveryBoundOfTheTable) {
  const std::string yaml = spec();
  ASSERT_FALSE(yaml.empty());
  ASSERT_EQ(requestBounds().size(), 5u);
  for (const RequestBound& b : requestBounds()) {
    const std::vector<std::string> lines = propertyLines(yaml, b.schema, b.property);
    ASSERT_FALSE(lines.empty()) << b.schema << "." << b.property << " not found in api/openapi.yaml";
    EXPECT_TRUE(has(lines, (b.min_exclusive ? "exclusiveMinimum: " : "minimum: ") + boundText(b.min))) << b.pointer;
    EXPECT_TRUE(has(lines, "maximum: " + boundText(b.max))) << b.pointer;
  }
  EXPECT_NE(yaml.find("| frames (`time` entries) per request | " + std::to_string(kDefaultMaxFrames) + " |"), std::string::npos);
}

TEST(RequestLimits, BoundTextIsTheShortestFixedDecimal) {
  EXPECT_EQ(boundText(1e-3), "0.001");
  EXPECT_EQ(boundText(1e4), "10000");
  EXPECT_EQ(boundText(bounds::kSubjectHeight_m.min), "0.9");
  EXPECT_EQ(boundText(bounds::kSubjectHeight_m.max), "3.6");
  EXPECT_EQ(boundText(500.0), "500");
}

std::string withOptions(const std::string& options) {
  nlohmann::json t = requests::smallTrial();
  t["options"] = nlohmann::json::parse(options);
  return t.dump();
}

TEST(RequestLimits, TheDecoderHoldsRequestsToThem) {
  const Problem above = requests::rejection(withOptions(R"({"criterion": {"exponent": 10.000001}})"), Endpoint::Forces);
  ASSERT_EQ(above.status, 422);
  EXPECT_EQ(above.errors.at(0).pointer, bounds::kCriterionExponent.pointer);
  EXPECT_EQ(above.errors.at(0).message, "must be from 1 to 10 (got 10.000001)");
  EXPECT_EQ(requests::rejection(withOptions(R"({"criterion": {"exponent": 10}})"), Endpoint::Forces).status, 200);
  EXPECT_EQ(requests::rejection(withOptions(R"({"reserves": {"optimal_torque_Nm": 0.001}})"), Endpoint::Forces).status, 200);
  const Problem low = requests::rejection(withOptions(R"({"reserves": {"optimal_torque_Nm": 0.0009}})"), Endpoint::Forces);
  EXPECT_EQ(low.errors.at(0).message, "must be a number from 0.001 to 10000 (N m)");
  nlohmann::json t = requests::smallTrial();
  t["subject"] = {{"height_m", 1.7}, {"mass_kg", 0}};
  const Problem mass = requests::rejection(t.dump());
  ASSERT_EQ(mass.status, 422);
  EXPECT_EQ(mass.errors.at(0).pointer, bounds::kSubjectMass_kg.pointer);
  EXPECT_EQ(mass.errors.at(0).message, "must be a mass in kg, above 0 and at most 500");
  t["subject"] = {{"height_m", 3.6}, {"mass_kg", 500}};
  EXPECT_EQ(requests::rejection(t.dump()).status, 200);
  t["subject"] = {{"height_m", 3.61}};
  EXPECT_EQ(requests::rejection(t.dump()).errors.at(0).message,
            "must be a height in m from 0.9 to 3.6 (a uniform factor height / 1.8 m within [0.5, 2])");
}

}  // namespace
}  // namespace lemmm::service
