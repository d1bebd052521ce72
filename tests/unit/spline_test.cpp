#include "lemmm/errors.hpp"
#include "lemmm/spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lemmm {
namespace {

TEST(NaturalCubicSpline, PassesThroughKnotsWithNaturalEnds) {
  const std::vector<double> x = {-2.0, -1.1, 0.0, 0.4, 1.7, 3.0};
  const std::vector<double> y = {1.0, -0.5, 0.25, 2.0, 0.0, 1.5};
  const NaturalCubicSpline s(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s.value(x[i]), y[i], 1e-14);
  EXPECT_DOUBLE_EQ(s.eval(x.front()).curvature, 0.0);
  EXPECT_NEAR(s.eval(x.back()).curvature, 0.0, 1e-14);
}

TEST(NaturalCubicSpline, ReproducesStraightLinesExactly) {
  const std::vector<double> x = {0.0, 0.3, 1.0, 2.5};
  std::vector<double> y;
  for (double xi : x) y.push_back(3.0 * xi - 1.0);
  const NaturalCubicSpline s(x, y);
  for (double t : {-0.5, 0.1, 0.77, 2.2, 3.0}) {
    EXPECT_NEAR(s.value(t), 3.0 * t - 1.0, 1e-13);
    EXPECT_NEAR(s.eval(t).slope, 3.0, 1e-13);
  }
}

TEST(NaturalCubicSpline, SlopeAndCurvatureMatchFiniteDifferences) {
  const std::vector<double> x = {0.0, 0.5, 0.9, 1.6, 2.0, 3.1};
  const std::vector<double> y = {0.0, 0.4, -0.2, 0.9, 1.0, -0.3};
  const NaturalCubicSpline s(x, y);
  const double h = 1e-6;
  for (double t = -0.3; t < 3.4; t += 0.0731) {
    const double fd = (s.value(t + h) - s.value(t - h)) / (2 * h);
    EXPECT_NEAR(s.eval(t).slope, fd, 1e-7) << t;
    const double fd2 = (s.eval(t + h).slope - s.eval(t - h).slope) / (2 * h);
    EXPECT_NEAR(s.eval(t).curvature, fd2, 1e-5) << t;
  }
}

TEST(NaturalCubicSpline, ContinuousAcrossKnots) {
  const std::vector<double> x = {0.0, 1.0, 2.0, 4.0};
  const std::vector<double> y = {1.0, 0.0, 2.0, 1.0};
  const NaturalCubicSpline s(x, y);
  for (double k : {1.0, 2.0}) {
    const double e = 1e-9;
    EXPECT_NEAR(s.value(k - e), s.value(k + e), 1e-8);
    EXPECT_NEAR(s.eval(k - e).slope, s.eval(k + e).slope, 1e-7);
    EXPECT_NEAR(s.eval(k - e).curvature, s.eval(k + e).curvature, 1e-6);
  }
}

TEST(NaturalCubicSpline, RejectsUnsortedKnots) {
  const std::vector<double> x = {0.0, 2.0, 1.0};
  const std::vector<double> y = {0.0, 1.0, 2.0};
  EXPECT_THROW(NaturalCubicSpline(x, y), InternalError);
}

}  // namespace
}  // namespace lemmm
