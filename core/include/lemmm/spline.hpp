#pragma once
// Natural cubic splines (Numerical Recipes' SPLINE/SPLINT, which the thesis' FORTRAN uses), evaluated
// with their analytic first and second derivatives.
#include <span>
#include <vector>

namespace lemmm {

struct SplineValue {
  double value;
  double slope;      // dy/dx
  double curvature;  // d2y/dx2
};

class NaturalCubicSpline {
 public:
  NaturalCubicSpline() = default;
  // x strictly increasing, x.size() == y.size() >= 2 (callers validate; violated preconditions throw
  // std::invalid_argument).
  NaturalCubicSpline(std::span<const double> x, std::span<const double> y);

  // Outside [x.front(), x.back()] the end cubic is continued, as SPLINT does.
  [[nodiscard]] SplineValue eval(double x) const noexcept;
  [[nodiscard]] double value(double x) const noexcept { return eval(x).value; }

  [[nodiscard]] const std::vector<double>& knots() const noexcept { return x_; }
  [[nodiscard]] const std::vector<double>& values() const noexcept { return y_; }
  [[nodiscard]] const std::vector<double>& secondDerivatives() const noexcept { return m_; }
  [[nodiscard]] bool empty() const noexcept { return x_.empty(); }

 private:
  std::vector<double> x_, y_, m_;  // m_: second derivatives at the knots (natural: m_ front/back = 0)
};

}  // namespace lemmm
