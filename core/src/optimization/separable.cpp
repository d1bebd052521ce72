// The separable problem's building blocks shared by every solver: the per-variable minimizer and costs,
// the frame's separable form, the scaling to activations, and the one KKT checker.
#include "separable.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

namespace lemmm::detail {

void SepProblem::minimizer(Index j, double s, double& x, double& dxds) const noexcept {
  const double cj = c[j];
  double xj;
  double d;
  if (p == 2.0) {
    xj = s / (2.0 * cj);
    d = 1.0 / (2.0 * cj);
  } else if (s == 0.0) {
    xj = 0.0;
    d = 0.0;
  } else {
    const double mag = std::pow(std::abs(s) / (p * cj), 1.0 / (p - 1.0));
    xj = s > 0.0 ? mag : -mag;
    d = mag / ((p - 1.0) * std::abs(s));
  }
  if (xj <= l[j]) {
    xj = l[j];
    d = (p == 2.0 && s == 0.0 && l[j] == 0.0) ? d : 0.0;
  }
  if (xj >= u[j]) {
    xj = u[j];
    d = 0.0;
  }
  x = xj;
  dxds = d;
}

double SepProblem::cost(Index j, double x) const noexcept {
  const double ax = std::abs(x);
  return c[j] * (p == 2.0 ? ax * ax : std::pow(ax, p));
}

double SepProblem::gradient(Index j, double x) const noexcept { return p * c[j] * std::pow(std::abs(x), p - 1.0) * (x < 0.0 ? -1.0 : 1.0); }

double SepProblem::curvature(Index j, double abs_x) const noexcept { return p * (p - 1.0) * c[j] * std::pow(abs_x, p - 2.0); }

double SepProblem::torqueResidual(const VarArray& x) const noexcept {
  double worst = 0.0;
  for (Index q = 0; q < m; ++q) {
    double v = b(q);
    for (Index j = 0; j < n; ++j) v -= A(q, j) * x[j];
    worst = std::max(worst, std::abs(v));
  }
  return worst;
}

void makeSeparable(const ForceProblem& fp, const ForceOptions& o, const VarArray& upper, double p, SepProblem& P, std::array<int, kMaxVars>& var) {
  P = SepProblem{};
  P.m = fp.rows;
  P.p = p;
  for (Index r = 0; r < fp.rows; ++r) P.b(r) = fp.torque_Nm[r];
  Index n = 0;
  for (int i = 0; i < fp.muscles; ++i) {
    if (!(upper[i] > 0.0) || !(fp.scale_N[i] > 0.0)) continue;  // F^dyn = 0: fixed at zero (Section 4.3)
    P.A.col(n).head(P.m) = fp.A.col(i).head(P.m);
    P.c[n] = 1.0 / std::pow(fp.scale_N[i], p);
    P.l[n] = 0.0;
    P.u[n] = upper[i];
    var[n] = i;
    ++n;
  }
  if (o.reserves.enabled) {
    for (int r = 0; r < fp.rows; ++r) {
      P.A.col(n).setZero();
      P.A(r, n) = 1.0;
      P.c[n] = 1.0 / std::pow(o.reserves.optimal_torque_Nm, p);
      P.l[n] = -std::numeric_limits<double>::infinity();
      P.u[n] = std::numeric_limits<double>::infinity();
      var[n] = -1 - r;
      ++n;
    }
  }
  P.n = n;
}

SepProblem scaleToActivations(const SepProblem& P, VarArray& s) {
  SepProblem Q = P;
  for (Index j = 0; j < P.n; ++j) {
    s[j] = std::isfinite(P.u[j]) ? P.u[j] : std::pow(P.c[j], -1.0 / P.p);
    Q.c[j] = P.c[j] * std::pow(s[j], P.p);
    Q.l[j] = std::isfinite(P.l[j]) ? P.l[j] / s[j] : P.l[j];
    Q.u[j] = std::isfinite(P.u[j]) ? P.u[j] / s[j] : P.u[j];
    Q.A.col(j) = P.A.col(j) * s[j];
  }
  for (Index r = 0; r < P.m; ++r) {
    const double rmax = Q.A.row(r).head(P.n).cwiseAbs().maxCoeff();
    if (rmax > 0.0) {
      Q.A.row(r) /= rmax;
      Q.b(r) /= rmax;
    }
  }
  return Q;
}

double scaledTolerance(const SepProblem& P, const VarArray& s, double tol) noexcept {
  double rowmin = std::numeric_limits<double>::infinity();
  for (Index r = 0; r < P.m; ++r) {
    double rmax = 0.0;
    for (Index j = 0; j < P.n; ++j) rmax = std::max(rmax, std::abs(P.A(r, j) * s[j]));
    if (rmax > 0.0) rowmin = std::min(rowmin, 1.0 / rmax);
  }
  return std::isfinite(rowmin) ? tol * rowmin : tol;
}

KktReport kktReport(const SepProblem& P, const VarArray& x, double bound_rel) {
  KktReport k;
  const Index n = P.n, m = P.m;
  k.max_torque_residual_Nm = P.torqueResidual(x);
  using MatVR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxRows>;
  MatVR M(n, m);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1> gv(n);
  VarArray g{};
  std::array<int, kMaxVars> where{};  // -1 lower, 0 free, 1 upper
  Index rows = 0;
  double gmax = 0.0;
  for (Index j = 0; j < n; ++j) {
    g[j] = P.gradient(j, x[j]);
    gmax = std::max(gmax, std::abs(g[j]));
    const bool lo = std::isfinite(P.l[j]), hi = std::isfinite(P.u[j]);
    if (lo) k.max_bound_violation_N = std::max(k.max_bound_violation_N, P.l[j] - x[j]);
    if (hi) k.max_bound_violation_N = std::max(k.max_bound_violation_N, x[j] - P.u[j]);
    const double span = lo && hi ? P.u[j] - P.l[j] : 1.0;
    where[j] = lo && x[j] <= P.l[j] + bound_rel * span ? -1 : (hi && x[j] >= P.u[j] - bound_rel * span ? 1 : 0);
    if (where[j] == 0) {
      M.row(rows) = P.A.col(j).head(m).transpose();
      gv(rows) = g[j];
      ++rows;
    }
  }
  if (gmax == 0.0) return k;
  VecR lambda = VecR::Zero(m);
  if (rows > 0 && m > 0) lambda = M.topRows(rows).completeOrthogonalDecomposition().solve(gv.head(rows));
  for (Index j = 0; j < n; ++j) {
    double al = 0.0;
    for (Index q = 0; q < m; ++q) al += P.A(q, j) * lambda(q);
    const double red = (g[j] - al) / gmax;  // reduced gradient, relative
    if (where[j] == 0)
      k.stationarity = std::max(k.stationarity, std::abs(red));
    else if (where[j] < 0)
      k.complementarity = std::max(k.complementarity, -red);
    else
      k.complementarity = std::max(k.complementarity, red);
  }
  return k;
}

}  // namespace lemmm::detail

namespace lemmm {

KktReport checkKkt(const ForceProblem& fp, const Criterion& c, const ForceSolution& s, const ReserveOptions& reserves) {
  ForceOptions o;
  o.criterion = c;
  o.reserves = reserves;
  detail::SepProblem P;
  std::array<int, kMaxVars> var{};
  detail::makeSeparable(fp, o, fp.upper_N, c.exponent, P, var);
  detail::VarArray x{};
  for (Eigen::Index j = 0; j < P.n; ++j) x[j] = var[j] >= 0 ? s.force_N[var[j]] : s.reserve_torque_Nm[-1 - var[j]];
  KktReport k = detail::kktReport(P, x, o.settings.interior_point.kkt_bound_rel);
  // The muscles the separable form leaves out (F^dyn = 0) must carry no force.
  for (int i = 0; i < fp.muscles; ++i) k.max_bound_violation_N = std::max({k.max_bound_violation_N, -s.force_N[i], s.force_N[i] - fp.upper_N[i]});
  return k;
}

}  // namespace lemmm
