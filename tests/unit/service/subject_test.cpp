// Subjects (service/src/subject.cpp): factors by segment and side, the patella's default, strength by
// mass, the cache key, and ScaleSet files through formats' reader.
#include "lemmm/service/subject.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lemmm::service {
namespace {

TEST(Subject, FactorsGoToTheirSideAndSegment) {
  Subject s;
  ProblemList p;
  setSegmentFactors(s, "femur_l", Vec3(1.0, 1.2, 1.0), "/f", p);
  setSegmentFactors(s, "pelvis", Vec3(1.1, 1.1, 1.1), "/p", p);
  setSegmentFactors(s, "torso", Vec3(1.0, 1.0, 1.0), "/t", p);
  EXPECT_FALSE(p.any());
  EXPECT_EQ(s.scales[index(Side::Left)][Body::Femur], Vec3(1.0, 1.2, 1.0));
  EXPECT_EQ(s.scales[index(Side::Right)][Body::Femur], Vec3::Ones());
  EXPECT_EQ(s.scales[index(Side::Right)][Body::Pelvis], Vec3(1.1, 1.1, 1.1));
  EXPECT_EQ(s.ignored_segments, (std::vector<std::string>{"torso"}));
  setSegmentFactors(s, "tibia_r", Vec3(1.0, 2.5, 1.0), "/x", p);
  ASSERT_TRUE(p.any());
}

TEST(Subject, FinishingSetsThePatellaStrengthAndKey) {
  Subject s;
  ProblemList p;
  setSegmentFactors(s, "tibia_r", Vec3(1.0, 1.1, 1.0), "/t", p);
  s.strength = "mass";
  s.mass_kg = 60.0;
  finishSubject(s);
  EXPECT_EQ(s.scales[index(Side::Right)][Body::Patella], Vec3(1.0, 1.1, 1.0));  // the tibia's
  EXPECT_DOUBLE_EQ(s.scales[index(Side::Right)].max_isometric_force_factor, std::pow(60.0 / kNominalMass_kg, 2.0 / 3.0));
  Subject same = s;
  finishSubject(same);
  EXPECT_EQ(same.key, s.key);
  Subject other = s;
  other.mass_kg = 61.0;
  finishSubject(other);
  EXPECT_NE(other.key, s.key);
}

TEST(Subject, ScaleSetProblemsNameThePartAndLine) {
  Subject s;
  ProblemList p;
  readScaleSet("<ScaleSet><objects>\n<Scale><scales>1 3 1</scales><segment>femur_r</segment></Scale></objects></ScaleSet>", "/subject", "subject", s,
               p);
  ASSERT_TRUE(p.any());
  try {
    p.raise();
  } catch (const RequestError& e) {
    ASSERT_EQ(e.problem().errors.size(), 1u);
    const ProblemItem& item = e.problem().errors[0];
    EXPECT_EQ(item.code, ItemCode::OutOfRange);
    EXPECT_EQ(item.part, "subject");
    EXPECT_EQ(item.line, 2u);
    EXPECT_EQ(item.message, "line 2: a scale factor of femur_r is not a positive finite number in [0.5, 2]");
  }
}

}  // namespace
}  // namespace lemmm::service
