// Primal-dual log-barrier interior-point method for the separable problem: the last resort when both the
// dual Newton method and the active-set fallback stall. Minimise f(x) - mu sum log(distance to bounds)
// subject to A x = b by Newton steps (diagonal Hessian, 6x6 Schur complement), with the fraction-to-the-
// boundary rule, mu reduced once each barrier problem is solved. Its near-optimal point seeds the
// active-set method, which makes the solution exact. In activation units (scaleToActivations).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "separable.hpp"

namespace lemmm::detail {

bool interiorPoint(const SepProblem& Pin, double tol, const SolverSettings& settings, VarArray& xio, int& iterations) {
  const SolverSettings::InteriorPoint& st = settings.interior_point;
  VarArray sc{};
  const SepProblem P = scaleToActivations(Pin, sc);
  const Index n = P.n, m = P.m;
  VarArray x{};
  for (Index j = 0; j < n; ++j) {
    const bool lo = std::isfinite(P.l[j]), hi = std::isfinite(P.u[j]);
    x[j] = lo && hi ? 0.5 * (P.l[j] + P.u[j]) : (lo ? P.l[j] + 1.0 : (hi ? P.u[j] - 1.0 : 0.0));
  }
  // Gradient and curvature of the barrier objective in variable j.
  auto barrier = [&](Index j, double mu, double& g, double& h) {
    g = P.gradient(j, x[j]);
    h = P.curvature(j, std::max(std::abs(x[j]), kTiny));
    if (std::isfinite(P.l[j])) {
      const double d = x[j] - P.l[j];
      g -= mu / d;
      h += mu / (d * d);
    }
    if (std::isfinite(P.u[j])) {
      const double d = P.u[j] - x[j];
      g += mu / d;
      h += mu / (d * d);
    }
    h = std::max(h, kTiny);
  };
  double mu = st.initial_barrier;
  iterations = 0;
  for (int outer = 0; outer < st.outer_iterations; ++outer) {
    for (int it = 0; it < st.inner_iterations; ++it) {
      ++iterations;
      Vec6 r = P.b;
      for (Index j = 0; j < n; ++j) r.noalias() -= P.A.col(j) * x[j];
      VarArray g{}, hinv{};
      Mat6 S = Mat6::Zero();
      Vec6 Ahg = Vec6::Zero();
      for (Index j = 0; j < n; ++j) {
        double h;
        barrier(j, mu, g[j], h);
        hinv[j] = 1.0 / h;
        S.noalias() += (hinv[j] * P.A.col(j)) * P.A.col(j).transpose();
        Ahg.noalias() += (hinv[j] * g[j]) * P.A.col(j);
      }
      for (Index q = m; q < kMaxRows; ++q) S(q, q) = 1.0;
      const Vec6 lambda = Eigen::LDLT<Mat6>(S).solve(r + Ahg);
      // Step and fraction-to-the-boundary rule.
      VarArray dx{};
      double alpha = 1.0, dmax = 0.0;
      for (Index j = 0; j < n; ++j) {
        dx[j] = hinv[j] * (P.A.col(j).dot(lambda) - g[j]);
        dmax = std::max(dmax, std::abs(dx[j]));
        if (dx[j] < 0.0 && std::isfinite(P.l[j])) alpha = std::min(alpha, -st.boundary_fraction * (x[j] - P.l[j]) / dx[j]);
        if (dx[j] > 0.0 && std::isfinite(P.u[j])) alpha = std::min(alpha, st.boundary_fraction * (P.u[j] - x[j]) / dx[j]);
      }
      for (Index j = 0; j < n; ++j) x[j] += alpha * dx[j];
      if (alpha == 1.0 && dmax <= st.step_tolerance && r.cwiseAbs().maxCoeff() <= st.residual_tolerance) break;
    }
    if (mu <= st.final_barrier) break;
    mu *= st.barrier_reduction;
  }
  // Values the barrier left within `snap` of a bound go onto it; the active-set method finishes.
  for (Index j = 0; j < n; ++j) {
    if (std::isfinite(P.l[j]) && x[j] - P.l[j] < st.snap) x[j] = P.l[j];
    if (std::isfinite(P.u[j]) && P.u[j] - x[j] < st.snap) x[j] = P.u[j];
    xio[j] = x[j] * sc[j];
  }
  int more = 0;
  bool ok = primalActiveSet(Pin, tol, settings.active_set, xio, more);
  iterations += more;
  if (!ok) {  // the barrier's own point may already be optimal
    const KktReport k = kktReport(Pin, xio, st.kkt_bound_rel);
    ok = k.max_torque_residual_Nm <= settings.dual.stall_factor * tol && k.stationarity <= st.kkt_rel && k.complementarity <= st.kkt_rel;
  }
  return ok;
}

}  // namespace lemmm::detail
