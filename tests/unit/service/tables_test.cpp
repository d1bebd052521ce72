// Tables (service/src/tables.cpp): one quantity of a computed request as CSV or Storage, a column per
// muscle (suffixed for two legs), the provenance in the Storage header.
#include "lemmm/service/tables.hpp"

#include <gtest/gtest.h>

#include "lemmm/formats/storage.hpp"
#include "lemmm/service/engine.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "requests.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

TEST(Tables, OneColumnPerMuscleAndARowPerFrame) {
  const Model& m = test::bundledModel();
  Engine engine(m, {"LEMMM", "abc"}, {1, 64});
  const DocumentChoice choice{ResponseFormat::Storage, {Quantity::MtLength, 0}};
  const Computed c = engine.compute(decodeRequest(m, Endpoint::Geometry, requests::smallTrial().dump()), choice);
  const formats::StorageTable t = formats::readStorage(engine.document(c), "table");
  ASSERT_EQ(t.columns.size(), 1 + m.muscles.size());
  EXPECT_EQ(t.columns[1], m.muscles[0].id);
  ASSERT_EQ(t.rows, 3u);
  EXPECT_DOUBLE_EQ(t.time(2), 0.02);
  for (std::size_t mu = 0; mu < m.muscles.size(); ++mu)
    EXPECT_EQ(t.at(1, 1 + mu), c.result.series(c.result.sides[0], mu)[1]) << m.muscles[mu].id;  // exact: shortest round trip
  bool hasHash = false;
  for (const auto& [k, v] : t.header) hasHash = hasHash || (k == "lemmm_model_sha256" && v == "abc");
  EXPECT_TRUE(hasHash);
  const std::string csv = encodeTable(m, c.request, c.result, ResponseFormat::Csv, choice.table);
  EXPECT_EQ(csv.substr(0, 5 + m.muscles[0].id.size()), "time," + m.muscles[0].id);
}

}  // namespace
}  // namespace lemmm::service
