// Gait events (core/src/gait_cycle.cpp): percent of cycle, the extended first and last cycles, stance.
#include "lemmm/gait_cycle.hpp"

#include <gtest/gtest.h>

#include "lemmm/errors.hpp"

namespace lemmm {
namespace {

TEST(GaitCycle, PercentWithinAndBeyondTheHeelStrikes) {
  GaitEvents e;
  e.heel_strike_s = {1.0, 2.0, 3.5};
  const std::vector<double> t = {0.5, 1.0, 1.25, 2.0, 2.75, 3.5, 4.25};
  const std::vector<double> pct = gaitCyclePercent(e, t);
  ASSERT_EQ(pct.size(), t.size());
  EXPECT_DOUBLE_EQ(pct[0], 50.0);  // before the first heel strike: the first cycle extended backwards
  EXPECT_DOUBLE_EQ(pct[1], 0.0);
  EXPECT_DOUBLE_EQ(pct[2], 25.0);
  EXPECT_DOUBLE_EQ(pct[3], 0.0);
  EXPECT_DOUBLE_EQ(pct[4], 50.0);  // a 1.5 s cycle
  EXPECT_DOUBLE_EQ(pct[5], 0.0);
  EXPECT_DOUBLE_EQ(pct[6], 50.0);  // after the last: the last cycle extended forwards
}

TEST(GaitCycle, StanceUntilEachCyclesToeOffOrTheMeanOne) {
  GaitEvents e;
  e.heel_strike_s = {0.0, 1.0, 2.0};
  e.toe_off_s = {0.6};  // the second cycle has none: it takes the mean, 60 %
  const std::vector<double> t = {0.1, 0.59, 0.61, 1.5, 1.65, 1.9};
  const std::vector<bool> stance = stanceFrames(e, t, gaitCyclePercent(e, t));
  EXPECT_EQ(stance, (std::vector<bool>{true, true, false, true, false, false}));
  EXPECT_TRUE(stanceFrames(GaitEvents{{0.0, 1.0}, {}}, t, gaitCyclePercent(e, t)).empty());
  EXPECT_THROW((void)stanceFrames(e, t, {}), InternalError);  // the percent of other times
}

TEST(GaitCycle, ChecksNameTheOffendingList) {
  GaitEvents e;
  e.heel_strike_s = {1.0};
  const std::vector<GaitEventProblem> few = checkGaitEvents(e);
  ASSERT_FALSE(few.empty());
  EXPECT_EQ(few[0].kind, GaitEventProblem::Kind::TooFew);
  e.heel_strike_s = {1.0, 0.5};
  const std::vector<GaitEventProblem> order = checkGaitEvents(e);
  ASSERT_FALSE(order.empty());
  EXPECT_EQ(order[0].kind, GaitEventProblem::Kind::NotIncreasing);
  EXPECT_EQ(order[0].list, "heel_strike");
}

}  // namespace
}  // namespace lemmm
