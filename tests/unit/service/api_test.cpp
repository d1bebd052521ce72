// The API's names (service/src/api.cpp): every quantity's name, unit and stage, and the endpoints' paths.
#include "lemmm/service/api.hpp"

#include <gtest/gtest.h>

#include <set>

namespace lemmm::service {
namespace {

TEST(Api, QuantitiesRoundTripByNameWithTheirUnitsAndStages) {
  std::set<std::string_view> names;
  for (int q = 0; q < kNumQuantities; ++q) {
    const auto quantity = static_cast<Quantity>(q);
    EXPECT_EQ(quantityFromName(quantityName(quantity)), quantity);
    EXPECT_FALSE(quantityUnit(quantity).empty());
    names.insert(quantityName(quantity));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kNumQuantities));
  EXPECT_EQ(quantityFromName("nothing"), std::nullopt);
  EXPECT_EQ(quantityUnit(Quantity::Force), "N");
  EXPECT_EQ(quantityUnit(Quantity::PennationAngle), "rad");
  EXPECT_EQ(quantityStage(Quantity::MomentVectors), Stage::Geometry);
  EXPECT_EQ(quantityStage(Quantity::State), Stage::MuscleState);
  EXPECT_EQ(quantityStage(Quantity::Activation), Stage::Forces);
}

TEST(Api, EndpointsPathsAndStages) {
  EXPECT_EQ(endpointPath(Endpoint::Geometry), "/geometry");
  EXPECT_EQ(endpointPath(Endpoint::Forces), "/forces");
  EXPECT_EQ(endpointStage(Endpoint::MuscleState), Stage::MuscleState);
  static_assert(endpointPath(Endpoint::MuscleState) == "/muscle-state");  // the route table reads it at compile time
}

}  // namespace
}  // namespace lemmm::service
