// The default solver: a dual Newton method on the separable problem (docs/optimization.md, "Dual Newton"),
// with continuation in the exponent for p != 2 and, as the whole-problem solver of faces and fallbacks,
// the primal active-set and interior-point methods behind it.
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "separable.hpp"

namespace lemmm::detail {
namespace {

struct DualEval {
  double psi;  // dual function value
  Vec6 r;      // b - A x(lambda)
};

DualEval evalDual(const SepProblem& P, const Vec6& lambda, VarArray& x, VarArray& D) noexcept {
  DualEval e;
  e.r = P.b;
  e.psi = lambda.dot(P.b);
  for (Index i = 0; i < P.n; ++i) {
    const double s = P.A.col(i).dot(lambda);
    P.minimizer(i, s, x[i], D[i]);
    e.psi += P.cost(i, x[i]) - s * x[i];
    e.r.noalias() -= P.A.col(i) * x[i];
  }
  return e;
}

// Multipliers for exponent P.p that fit a feasible force vector x: least squares of a_i . lambda =
// p c_i x_i^(p-1) over the muscles strictly inside their bounds.
bool fitMultipliers(const SepProblem& P, const VarArray& x, Vec6& lambda) {
  using MatVR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxRows>;
  MatVR M(P.n, P.m);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1> g(P.n);
  Index rows = 0;
  for (Index j = 0; j < P.n; ++j) {
    if (x[j] != 0.0 && x[j] < P.u[j]) {
      M.row(rows) = P.A.col(j).head(P.m).transpose();
      g(rows) = P.gradient(j, x[j]);
      ++rows;
    }
  }
  if (rows < P.m) return false;
  lambda.setZero();
  lambda.head(P.m) = M.topRows(rows).colPivHouseholderQr().solve(g.head(rows));
  return true;
}

}  // namespace

DualResult solveDual(const SepProblem& P, double tol, int max_iterations, const Vec6* lambda0, const SolverSettings::DualNewton& st) noexcept {
  DualResult res;
  const Index m = P.m;
  Vec6 lambda = Vec6::Zero();
  if (lambda0) lambda.head(m) = lambda0->head(m);
  VarArray D{};
  if (m == 0) {
    for (Index i = 0; i < P.n; ++i) {
      double dx;
      P.minimizer(i, 0.0, res.x[i], dx);
    }
    res.converged = true;
    return res;
  }
  DualEval e = evalDual(P, lambda, res.x, D);
  bool stalled = false;
  double best = std::numeric_limits<double>::infinity();
  int sinceBest = 0;
  for (int it = 0; it < max_iterations; ++it) {
    res.iterations = it;
    if (e.r.cwiseAbs().maxCoeff() <= tol) {
      res.converged = true;
      break;
    }
    // Newton system: (A diag(dx/ds) A^T) dlambda = r, the negative Hessian of the concave dual.
    Mat6 H = Mat6::Zero();
    for (Index i = 0; i < P.n; ++i)
      if (D[i] != 0.0) H.noalias() += (D[i] * P.A.col(i)) * P.A.col(i).transpose();
    // Jacobi scaling: the multipliers of different joints differ by orders of magnitude for large p. A row
    // without any free variable (or beyond m) gets a positive diagonal, keeping H positive definite.
    const double dmax = H.diagonal().maxCoeff();
    Vec6 scale;
    for (Index r = 0; r < kMaxRows; ++r) {
      if (!(H(r, r) > st.diagonal_floor_rel * std::max(dmax, 1.0))) H(r, r) = dmax > 0.0 ? st.empty_row_diagonal_rel * dmax : 1.0;
      scale(r) = 1.0 / std::sqrt(H(r, r));
    }
    Mat6 Hs = scale.asDiagonal() * H * scale.asDiagonal();
    Hs.diagonal().array() += st.regularization;
    const Vec6 step = scale.asDiagonal() * Eigen::LDLT<Mat6>(Hs).solve(scale.asDiagonal() * e.r);
    const double slope = e.r.dot(step);
    double t = 1.0;
    VarArray xt{}, Dt{};
    DualEval et;
    bool accepted = false;
    for (int ls = 0; ls < st.line_search_halvings; ++ls) {
      const Vec6 trial = lambda + t * step;
      et = evalDual(P, trial, xt, Dt);
      // Armijo on the dual function; near the solution its increase drops below rounding, where the
      // residual's decrease decides instead.
      if (et.psi >= e.psi + st.armijo * t * slope || et.r.cwiseAbs().maxCoeff() <= tol ||
          (std::abs(et.psi - e.psi) <= st.flat_dual_rel * std::abs(e.psi) && et.r.norm() < e.r.norm())) {
        lambda = trial;
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    if (!accepted) {  // no ascent possible at this precision
      stalled = true;
      break;
    }
    e = et;
    res.x = xt;
    D = Dt;
    res.iterations = it + 1;
    // Stagnation at the precision limit (the forces of large exponents grow like s^(1/(p-1)), infinitely
    // steep at s = 0, so the last digits of the torques do not follow the Newton model): stop once
    // stall_steps steps in a row have not improved the residual.
    const double rn = e.r.cwiseAbs().maxCoeff();
    if (rn < st.stall_improvement * best) {
      best = rn;
      sinceBest = 0;
    } else if (rn <= st.stall_factor * tol && ++sinceBest >= st.stall_steps) {
      stalled = true;
      break;
    }
  }
  // Stalled at machine precision (no ascent step exists any more) with the torques met to within
  // stall_factor x tol: as close as double precision gets for the steep forces of large exponents.
  const double rn = e.r.cwiseAbs().maxCoeff();
  res.converged = rn <= tol || (stalled && rn <= st.stall_factor * tol);
  res.lambda = lambda;
  return res;
}

// For p != 2 the dual is far from quadratic (for p = 10 the forces go as s^(1/9)), so Newton starts from
// the p = 2 problem with the same scales and follows the exponent in steps of at most continuation_step,
// refitting the multipliers at each step.
DualResult solveDualContinuation(const SepProblem& Pin, double tol, int iterations, const SolverSettings::DualNewton& st, int& total) {
  if (Pin.p == 2.0 || Pin.m == 0) {
    const DualResult d = solveDual(Pin, tol, iterations, nullptr, st);
    total += d.iterations;
    return d;
  }
  // Weights 1/d^p span 30 orders of magnitude for p = 10: solve in activations, rows normalised, with the
  // torque tolerance scaled like the rows (the result is unscaled at the end).
  VarArray sc{};
  const SepProblem P = scaleToActivations(Pin, sc);
  tol = scaledTolerance(Pin, sc, tol);
  SepProblem Q = P;
  auto withExponent = [&](double pk) {
    Q.p = pk;
    for (Index j = 0; j < P.n; ++j) Q.c[j] = std::pow(P.c[j], pk / P.p);
  };
  withExponent(2.0);
  DualResult d = solveDual(Q, std::max(tol, st.continuation_tolerance), iterations, nullptr, st);
  total += d.iterations;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(P.p - 2.0) / st.continuation_step)));
  for (int k = 1; k <= steps; ++k) {
    const bool last = k == steps;
    if (last)
      Q = P;
    else
      withExponent(2.0 + (P.p - 2.0) * k / steps);
    Vec6 lambda0;
    const bool warm = fitMultipliers(Q, d.x, lambda0);
    d = solveDual(Q, last ? tol : std::max(tol, st.continuation_tolerance), iterations, warm ? &lambda0 : nullptr, st);
    total += d.iterations;
  }
  for (Index j = 0; j < Pin.n; ++j) d.x[j] = std::clamp(d.x[j] * sc[j], Pin.l[j], Pin.u[j]);
  return d;
}

// The dual Newton method as a whole-problem solver (faces, min-max), with the primal fallbacks: from the
// dual's last iterate the active-set method, and if that cycles, the interior-point method.
bool dualSepSolver(const SepProblem& P, const SolverSettings& s, VarArray& x, int& iterations) {
  iterations = 0;
  const DualResult d = solveDualContinuation(P, s.torque_tolerance_Nm, s.dual.max_iterations, s.dual, iterations);
  x = d.x;
  if (d.converged) return true;
  int more = 0;
  const VarArray start = x;
  bool ok = primalActiveSet(P, s.torque_tolerance_Nm, s.active_set, x, more);
  if (!ok) {
    x = start;
    ok = interiorPoint(P, s.torque_tolerance_Nm, s, x, more);
  }
  iterations += more;
  return ok;
}

}  // namespace lemmm::detail
