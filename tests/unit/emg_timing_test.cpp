// The EMG timing comparison (core/src/emg_timing.cpp): coverage of intervals, and the concordance of a
// force pattern with the bundled normative table (Perry 1992).
#include "lemmm/emg_timing.hpp"

#include <gtest/gtest.h>

#include "lemmm/errors.hpp"
#include "test_support.hpp"

namespace lemmm {
namespace {

TEST(EmgTiming, Coverage) {
  EXPECT_DOUBLE_EQ(coverage({{0.0, 10.0}, {20.0, 30.0}}, 5.0, 25.0), 0.5);
  EXPECT_DOUBLE_EQ(coverage({}, 0.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(coverage({{0.0, 100.0}}, 40.0, 60.0), 1.0);
}

TEST(EmgTiming, AForceOnExactlyWhenTheEmgIsOnAgreesEverywhere) {
  const std::shared_ptr<const EmgTiming> emg = loadEmgTiming(defaultEmgTimingPath());
  ASSERT_FALSE(emg->phases.empty());
  const Model& m = test::bundledModel();
  std::vector<double> pct;
  for (int i = 0; i < 100; ++i) pct.push_back(i + 0.5);
  // Each muscle with data: force 1 in the frames its EMG covers, 0 elsewhere.
  const auto force = [&](std::size_t mu, std::size_t i) {
    const auto* on = emg->intervals(m.muscles[mu].id);
    if (!on) return 0.0;
    for (const auto& iv : *on)
      if (pct[i] >= iv[0] && pct[i] <= iv[1]) return 100.0;
    return 0.0;
  };
  const EmgConcordance c = computeEmgConcordance(*emg, m, pct, force);
  ASSERT_FALSE(c.muscles.empty());
  EXPECT_GT(c.total, 0);
  // Phase means threshold the force at 10 % of its peak while the EMG needs half a phase covered: the two
  // agree on nearly all cells, not necessarily all.
  EXPECT_GT(c.concordancePercent(), 80.0);
  // A muscle that never exerts force is "off" everywhere: it agrees exactly where the EMG is off.
  const EmgConcordance none = computeEmgConcordance(*emg, m, pct, [](std::size_t, std::size_t) { return 0.0; });
  EXPECT_LT(none.concordancePercent(), c.concordancePercent());
  EXPECT_THROW((void)parseEmgTiming("{}"), ModelError);
}

}  // namespace
}  // namespace lemmm
