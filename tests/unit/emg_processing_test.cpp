// EMG processing (core/src/emg_processing.cpp): the envelope against SciPy's definition, resampling, and
// the agreement measures against their definitions.
#include "lemmm/emg_processing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "lemmm/errors.hpp"

namespace lemmm {
namespace {

TEST(EmgProcessing, TheEnvelopeIsSciPysToAPartInABillionOfThePeak) {
  std::ifstream in(std::string(LEMMM_SOURCE_DIR) + "/tests/data/signal/butterworth.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const nlohmann::json f = nlohmann::json::parse(ss.str())["emg_envelope"];
  const std::vector<double> x = f["x"].get<std::vector<double>>(), want = f["y"].get<std::vector<double>>();
  const std::vector<double> y = emgEnvelope(x, f["fs_hz"].get<double>());
  ASSERT_EQ(y.size(), want.size());
  double peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    peak = std::max(peak, std::abs(want[i]));
    worst = std::max(worst, std::abs(y[i] - want[i]));
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LE(worst, 1e-9 * peak) << "worst " << worst << " of peak " << peak;
}

TEST(EmgProcessing, ResamplingIsLinearBetweenSamples) {
  const std::vector<double> t = {0.0, 0.001, 0.002, 0.003}, v = {0.0, 1.0, 4.0, 9.0};
  const std::vector<double> at = {0.0, 0.0005, 0.002, 0.0025, 0.003, 0.0001};
  const std::vector<double> r = resampleLinear(t, v, at);
  ASSERT_EQ(r.size(), 6u);
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[1], 0.5);
  EXPECT_DOUBLE_EQ(r[2], 4.0);
  EXPECT_DOUBLE_EQ(r[3], 6.5);
  EXPECT_DOUBLE_EQ(r[4], 9.0);
  EXPECT_NEAR(r[5], 0.1, 1e-12);  // going back in time is allowed
  const std::vector<double> outside = {0.004};
  EXPECT_THROW((void)resampleLinear(t, v, outside), InternalError);
}

TEST(EmgProcessing, PearsonLagAndAgreementByTheirDefinitions) {
  const std::vector<double> a = {1, 2, 3, 4, 5}, b = {2, 4, 6, 8, 10}, c = {5, 4, 3, 2, 1}, flat = {1, 1, 1, 1, 1};
  EXPECT_DOUBLE_EQ(pearson(a, b), 1.0);
  EXPECT_DOUBLE_EQ(pearson(a, c), -1.0);
  EXPECT_TRUE(std::isnan(pearson(a, flat)));
  // A bump and the same bump 5 frames (0.05 s) later: the measured one lags, -0.05 s, with r = 1.
  std::vector<double> pred(100), meas(100);
  for (int i = 0; i < 100; ++i) {
    pred[static_cast<std::size_t>(i)] = std::exp(-std::pow((i - 40) / 6.0, 2));
    meas[static_cast<std::size_t>(i)] = std::exp(-std::pow((i - 45) / 6.0, 2));
  }
  const LagResult lag = bestLag(pred, meas, 0.01);
  EXPECT_NEAR(lag.lag_s, -0.05, 1e-12);
  EXPECT_NEAR(lag.r, 1.0, 1e-12);
  EXPECT_NEAR(bestLag(meas, pred, 0.01).lag_s, 0.05, 1e-12);          // an envelope that leads: positive
  EXPECT_NEAR(bestLag(pred, meas, 0.01, 0.02).lag_s, -0.02, 1e-12);  // the window bounds the search
  // On above 20 % of each series' own peak: the two bumps agree except where only one is on.
  double both = 0.0;
  for (std::size_t i = 0; i < 100; ++i) both += ((pred[i] > 0.2) == (meas[i] > 0.2)) ? 1.0 : 0.0;
  EXPECT_DOUBLE_EQ(onAgreement(pred, meas), both / 100.0);
  EXPECT_DOUBLE_EQ(onAgreement(pred, pred), 1.0);
}

}  // namespace
}  // namespace lemmm
