// Primal active-set Newton method: the fallback when the dual Newton method stalls (large exponents, where
// the forces are infinitely steep functions of the multipliers at zero force). From the dual's last
// iterate, variables at a bound form the working set; Newton steps on the equality-constrained problem of
// the free variables (diagonal Hessian, a 6x6 Schur complement per step) restore the torques and the
// stationarity; a step blocked by a bound adds that variable to the working set, and a working-set variable
// whose multiplier has the wrong sign leaves it. In activation units (scaleToActivations).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "separable.hpp"

namespace lemmm::detail {

bool primalActiveSet(const SepProblem& Pin, double tol, const SolverSettings::ActiveSet& st, VarArray& xio, int& iterations) {
  VarArray sc{};
  const SepProblem P = scaleToActivations(Pin, sc);
  const Index n = P.n, m = P.m;
  VarArray x{};
  for (Index j = 0; j < n; ++j) x[j] = std::clamp(xio[j] / sc[j], P.l[j], P.u[j]);
  enum : char { Free, AtLower, AtUpper };
  std::array<char, kMaxVars> w{};
  for (Index j = 0; j < n; ++j) {
    w[j] = x[j] <= P.l[j] + st.bound_snap ? AtLower : (x[j] >= P.u[j] - st.bound_snap ? AtUpper : Free);
    if (w[j] == AtLower) x[j] = P.l[j];
    if (w[j] == AtUpper) x[j] = P.u[j];
  }
  // Tolerance on the scaled rows: the worst row scale maps it back to at most `tol` N m.
  const double rtol = scaledTolerance(Pin, sc, tol);
  for (int it = 0; it < st.max_iterations; ++it) {
    iterations = it + 1;
    Vec6 r = P.b;
    for (Index j = 0; j < n; ++j) r.noalias() -= P.A.col(j) * x[j];
    const double rn = r.cwiseAbs().maxCoeff();  // rows beyond m are zero
    // Newton step on the free variables: minimise g.d + d.H.d/2 subject to A_F d = r.
    VarArray g{}, hinv{};
    Mat6 S = Mat6::Zero();
    Vec6 Ahg = Vec6::Zero();
    // Curvatures of nearly inactive muscles vanish for p > 2 (h ~ x^(p-2)); floored at curvature_floor_rel
    // of the largest, they take bounded steps instead of swamping the Schur complement with round-off.
    double hmax = 0.0;
    for (Index j = 0; j < n; ++j)
      if (w[j] == Free) hmax = std::max(hmax, P.curvature(j, std::abs(x[j])));
    for (Index j = 0; j < n; ++j) {
      if (w[j] != Free) continue;
      g[j] = P.gradient(j, x[j]);
      const double h = std::max(P.curvature(j, std::abs(x[j])), std::max(st.curvature_floor_rel * hmax, kTiny));
      hinv[j] = 1.0 / h;
      S.noalias() += (hinv[j] * P.A.col(j)) * P.A.col(j).transpose();
      Ahg.noalias() += (hinv[j] * g[j]) * P.A.col(j);
    }
    double sdiag = kTiny;
    for (Index q = 0; q < m; ++q) sdiag = std::max(sdiag, S(q, q));
    for (Index q = 0; q < kMaxRows; ++q) S(q, q) = q < m ? S(q, q) + st.schur_regularization * sdiag : 1.0;
    const Vec6 lambda = Eigen::LDLT<Mat6>(S).solve(r + Ahg);
    VarArray dx{};
    double dmax = 0.0, alpha = 1.0;
    Index block = -1;
    for (Index j = 0; j < n; ++j) {
      if (w[j] != Free) continue;
      dx[j] = hinv[j] * (P.A.col(j).dot(lambda) - g[j]);
      dmax = std::max(dmax, std::abs(dx[j]));
      if (x[j] + dx[j] < P.l[j]) {
        const double a = (P.l[j] - x[j]) / dx[j];
        if (a < alpha) {
          alpha = a;
          block = j;
        }
      } else if (x[j] + dx[j] > P.u[j]) {
        const double a = (P.u[j] - x[j]) / dx[j];
        if (a < alpha) {
          alpha = a;
          block = j;
        }
      }
    }
    for (Index j = 0; j < n; ++j)
      if (w[j] == Free) x[j] = std::clamp(x[j] + alpha * dx[j], P.l[j], P.u[j]);
    if (block >= 0) {
      w[block] = x[block] <= 0.5 * (P.l[block] + P.u[block]) ? AtLower : AtUpper;
      x[block] = w[block] == AtLower ? P.l[block] : P.u[block];
      continue;
    }
    // Converged on the free set when the step (in activations) is at round-off and the torques are met to
    // torque_factor x tol N m, the dual's own stall rule (the Schur complement's conditioning limits the
    // last digits).
    double unscaled = 0.0;
    for (Index q = 0; q < m; ++q) {
      double v = Pin.b(q);
      for (Index j = 0; j < n; ++j) v -= Pin.A(q, j) * x[j] * sc[j];
      unscaled = std::max(unscaled, std::abs(v));
    }
    if (dmax > st.step_tolerance || (rn > rtol && unscaled > st.torque_factor * tol)) continue;  // not yet stationary
    // Stationary on the free set: a working-set variable whose multiplier has the wrong sign is released
    // (relative to the gradients: the objective itself can be ~1e-16 at p = 10).
    double gscale = 0.0;
    for (Index j = 0; j < n; ++j)
      if (w[j] == Free) gscale = std::max(gscale, std::abs(g[j]));
    Index release = -1;
    double worst = st.release_rel * std::max(gscale, kTiny);
    for (Index j = 0; j < n; ++j) {
      if (w[j] == Free) continue;
      const double red = P.gradient(j, x[j]) - P.A.col(j).dot(lambda);
      const double viol = w[j] == AtLower ? -red : red;
      if (viol > worst) {
        worst = viol;
        release = j;
      }
    }
    if (release < 0) {
      for (Index j = 0; j < n; ++j) xio[j] = std::clamp(x[j] * sc[j], Pin.l[j], Pin.u[j]);
      return true;
    }
    w[release] = Free;  // it starts at its bound, which it now leaves
  }
  return false;
}

}  // namespace lemmm::detail
