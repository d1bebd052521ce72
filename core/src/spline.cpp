#include "lemmm/spline.hpp"

#include "lemmm/errors.hpp"

#include <algorithm>
#include <stdexcept>

namespace lemmm {

NaturalCubicSpline::NaturalCubicSpline(std::span<const double> x, std::span<const double> y)
    : x_(x.begin(), x.end()), y_(y.begin(), y.end()), m_(x.size(), 0.0) {
  const std::size_t n = x_.size();
  // The model loader checks the knots (ModelError at their pointer): a violation here is a caller's bug.
  LEMMM_DEMAND(n >= 2 && y_.size() == n, "spline needs >= 2 knots and as many values");
  for (std::size_t i = 1; i < n; ++i) LEMMM_DEMAND(x_[i] > x_[i - 1], "spline knots must be strictly increasing");
  // Tridiagonal system for the second derivatives with m_0 = m_{n-1} = 0 (natural end conditions).
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double sig = (x_[i] - x_[i - 1]) / (x_[i + 1] - x_[i - 1]);
    const double p = sig * m_[i - 1] + 2.0;
    m_[i] = (sig - 1.0) / p;
    const double d = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]) - (y_[i] - y_[i - 1]) / (x_[i] - x_[i - 1]);
    u[i] = (6.0 * d / (x_[i + 1] - x_[i - 1]) - sig * u[i - 1]) / p;
  }
  m_[n - 1] = 0.0;
  for (std::size_t k = n - 1; k-- > 0;) m_[k] = m_[k] * m_[k + 1] + u[k];
  m_[0] = 0.0;  // exact zero (the recurrence gives it already; keep it bit-exact)
}

SplineValue NaturalCubicSpline::eval(double x) const noexcept {
  // Interval [lo, lo+1] containing x; the end intervals extend outwards.
  const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
  const std::size_t hi = static_cast<std::size_t>(it - x_.begin());
  const std::size_t lo = hi - 1;
  const double h = x_[hi] - x_[lo];
  const double a = (x_[hi] - x) / h;
  const double b = (x - x_[lo]) / h;
  const double ml = m_[lo], mh = m_[hi];
  SplineValue r{};
  r.value = a * y_[lo] + b * y_[hi] + ((a * a * a - a) * ml + (b * b * b - b) * mh) * (h * h) / 6.0;
  r.slope = (y_[hi] - y_[lo]) / h - (3.0 * a * a - 1.0) / 6.0 * h * ml + (3.0 * b * b - 1.0) / 6.0 * h * mh;
  r.curvature = a * ml + b * mh;
  return r;
}

}  // namespace lemmm
