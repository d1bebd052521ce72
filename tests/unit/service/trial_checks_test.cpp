// checkTrial (service/src/trial_checks.cpp): the checks every trial passes whatever its form, with the
// pointers of the caller's naming.
#include "lemmm/service/trial_checks.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace lemmm::service {
namespace {

TrialDraft draftOf(std::vector<double> time, int coord, std::vector<double> values) {
  TrialDraft d;
  d.time_s = std::move(time);
  d.frames = d.time_s.size();
  d.time_ok = true;
  d.present[0] = true;
  d.trials[0].time_s = d.time_s;
  d.trials[0].coordinates_rad[static_cast<std::size_t>(coord)] = std::move(values);
  d.coordinate_given[0][static_cast<std::size_t>(coord)] = true;
  return d;
}

std::vector<ProblemItem> problemsOf(TrialDraft d) {
  ProblemList p;
  checkTrial(test::bundledModel(), d, JsonSeriesNames{false}, p);
  try {
    p.raise();
  } catch (const RequestError& e) {
    return e.problem().errors;
  }
  return {};
}

TEST(CheckTrial, AValidTrialPasses) {
  const int knee = *coordIndex("knee_angle");
  EXPECT_TRUE(problemsOf(draftOf({0.0, 0.01, 0.02}, knee, {-0.5, -0.6, -0.7})).empty());
}

TEST(CheckTrial, AKneeBeyondTheModelsRangeAtItsFrame) {
  const int knee = *coordIndex("knee_angle");
  const std::vector<ProblemItem> p = problemsOf(draftOf({0.0, 0.01, 0.02}, knee, {-0.5, 2.5, -0.7}));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].pointer, "/coordinates/knee_angle/1");
  EXPECT_EQ(p[0].code, ItemCode::OutOfRange);
}

TEST(CheckTrial, TimeStepsAndMagnitudes) {
  const int hip = *coordIndex("hip_flexion");
  const std::vector<ProblemItem> step = problemsOf(draftOf({0.0, 1e-7}, hip, {0.1, 0.1}));
  ASSERT_FALSE(step.empty());
  EXPECT_EQ(step[0].pointer, "/time/1");
  EXPECT_EQ(step[0].message, "time step below the limit of 1e-6 s");
  const std::vector<ProblemItem> big = problemsOf(draftOf({0.0, 2e6}, hip, {0.1, 0.1}));
  ASSERT_FALSE(big.empty());
  EXPECT_EQ(big[0].pointer, "/time/1");
}

}  // namespace
}  // namespace lemmm::service
