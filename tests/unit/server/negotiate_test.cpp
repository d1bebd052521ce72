// Content negotiation (server/src/negotiate.cpp) and the table choice it shares with the command line
// (parseTableChoice, service/src/tables.cpp).
#include "negotiate.hpp"

#include <gtest/gtest.h>

namespace lemmm::server {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const RequestError& e) {
    return e.problem().errors.empty() ? e.problem().detail : e.problem().errors[0].message;
  }
  return "no error";
}

TEST(Negotiate, AcceptAndFormatChooseTheDocument) {
  EXPECT_EQ(negotiate(Endpoint::Forces, "", "", "", "", "").format, ResponseFormat::Json);
  const Negotiated csv = negotiate(Endpoint::Forces, "text/csv", "", "", "", "");
  EXPECT_EQ(csv.format, ResponseFormat::Csv);
  ASSERT_TRUE(csv.table);
  EXPECT_EQ(csv.table->quantity, Quantity::Force);
  EXPECT_EQ(negotiate(Endpoint::Geometry, "application/json;q=0.5, text/x-opensim-storage", "", "", "", "").format, ResponseFormat::Storage);
  EXPECT_EQ(negotiate(Endpoint::Geometry, "text/csv", "json", "", "", "").format, ResponseFormat::Json);  // ?format= wins
  const Negotiated ma = negotiate(Endpoint::Geometry, "", "sto", "moment_arms", "knee_angle", "");
  EXPECT_EQ(ma.table->quantity, Quantity::MomentArms);
  EXPECT_EQ(ma.table->component, *coordIndex("knee_angle"));
  EXPECT_EQ(negotiate(Endpoint::MuscleState, "", "csv", "", "", "").table->quantity, Quantity::StaticForce);
  try {
    (void)negotiate(Endpoint::Forces, "image/png", "", "", "", "");
    FAIL() << "no 406";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.problem().status, 406);
  }
}

TEST(Negotiate, MessagesNameTheQueryParameter) {
  EXPECT_EQ(messageOf([] { (void)negotiate(Endpoint::Forces, "", "xls", "", "", ""); }), "query parameter format: must be json, csv or sto");
  EXPECT_EQ(messageOf([] { (void)negotiate(Endpoint::Geometry, "", "csv", "force", "", ""); }),
            "query parameter quantity: \"force\" is not computed by /geometry");
  EXPECT_EQ(messageOf([] { (void)negotiate(Endpoint::Geometry, "", "csv", "moment_arms", "", ""); }),
            "query parameter coordinate: moment_arms needs ?coordinate= one of the model's coordinates");
  EXPECT_EQ(messageOf([] { (void)negotiate(Endpoint::Forces, "", "", "force", "", ""); }).rfind("query parameter quantity: applies to the table", 0),
            0u);
}

TEST(ParseTableChoice, TheCallerNamesTheParameters) {
  const ParameterNames flags{[](std::string_view p) { return "--" + std::string(p); }, [](std::string_view p) { return "--" + std::string(p); }};
  EXPECT_EQ(parseTableChoice(Endpoint::Forces, {"activation", "", ""}, flags).quantity, Quantity::Activation);
  EXPECT_EQ(parseTableChoice(Endpoint::Geometry, {"moment_vectors", "", "knee_z"}, flags).component, 3);
  EXPECT_EQ(messageOf([&] {
              (void)parseTableChoice(Endpoint::Geometry, {"moment_vectors", "", ""}, flags);
            }),
            "--component: moment_vectors needs --component hip_x, hip_y, hip_z, knee_z, ankle_z or subtalar_x");
  EXPECT_EQ(messageOf([&] {
              (void)parseTableChoice(Endpoint::Forces, {"state", "", ""}, flags);
            }),
            "--quantity: state is not a number series: ask for it as JSON");
  EXPECT_EQ(messageOf([&] {
              (void)parseTableChoice(Endpoint::Forces, {"force", "knee_angle", ""}, flags);
            }),
            "--coordinate: applies to moment_arms (coordinate) and moment_vectors (component) only");
}

}  // namespace
}  // namespace lemmm::server
