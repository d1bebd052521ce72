// readScaleSet (formats/src/scale_set.cpp): OpenSim's ScaleSet syntax, every refusal a FormatError with its
// part and line.
#include "lemmm/formats/scale_set.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lemmm/formats/format_error.hpp"

namespace lemmm::formats {
namespace {

std::string fixture() {
  std::ifstream in(std::string(LEMMM_TEST_DATA_DIR) + "/opensim/subject01_scaleSet_applied.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t lineOfError(const std::string& xml) {
  try {
    (void)readScaleSet(xml, "subject");
  } catch (const FormatError& e) {
    EXPECT_EQ(e.part(), "subject");
    return e.line();
  }
  ADD_FAILURE() << "no FormatError";
  return 0;
}

TEST(ScaleSet, ReadsOpenSimsSubject01File) {
  const std::vector<ScaleEntry> s = readScaleSet(fixture(), "subject");
  ASSERT_FALSE(s.empty());
  bool femur = false;
  for (const ScaleEntry& e : s) {
    EXPECT_GT(e.line, 0u);
    for (double f : e.factors) EXPECT_GT(f, 0.0);
    if (e.segment == "femur_r") {
      femur = true;
      EXPECT_TRUE(e.apply);
    }
  }
  EXPECT_TRUE(femur);
}

TEST(ScaleSet, FactorsApplyAndLines) {
  const std::string xml =
      "<OpenSimDocument>\n<ScaleSet>\n<objects>\n"
      "<Scale>\n<scales> 1.1 1.2 1.3 </scales>\n<segment> tibia_l </segment>\n<apply>false</apply>\n</Scale>\n"
      "</objects>\n</ScaleSet>\n</OpenSimDocument>\n";
  const std::vector<ScaleEntry> s = readScaleSet(xml, "subject");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].segment, "tibia_l");
  EXPECT_EQ(s[0].factors[0], 1.1);
  EXPECT_EQ(s[0].factors[1], 1.2);
  EXPECT_EQ(s[0].factors[2], 1.3);
  EXPECT_FALSE(s[0].apply);
  EXPECT_EQ(s[0].line, 5u);
}

TEST(ScaleSet, RefusalsNameTheirLine) {
  EXPECT_EQ(lineOfError("<a>\n<b>\n</a>"), 2u);  // tinyxml2: the element left open
  EXPECT_EQ(lineOfError("<OpenSimDocument>\n<Nothing/>\n</OpenSimDocument>"), 1u);
  EXPECT_EQ(lineOfError("<ScaleSet><objects>\n<Scale>\n<scales>1 2</scales><segment>x</segment></Scale></objects></ScaleSet>"), 3u);
  EXPECT_EQ(lineOfError("<ScaleSet><objects>\n\n<Scale><segment>x</segment></Scale></objects></ScaleSet>"), 3u);
  EXPECT_EQ(lineOfError("<ScaleSet><objects><Scale><scales>1 1 1</scales><segment>x</segment>\n<apply>yes</apply></Scale></objects></ScaleSet>"), 2u);
}

}  // namespace
}  // namespace lemmm::formats
