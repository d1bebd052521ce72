// Static optimization: the dual Newton solver, bounded least squares for infeasible frames, the face
// reduction that makes "the forces that achieve the nearest torque" well posed, min-max activation, and an
// independent KKT check. docs/optimization.md explains the method.
#include "lemmm/optimization.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "optimization_internal.hpp"

namespace lemmm {

std::string_view toString(FrameStatus s) noexcept {
  switch (s) {
    case FrameStatus::Optimal: return "optimal";
    case FrameStatus::Infeasible: return "infeasible";
    case FrameStatus::IterationLimit: return "iteration_limit";
    case FrameStatus::SolverFailure: return "solver_failure";
  }
  return "solver_failure";
}

void buildForceProblem(const Model& model, const GeometryData& g, const std::vector<MuscleState>& states,
                       const std::array<bool, kNumTorqueCoords>& constrained,
                       const std::array<double, kNumTorqueCoords>& torque, const Criterion& criterion,
                       ForceProblem& out) noexcept {
  out.rows = 0;
  for (int q = 0; q < kNumTorqueCoords; ++q)
    if (constrained[static_cast<std::size_t>(q)]) {
      out.coord[static_cast<std::size_t>(out.rows)] = q;
      out.torque_Nm[static_cast<std::size_t>(out.rows)] = torque[static_cast<std::size_t>(q)];
      ++out.rows;
    }
  out.muscles = static_cast<int>(model.muscles.size());
  out.A.setZero();
  for (int i = 0; i < out.muscles; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    for (int r = 0; r < out.rows; ++r)
      out.A(r, i) = g.muscles[ui].moment_arm_m[static_cast<std::size_t>(out.coord[static_cast<std::size_t>(r)])];
    out.upper_N[ui] = std::max(states[ui].dynamic_force_N, 0.0);
    out.scale_N[ui] = criterion.type == CriterionType::Stress ? model.muscles[ui].params.max_isometric_force_N
                                                              : out.upper_N[ui];
  }
}

namespace detail {

// ---------------------------------------------------------------------------------------------------
// Separable problem  min sum_i c_i |x_i|^p  s.t.  A x = b, l <= x <= u  (A: m x n, m <= 6).
// ---------------------------------------------------------------------------------------------------

void SepProblem::minimizer(int i, double s, double& x, double& dxds) const noexcept {
  const auto ui = static_cast<std::size_t>(i);
  const double ci = c[ui];
  double xi;
  double d;
  if (p == 2.0) {
    xi = s / (2.0 * ci);
    d = 1.0 / (2.0 * ci);
  } else if (s == 0.0) {
    xi = 0.0;
    d = 0.0;
  } else {
    const double mag = std::pow(std::abs(s) / (p * ci), 1.0 / (p - 1.0));
    xi = s > 0.0 ? mag : -mag;
    d = mag / ((p - 1.0) * std::abs(s));
  }
  if (xi <= l[ui]) { xi = l[ui]; d = (p == 2.0 && s == 0.0 && l[ui] == 0.0) ? d : 0.0; }
  if (xi >= u[ui]) { xi = u[ui]; d = 0.0; }
  x = xi;
  dxds = d;
}

double SepProblem::cost(int i, double x) const noexcept {
  const double ax = std::abs(x);
  return c[static_cast<std::size_t>(i)] * (p == 2.0 ? ax * ax : std::pow(ax, p));
}

namespace {

using VecR = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;

// Fixed 6-row arithmetic: rows beyond P.m are zero in A and b and stay zero in lambda and r, so every
// vector is a fixed-size, vectorised Eigen type and nothing depends on the run-time row count.
using Vec6 = Eigen::Matrix<double, kMaxRows, 1>;
using Mat6 = Eigen::Matrix<double, kMaxRows, kMaxRows>;

struct DualEval {
  double psi;  // dual function value
  Vec6 r;      // b - A x(lambda)
};

DualEval evalDual(const SepProblem& P, const Vec6& lambda, std::array<double, kMaxVars>& x,
                  std::array<double, kMaxVars>& D) noexcept {
  DualEval e;
  e.r = P.b;
  e.psi = lambda.dot(P.b);
  for (int i = 0; i < P.n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double s = P.A.col(i).dot(lambda);
    P.minimizer(i, s, x[ui], D[ui]);
    e.psi += P.cost(i, x[ui]) - s * x[ui];
    e.r.noalias() -= P.A.col(i) * x[ui];
  }
  return e;
}

}  // namespace

DualResult solveDual(const SepProblem& P, double tol, int max_iterations, const VecRMax* lambda0) noexcept {
  DualResult res;
  const int m = P.m;
  Vec6 lambda = Vec6::Zero();
  if (lambda0) lambda.head(m) = lambda0->head(m);
  std::array<double, kMaxVars> D{};
  if (m == 0) {
    for (int i = 0; i < P.n; ++i) {
      double dx;
      P.minimizer(i, 0.0, res.x[static_cast<std::size_t>(i)], dx);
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
    for (int i = 0; i < P.n; ++i) {
      const double d = D[static_cast<std::size_t>(i)];
      if (d != 0.0) H.noalias() += (d * P.A.col(i)) * P.A.col(i).transpose();
    }
    // Jacobi scaling: the multipliers of different joints differ by orders of magnitude for large p. A row
    // without any free variable (or beyond m) gets a positive diagonal, keeping H positive definite.
    const double dmax = H.diagonal().maxCoeff();
    Vec6 scale;
    for (int r = 0; r < kMaxRows; ++r) {
      if (!(H(r, r) > 1e-300 * std::max(dmax, 1.0))) H(r, r) = dmax > 0.0 ? 1e-12 * dmax : 1.0;
      scale(r) = 1.0 / std::sqrt(H(r, r));
    }
    Mat6 Hs = scale.asDiagonal() * H * scale.asDiagonal();
    Hs.diagonal().array() += 1e-14;
    const Vec6 step = scale.asDiagonal() * Eigen::LDLT<Mat6>(Hs).solve(scale.asDiagonal() * e.r);
    const double slope = e.r.dot(step);
    double t = 1.0;
    std::array<double, kMaxVars> xt{}, Dt{};
    DualEval et;
    bool accepted = false;
    for (int ls = 0; ls < 60; ++ls) {
      const Vec6 trial = lambda + t * step;
      et = evalDual(P, trial, xt, Dt);
      // Armijo on the dual function; near the solution its increase drops below rounding, where the
      // residual's decrease decides instead.
      if (et.psi >= e.psi + 1e-4 * t * slope || et.r.cwiseAbs().maxCoeff() <= tol ||
          (std::abs(et.psi - e.psi) <= 1e-13 * std::abs(e.psi) && et.r.norm() < e.r.norm())) {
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
    // steep at s = 0, so the last digits of the torques do not follow the Newton model): stop once five
    // steps in a row have not improved the residual by 10 %.
    const double rn = e.r.cwiseAbs().maxCoeff();
    if (rn < 0.9 * best) {
      best = rn;
      sinceBest = 0;
    } else if (rn <= 100.0 * tol && ++sinceBest >= 5) {
      stalled = true;
      break;
    }
  }
  // Stalled at machine precision (no ascent step exists any more) with the torques met to within 100 tol:
  // as close as double precision gets for the steep forces of large exponents.
  const double rn = e.r.cwiseAbs().maxCoeff();
  res.converged = rn <= tol || (stalled && rn <= 100.0 * tol);
  res.lambda = lambda;
  res.residual_inf = rn;
  return res;
}


// ---------------------------------------------------------------------------------------------------
// Bounded-variable least squares (Stark & Parker 1995): min ||A F - T|| over 0 <= F <= u.
// The free set's columns stay linearly independent (at most `rows` of them), so every subproblem is a
// small full-rank least-squares solve.
// ---------------------------------------------------------------------------------------------------
BvlsResult boundedLeastSquares(const ForceProblem& p, const std::array<double, kMaxVars>& upper) {
  BvlsResult out;
  const int m = p.rows, n = p.muscles;
  using MatRV = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;
  VecR T(m);
  for (int r = 0; r < m; ++r) T(r) = p.torque_Nm[static_cast<std::size_t>(r)];
  enum : char { Lower, Upper, Free };
  std::array<char, kMaxVars> set{};
  std::array<double, kMaxVars> F{};
  set.fill(Lower);
  for (int i = 0; i < n; ++i)
    if (upper[static_cast<std::size_t>(i)] <= 0.0) set[static_cast<std::size_t>(i)] = Upper;  // F = 0 = u: fixed
  auto residual = [&]() {
    VecR r = T;
    for (int i = 0; i < n; ++i) r -= p.A.col(i).head(m) * F[static_cast<std::size_t>(i)];
    return r;
  };
  std::array<bool, kMaxVars> blocked{};
  int iter = 0;
  const int maxIter = 10 * (n + m) + 20;
  while (iter < maxIter) {
    ++iter;
    const VecR r = residual();
    const double scale = std::max(1.0, T.norm());
    const double rn = r.norm();
    if (rn <= 1e-14 * scale) { out.converged = true; break; }  // T achieved exactly
    // Most violated KKT condition among the bounded variables: the cosine between the residual and the
    // column, signed so that positive means "moving off the bound reduces the residual".
    int best = -1;
    double bestVal = 1e-12;
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (set[ui] == Free || upper[ui] <= 0.0 || blocked[ui]) continue;
      const double an = p.A.col(i).head(m).norm();
      if (an == 0.0) continue;
      const double w = p.A.col(i).head(m).dot(r) / (an * rn);
      const double score = set[ui] == Lower ? w : -w;
      if (score > bestVal) { bestVal = score; best = i; }
    }
    if (best < 0) { out.converged = true; break; }  // KKT conditions hold
    set[static_cast<std::size_t>(best)] = Free;
    // Inner loop: move towards the unconstrained least-squares solution on the free set.
    for (int inner = 0; inner < n + 2; ++inner) {
      std::array<int, kMaxRows + 1> idx{};
      int k = 0;
      for (int i = 0; i < n && k <= m; ++i)
        if (set[static_cast<std::size_t>(i)] == Free) idx[static_cast<std::size_t>(k++)] = i;
      if (k > m) {  // numerically dependent columns: drop the newcomer and stop trying it
        set[static_cast<std::size_t>(best)] = F[static_cast<std::size_t>(best)] >= upper[static_cast<std::size_t>(best)] ? Upper : Lower;
        blocked[static_cast<std::size_t>(best)] = true;
        break;
      }
      VecR rhs = T;
      for (int i = 0; i < n; ++i)
        if (set[static_cast<std::size_t>(i)] != Free) rhs -= p.A.col(i).head(m) * F[static_cast<std::size_t>(i)];
      MatRV Af(m, k);
      for (int j = 0; j < k; ++j) Af.col(j) = p.A.col(idx[static_cast<std::size_t>(j)]).head(m);
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1> z =
          Af.colPivHouseholderQr().solve(rhs);
      // Largest step towards z that keeps the free variables within their bounds.
      double alpha = 1.0;
      int hit = -1;
      for (int j = 0; j < k; ++j) {
        const auto ui = static_cast<std::size_t>(idx[static_cast<std::size_t>(j)]);
        const double zj = z(j), fj = F[ui];
        double a = 1.0;
        if (zj < 0.0) a = fj / (fj - zj);
        else if (zj > upper[ui]) a = (upper[ui] - fj) / (zj - fj);
        if (a < alpha) { alpha = a; hit = j; }
      }
      for (int j = 0; j < k; ++j) {
        const auto ui = static_cast<std::size_t>(idx[static_cast<std::size_t>(j)]);
        F[ui] += alpha * (z(j) - F[ui]);
      }
      if (hit < 0) break;  // all free variables inside: done with this outer step
      // Variables that reached a bound leave the free set.
      for (int j = 0; j < k; ++j) {
        const auto ui = static_cast<std::size_t>(idx[static_cast<std::size_t>(j)]);
        const double tolb = 1e-14 * std::max(1.0, upper[ui]);
        if (j == hit || F[ui] <= tolb || F[ui] >= upper[ui] - tolb) {
          if (F[ui] <= 0.5 * upper[ui]) { F[ui] = 0.0; set[ui] = Lower; }
          else { F[ui] = upper[ui]; set[ui] = Upper; }
        }
      }
      if (static_cast<int>(static_cast<std::size_t>(idx[static_cast<std::size_t>(hit)])) == best &&
          set[static_cast<std::size_t>(best)] != Free)
        blocked[static_cast<std::size_t>(best)] = true;  // the newcomer bounced straight back: rounding
    }
    // A variable that moved successfully unblocks the others.
    if (set[static_cast<std::size_t>(best)] == Free) blocked.fill(false);
  }
  out.iterations = iter;
  out.F = F;
  const VecR r = residual();
  for (int row = 0; row < m; ++row) out.achieved[static_cast<std::size_t>(row)] = T(row) - r(row);
  out.distance = r.norm();
  return out;
}

}  // namespace detail

// =====================================================================================================

namespace {

using detail::SepProblem;

void scatter(const SepProblem& P, const std::array<int, kMaxVars>& var, const std::array<double, kMaxVars>& x,
             ForceSolution& s) {
  s.force_N.fill(0.0);
  s.reserve_torque_Nm.fill(0.0);
  for (int j = 0; j < P.n; ++j) {
    const int v = var[static_cast<std::size_t>(j)];
    if (v >= 0) s.force_N[static_cast<std::size_t>(v)] = x[static_cast<std::size_t>(j)];
    else s.reserve_torque_Nm[static_cast<std::size_t>(-1 - v)] = x[static_cast<std::size_t>(j)];
  }
}

void finish(const ForceProblem& fp, const ForceOptions& o, double p, ForceSolution& s) {
  s.max_activation = 0.0;
  s.objective = 0.0;
  for (int i = 0; i < fp.muscles; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double F = s.force_N[ui];
    if (fp.upper_N[ui] > 0.0) s.max_activation = std::max(s.max_activation, F / fp.upper_N[ui]);
    if (fp.scale_N[ui] > 0.0 && F != 0.0) s.objective += std::pow(F / fp.scale_N[ui], p);
  }
  for (int r = 0; r < fp.rows; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    double achieved = s.reserve_torque_Nm[ur];
    for (int i = 0; i < fp.muscles; ++i) achieved += fp.A(r, i) * s.force_N[static_cast<std::size_t>(i)];
    s.residual_Nm[ur] = achieved - fp.torque_Nm[ur];
    if (o.reserves.enabled && s.reserve_torque_Nm[ur] != 0.0)
      s.objective += std::pow(std::abs(s.reserve_torque_Nm[ur]) / o.reserves.optimal_torque_Nm, p);
  }
  if (o.criterion.type == CriterionType::MinMax) s.objective = s.max_activation;
}

double feasibilityTolerance(const ForceProblem& fp) {
  double tmax = 0.0;
  for (int r = 0; r < fp.rows; ++r) tmax = std::max(tmax, std::abs(fp.torque_Nm[static_cast<std::size_t>(r)]));
  return 1e-9 * (1.0 + tmax);
}

// Infeasible frame: nearest achievable torque T* (unique), then the criterion's forces on its face.
void solveInfeasible(const ForceProblem& fp, const ForceOptions& o, double p, const detail::BvlsResult& bv,
                     detail::SepSolver solver, ForceSolution& s) {
  detail::VecRMax normal = detail::VecRMax::Zero();
  for (int r = 0; r < fp.rows; ++r)
    normal(r) = fp.torque_Nm[static_cast<std::size_t>(r)] - bv.achieved[static_cast<std::size_t>(r)];
  int it = 0;
  const bool ok = detail::solveOnFace(fp, fp.upper_N, p, bv.achieved, normal, o, solver, s, it);
  s.iterations += it + bv.iterations;
  s.status = ok ? FrameStatus::Infeasible : FrameStatus::IterationLimit;
}

}  // namespace

namespace detail {
// Multipliers for exponent P.p that fit a feasible force vector x: least squares of a_i . lambda =
// p c_i x_i^(p-1) over the muscles strictly inside their bounds.
bool fitMultipliers(const SepProblem& P, const std::array<double, kMaxVars>& x, detail::VecRMax& lambda) {
  using MatVR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxRows>;
  MatVR M(P.n, P.m);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1> g(P.n);
  int rows = 0;
  for (int j = 0; j < P.n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const double xj = x[uj];
    if (xj != 0.0 && xj < P.u[uj]) {
      M.row(rows) = P.A.col(j).head(P.m).transpose();
      g(rows) = P.p * P.c[uj] * std::pow(std::abs(xj), P.p - 1.0) * (xj < 0 ? -1.0 : 1.0);
      ++rows;
    }
  }
  if (rows < P.m) return false;
  lambda.setZero();
  lambda.head(P.m) = M.topRows(rows).colPivHouseholderQr().solve(g.head(rows));
  return true;
}

}  // namespace detail

namespace detail {

// The dual Newton method for any exponent p > 1. For p != 2 the dual is far from quadratic (for p = 10
// the forces go as s^(1/9)), so Newton starts from the p = 2 problem with the same scales and follows the
// exponent in steps of at most 0.5, refitting the multipliers at each step (continuation in p).
SepProblem scaleToActivations(const SepProblem& P, std::array<double, kMaxVars>& s) {
  SepProblem Q = P;
  for (int j = 0; j < P.n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    s[uj] = std::isfinite(P.u[uj]) ? P.u[uj] : std::pow(P.c[uj], -1.0 / P.p);
    Q.c[uj] = P.c[uj] * std::pow(s[uj], P.p);
    Q.l[uj] = std::isfinite(P.l[uj]) ? P.l[uj] / s[uj] : P.l[uj];
    Q.u[uj] = std::isfinite(P.u[uj]) ? P.u[uj] / s[uj] : P.u[uj];
    Q.A.col(j) = P.A.col(j) * s[uj];
  }
  for (int r = 0; r < P.m; ++r) {
    const double rmax = Q.A.row(r).head(P.n).cwiseAbs().maxCoeff();
    if (rmax > 0.0) {
      Q.A.row(r) /= rmax;
      Q.b(r) /= rmax;
    }
  }
  return Q;
}

DualResult solveDualContinuation(const SepProblem& Pin, double tol, int iterations, int& total) {
  if (Pin.p == 2.0 || Pin.m == 0) {
    const DualResult d = solveDual(Pin, tol, iterations, nullptr);
    total += d.iterations;
    return d;
  }
  // Weights 1/d^p span 30 orders of magnitude for p = 10: solve in activations, rows normalised, with the
  // torque tolerance scaled like the rows (then checked on the unscaled torques below).
  std::array<double, kMaxVars> sc{};
  const SepProblem P = scaleToActivations(Pin, sc);
  double rowmin = std::numeric_limits<double>::infinity();
  for (int r = 0; r < Pin.m; ++r) {
    double rmax = 0.0;
    for (int j = 0; j < Pin.n; ++j) rmax = std::max(rmax, std::abs(Pin.A(r, j) * sc[static_cast<std::size_t>(j)]));
    if (rmax > 0.0) rowmin = std::min(rowmin, 1.0 / rmax);
  }
  if (std::isfinite(rowmin)) tol *= rowmin;
  struct Unscale {
    const SepProblem& P0;
    const std::array<double, kMaxVars>& s;
    DualResult operator()(DualResult d) const {
      for (int j = 0; j < P0.n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        d.x[uj] = std::clamp(d.x[uj] * s[uj], P0.l[uj], P0.u[uj]);
      }
      d.residual_inf = 0.0;
      for (int r = 0; r < P0.m; ++r) {  // plain loops: GCC 12 misreads Eigen's head(m) on fixed vectors
        double v = P0.b(r);
        for (int j = 0; j < P0.n; ++j) v -= P0.A(r, j) * d.x[static_cast<std::size_t>(j)];
        d.residual_inf = std::max(d.residual_inf, std::abs(v));
      }
      return d;
    }
  } unscale{Pin, sc};
  SepProblem Q = P;
  auto withExponent = [&](double pk) {
    Q.p = pk;
    for (int j = 0; j < P.n; ++j) Q.c[static_cast<std::size_t>(j)] = std::pow(P.c[static_cast<std::size_t>(j)], pk / P.p);
  };
  withExponent(2.0);
  DualResult d = solveDual(Q, std::max(tol, 1e-6), iterations, nullptr);
  total += d.iterations;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(P.p - 2.0) / 0.5)));
  for (int k = 1; k <= steps; ++k) {
    const bool last = k == steps;
    if (last) Q = P;
    else withExponent(2.0 + (P.p - 2.0) * k / steps);
    VecRMax lambda0;
    const bool warm = fitMultipliers(Q, d.x, lambda0);
    d = solveDual(Q, last ? tol : std::max(tol, 1e-6), iterations, warm ? &lambda0 : nullptr);
    total += d.iterations;
  }
  return unscale(d);
}

}  // namespace detail

namespace {

// Min-max activation: t* = min max_i F_i / F^dyn_i by bisection on the achievability of T with bounds
// t F^dyn, then the tie-break that makes the forces unique: minimise sum (F_i / F^dyn_i)^2 with every
// activation at most t* (docs/optimization.md).
void solveMinMax(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s) {
  if (fp.rows == 0) { s.status = FrameStatus::Optimal; finish(fp, o, 2.0, s); return; }
  const detail::BvlsResult full = detail::boundedLeastSquares(fp, fp.upper_N);
  s.iterations = full.iterations;
  const double tolFeas = feasibilityTolerance(fp);
  if (full.distance > tolFeas) {
    solveInfeasible(fp, o, 2.0, full, detail::dualSepSolver, s);
    finish(fp, o, 2.0, s);
    return;
  }
  auto scaled = [&](double t) {
    std::array<double, kMaxVars> u{};
    for (int i = 0; i < fp.muscles; ++i) u[static_cast<std::size_t>(i)] = t * fp.upper_N[static_cast<std::size_t>(i)];
    return u;
  };
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    const detail::BvlsResult b = detail::boundedLeastSquares(fp, scaled(mid));
    s.iterations += b.iterations;
    (b.distance > tolFeas ? lo : hi) = mid;
  }
  // Supporting hyperplane at T of the zonotope with bounds t* F^dyn: its normal as seen from a slightly
  // smaller zonotope (the normal is constant over a facet).
  const detail::BvlsResult probe = detail::boundedLeastSquares(fp, scaled(hi * (1.0 - 1e-6)));
  detail::VecRMax normal = detail::VecRMax::Zero();
  std::array<double, kMaxRows> target{};
  for (int r = 0; r < fp.rows; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    normal(r) = fp.torque_Nm[ur] - probe.achieved[ur];
    target[ur] = fp.torque_Nm[ur];
  }
  ForceOptions o2 = o;
  o2.reserves.enabled = false;
  int it = 0;
  bool ok = normal.norm() > 0.0 && detail::solveOnFace(fp, scaled(hi), 2.0, target, normal, o2, detail::dualSepSolver, s, it);
  s.iterations += it;
  if (ok) {
    finish(fp, o, 2.0, s);
    for (int r = 0; r < fp.rows; ++r) ok = ok && std::abs(s.residual_Nm[static_cast<std::size_t>(r)]) <= 1e-6;
  }
  if (!ok) {
    // A mis-classified face (degenerate vertex): the regular problem with the caps opened by 1e-6.
    SepProblem P;
    std::array<int, kMaxVars> var{};
    detail::makeSep(fp, o2, scaled(std::min(hi * (1.0 + 1e-6), 1.0)), 2.0, P, var);
    for (int j = 0; j < P.n; ++j)
      P.c[static_cast<std::size_t>(j)] = 1.0 / std::pow(fp.upper_N[static_cast<std::size_t>(var[static_cast<std::size_t>(j)])], 2.0);
    const detail::DualResult d = detail::solveDual(P, o.torque_tolerance_Nm, std::max(o.max_iterations, 200), nullptr);
    s.iterations += d.iterations;
    scatter(P, var, d.x, s);
    ok = d.converged;
  }
  s.status = ok ? FrameStatus::Optimal : FrameStatus::IterationLimit;
  finish(fp, o, 2.0, s);
}

}  // namespace

namespace detail {

void makeSep(const ForceProblem& fp, const ForceOptions& o, const std::array<double, kMaxVars>& upper, double p,
             SepProblem& P, std::array<int, kMaxVars>& var) {
  P = SepProblem{};
  P.m = fp.rows;
  P.p = p;
  for (int r = 0; r < fp.rows; ++r) P.b(r) = fp.torque_Nm[static_cast<std::size_t>(r)];
  int n = 0;
  for (int i = 0; i < fp.muscles; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!(upper[ui] > 0.0) || !(fp.scale_N[ui] > 0.0)) continue;  // F^dyn = 0: fixed at zero (Section 4.3)
    const auto un = static_cast<std::size_t>(n);
    P.A.col(n).head(P.m) = fp.A.col(i).head(P.m);
    P.c[un] = 1.0 / std::pow(fp.scale_N[ui], p);
    P.l[un] = 0.0;
    P.u[un] = upper[ui];
    var[un] = i;
    ++n;
  }
  if (o.reserves.enabled) {
    for (int r = 0; r < fp.rows; ++r) {
      const auto un = static_cast<std::size_t>(n);
      P.A.col(n).setZero();
      P.A(r, n) = 1.0;
      P.c[un] = 1.0 / std::pow(o.reserves.optimal_torque_Nm, p);
      P.l[un] = -std::numeric_limits<double>::infinity();
      P.u[un] = std::numeric_limits<double>::infinity();
      var[un] = -1 - r;
      ++n;
    }
  }
  P.n = n;
}

// Primal active-set Newton method: the fallback when the dual Newton method stalls (large exponents,
// where the forces are infinitely steep functions of the multipliers at zero force). From the dual's last
// iterate, variables at a bound form the working set; Newton steps on the equality-constrained problem of
// the free variables (diagonal Hessian, a 6x6 Schur complement per step) restore the torques and the
// stationarity; a step blocked by a bound adds that variable to the working set, and a working-set variable
// whose multiplier has the wrong sign leaves it. In activation units (scaleToActivations).
bool primalActiveSet(const SepProblem& Pin, double tol, std::array<double, kMaxVars>& xio, int& iterations) {
  std::array<double, kMaxVars> sc{};
  const SepProblem P = scaleToActivations(Pin, sc);
  const int n = P.n, m = P.m;
  std::array<double, kMaxVars> x{};
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    x[uj] = std::clamp(xio[uj] / sc[uj], P.l[uj], P.u[uj]);
  }
  enum : char { Free, AtLower, AtUpper };
  std::array<char, kMaxVars> w{};
  const double eb = 1e-12;
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    w[uj] = x[uj] <= P.l[uj] + eb ? AtLower : (x[uj] >= P.u[uj] - eb ? AtUpper : Free);
    if (w[uj] == AtLower) x[uj] = P.l[uj];
    if (w[uj] == AtUpper) x[uj] = P.u[uj];
  }
  auto torqueResidual = [&](Vec6& r) {
    r = P.b;
    for (int j = 0; j < n; ++j) r.noalias() -= P.A.col(j) * x[static_cast<std::size_t>(j)];
    return r.cwiseAbs().maxCoeff();  // rows beyond m are zero
  };
  // Tolerance on the scaled rows: the worst row scale maps it back to at most `tol` N m.
  double rowmin = std::numeric_limits<double>::infinity();
  for (int r = 0; r < m; ++r) {
    double rmax = 0.0;
    for (int j = 0; j < n; ++j) rmax = std::max(rmax, std::abs(Pin.A(r, j) * sc[static_cast<std::size_t>(j)]));
    if (rmax > 0.0) rowmin = std::min(rowmin, 1.0 / rmax);
  }
  const double rtol = std::isfinite(rowmin) ? tol * rowmin : tol;
  const double p = P.p;
  for (int it = 0; it < 200; ++it) {
    iterations = it + 1;
    Vec6 r;
    const double rn = torqueResidual(r);
    // Newton step on the free variables: minimise g.d + d.H.d/2 subject to A_F d = r.
    std::array<double, kMaxVars> g{}, hinv{};
    Mat6 S = Mat6::Zero();
    Vec6 Ahg = Vec6::Zero();
    int nfree = 0;
    // Curvatures of nearly inactive muscles vanish for p > 2 (h ~ x^(p-2)); floored at 1e-6 of the largest,
    // they take bounded steps instead of swamping the Schur complement with round-off.
    double hmax = 0.0;
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (w[uj] != Free) continue;
      const double a = std::abs(x[uj]);
      hmax = std::max(hmax, p * (p - 1.0) * P.c[uj] * std::pow(a, p - 2.0));
    }
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (w[uj] != Free) continue;
      ++nfree;
      const double a = std::abs(x[uj]), sgn = x[uj] < 0.0 ? -1.0 : 1.0;
      g[uj] = p * P.c[uj] * std::pow(a, p - 1.0) * sgn;
      const double h = std::max(p * (p - 1.0) * P.c[uj] * std::pow(a, p - 2.0), std::max(1e-6 * hmax, 1e-300));
      hinv[uj] = 1.0 / h;
      S.noalias() += (hinv[uj] * P.A.col(j)) * P.A.col(j).transpose();
      Ahg.noalias() += (hinv[uj] * g[uj]) * P.A.col(j);
    }
    double sdiag = 1e-300;
    for (int q = 0; q < m; ++q) sdiag = std::max(sdiag, S(q, q));
    for (int q = 0; q < kMaxRows; ++q) S(q, q) = q < m ? S(q, q) + 1e-14 * sdiag : 1.0;
    const Vec6 lambda = Eigen::LDLT<Mat6>(S).solve(r + Ahg);
    std::array<double, kMaxVars> dx{};
    double dmax = 0.0, alpha = 1.0;
    int block = -1;
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (w[uj] != Free) continue;
      dx[uj] = hinv[uj] * (P.A.col(j).dot(lambda) - g[uj]);
      dmax = std::max(dmax, std::abs(dx[uj]));
      if (x[uj] + dx[uj] < P.l[uj]) {
        const double a = (P.l[uj] - x[uj]) / dx[uj];
        if (a < alpha) { alpha = a; block = j; }
      } else if (x[uj] + dx[uj] > P.u[uj]) {
        const double a = (P.u[uj] - x[uj]) / dx[uj];
        if (a < alpha) { alpha = a; block = j; }
      }
    }
    // Damp the step where the objective is far from quadratic (p != 2): no variable moves by more than half
    // its distance to zero in one step unless that reaches its bound.
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (w[uj] == Free) x[uj] = std::clamp(x[uj] + alpha * dx[uj], P.l[uj], P.u[uj]);
    }
    if (block >= 0) {
      const auto ub = static_cast<std::size_t>(block);
      w[ub] = x[ub] <= 0.5 * (P.l[ub] + P.u[ub]) ? AtLower : AtUpper;
      x[ub] = w[ub] == AtLower ? P.l[ub] : P.u[ub];
      continue;
    }
    // Converged on the free set when the step (in activations) is at round-off and the torques are met to
    // 100 tol N m, the dual's own stall rule (the Schur complement's conditioning limits the last digits).
    double unscaled = 0.0;
    for (int q = 0; q < m; ++q) {
      double v = Pin.b(q);
      for (int j = 0; j < n; ++j) v -= Pin.A(q, j) * x[static_cast<std::size_t>(j)] * sc[static_cast<std::size_t>(j)];
      unscaled = std::max(unscaled, std::abs(v));
    }
    if (dmax > 1e-9 || (rn > rtol && unscaled > 100.0 * tol)) continue;  // not yet stationary on the free set
    // Stationary on the free set: a working-set variable whose multiplier has the wrong sign is released
    // (relative to the gradients: the objective itself can be ~1e-16 at p = 10).
    double gscale = 0.0;
    for (int j = 0; j < n; ++j)
      if (w[static_cast<std::size_t>(j)] == Free) gscale = std::max(gscale, std::abs(g[static_cast<std::size_t>(j)]));
    int release = -1;
    double worst = 1e-10 * std::max(gscale, 1e-300);
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (w[uj] == Free) continue;
      const double a = std::abs(x[uj]), sgn = x[uj] < 0.0 ? -1.0 : 1.0;
      const double red = p * P.c[uj] * std::pow(a, p - 1.0) * sgn - P.A.col(j).dot(lambda);
      const double viol = w[uj] == AtLower ? -red : red;
      if (viol > worst) { worst = viol; release = j; }
    }
    if (release < 0) {
      for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        xio[uj] = std::clamp(x[uj] * sc[uj], Pin.l[uj], Pin.u[uj]);
      }
      (void)nfree;
      return true;
    }
    w[static_cast<std::size_t>(release)] = Free;
    // A released variable starts just inside its bound.
    const auto ur = static_cast<std::size_t>(release);
    x[ur] = w[ur] == AtLower ? P.l[ur] : x[ur];
  }
  return false;
}

// The optimality conditions of a separable problem at x, checked directly: torques within `torque_tol`,
// stationarity on the variables strictly inside their bounds with least-squares multipliers, and the sign of
// the reduced gradient at active bounds, both relative to the largest gradient, within `rel_tol`.
bool satisfiesKkt(const SepProblem& P, const std::array<double, kMaxVars>& x, double torque_tol, double rel_tol) {
  const int n = P.n, m = P.m;
  for (int q = 0; q < m; ++q) {
    double v = P.b(q);
    for (int j = 0; j < n; ++j) v -= P.A(q, j) * x[static_cast<std::size_t>(j)];
    if (std::abs(v) > torque_tol) return false;
  }
  using MatVR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxRows>;
  MatVR M(n, m);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1> gv(n);
  std::array<double, kMaxVars> g{};
  std::array<int, kMaxVars> where{};  // -1 lower, 0 free, 1 upper
  int rows = 0;
  double gmax = 0.0;
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const double a = std::abs(x[uj]), sgn = x[uj] < 0.0 ? -1.0 : 1.0;
    g[uj] = P.p * P.c[uj] * std::pow(a, P.p - 1.0) * sgn;
    gmax = std::max(gmax, std::abs(g[uj]));
    const double span = std::isfinite(P.u[uj]) && std::isfinite(P.l[uj]) ? P.u[uj] - P.l[uj] : 1.0;
    where[uj] = std::isfinite(P.l[uj]) && x[uj] <= P.l[uj] + 1e-7 * span ? -1
              : (std::isfinite(P.u[uj]) && x[uj] >= P.u[uj] - 1e-7 * span ? 1 : 0);
    if (where[uj] == 0) {
      M.row(rows) = P.A.col(j).head(m).transpose();
      gv(rows) = g[uj];
      ++rows;
    }
  }
  if (gmax == 0.0) return true;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1> lambda = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>::Zero(m);
  if (rows > 0) lambda = M.topRows(rows).completeOrthogonalDecomposition().solve(gv.head(rows));
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    double al = 0.0;
    for (int q = 0; q < m; ++q) al += P.A(q, j) * lambda(q);
    const double red = (g[uj] - al) / gmax;
    if ((where[uj] == 0 && std::abs(red) > rel_tol) || (where[uj] < 0 && red < -rel_tol) || (where[uj] > 0 && red > rel_tol))
      return false;
  }
  return true;
}

// Primal-dual log-barrier interior-point method for the separable problem (the last resort when both the
// dual Newton method and the active-set fallback stall): minimise f(x) - mu sum log(distance to bounds)
// subject to A x = b by Newton steps (diagonal Hessian, 6x6 Schur complement), with the fraction-to-the-
// boundary rule, mu divided by 10 once each barrier problem is solved. Its near-optimal point seeds the
// active-set method, which makes the solution exact. In activation units (scaleToActivations).
bool interiorPoint(const SepProblem& Pin, double tol, std::array<double, kMaxVars>& xio, int& iterations) {
  std::array<double, kMaxVars> sc{};
  const SepProblem P = scaleToActivations(Pin, sc);
  const int n = P.n, m = P.m;
  const double p = P.p;
  std::array<double, kMaxVars> x{};
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const bool lo = std::isfinite(P.l[uj]), hi = std::isfinite(P.u[uj]);
    x[uj] = lo && hi ? 0.5 * (P.l[uj] + P.u[uj]) : (lo ? P.l[uj] + 1.0 : (hi ? P.u[uj] - 1.0 : 0.0));
  }
  auto barrierGrad = [&](int j, double& g, double& h, double mu) {
    const auto uj = static_cast<std::size_t>(j);
    const double a = std::abs(x[uj]), sgn = x[uj] < 0.0 ? -1.0 : 1.0;
    g = p * P.c[uj] * std::pow(a, p - 1.0) * sgn;
    h = p * (p - 1.0) * P.c[uj] * std::pow(std::max(a, 1e-300), p - 2.0);
    if (std::isfinite(P.l[uj])) { const double d = x[uj] - P.l[uj]; g -= mu / d; h += mu / (d * d); }
    if (std::isfinite(P.u[uj])) { const double d = P.u[uj] - x[uj]; g += mu / d; h += mu / (d * d); }
    h = std::max(h, 1e-300);
  };
  double mu = 0.1;
  iterations = 0;
  for (int outer = 0; outer < 40; ++outer) {
    for (int it = 0; it < 50; ++it) {
      ++iterations;
      Vec6 r = P.b;
      for (int j = 0; j < n; ++j) r.noalias() -= P.A.col(j) * x[static_cast<std::size_t>(j)];
      std::array<double, kMaxVars> g{}, hinv{};
      Mat6 S = Mat6::Zero();
      Vec6 Ahg = Vec6::Zero();
      for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        double h;
        barrierGrad(j, g[uj], h, mu);
        hinv[uj] = 1.0 / h;
        S.noalias() += (hinv[uj] * P.A.col(j)) * P.A.col(j).transpose();
        Ahg.noalias() += (hinv[uj] * g[uj]) * P.A.col(j);
      }
      for (int q = m; q < kMaxRows; ++q) S(q, q) = 1.0;
      const Vec6 lambda = Eigen::LDLT<Mat6>(S).solve(r + Ahg);
      // Step and fraction-to-the-boundary rule.
      std::array<double, kMaxVars> dx{};
      double alpha = 1.0, dmax = 0.0, stat = 0.0;
      for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        dx[uj] = hinv[uj] * (P.A.col(j).dot(lambda) - g[uj]);
        dmax = std::max(dmax, std::abs(dx[uj]));
        stat = std::max(stat, std::abs(g[uj] - P.A.col(j).dot(lambda)));
        if (dx[uj] < 0.0 && std::isfinite(P.l[uj])) alpha = std::min(alpha, -0.995 * (x[uj] - P.l[uj]) / dx[uj]);
        if (dx[uj] > 0.0 && std::isfinite(P.u[uj])) alpha = std::min(alpha, 0.995 * (P.u[uj] - x[uj]) / dx[uj]);
      }
      for (int j = 0; j < n; ++j) x[static_cast<std::size_t>(j)] += alpha * dx[static_cast<std::size_t>(j)];
      if (alpha == 1.0 && dmax <= 1e-10 && r.cwiseAbs().maxCoeff() <= 1e-12) break;  // barrier problem solved
      (void)stat;
    }
    if (mu <= 1e-14) break;
    mu *= 0.1;
  }
  // Snap muscles the barrier left within 1e-9 of a bound onto it; the active-set method finishes.
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (std::isfinite(P.l[uj]) && x[uj] - P.l[uj] < 1e-9) x[uj] = P.l[uj];
    if (std::isfinite(P.u[uj]) && P.u[uj] - x[uj] < 1e-9) x[uj] = P.u[uj];
    xio[uj] = x[uj] * sc[uj];
  }
  int more = 0;
  bool ok = primalActiveSet(Pin, tol, xio, more);
  iterations += more;
  if (!ok) ok = satisfiesKkt(Pin, xio, 100.0 * tol, 1e-7);  // the barrier's own point may already be optimal
  return ok;
}

bool dualSepSolver(const SepProblem& P, const ForceOptions& o, std::array<double, kMaxVars>& x, int& iterations) {
  iterations = 0;
  const DualResult d = solveDualContinuation(P, o.torque_tolerance_Nm, std::max(o.max_iterations, 200), iterations);
  x = d.x;
  if (d.converged) return true;
  int more = 0;
  std::array<double, kMaxVars> start = x;
  bool ok = primalActiveSet(P, o.torque_tolerance_Nm, x, more);
  if (!ok) {
    x = start;
    ok = interiorPoint(P, o.torque_tolerance_Nm, x, more);
  }
  iterations += more;
  return ok;
}

// Forces that achieve `target` (a point on the boundary of the achievable set {A F : 0 <= F <= u}) and
// minimise the criterion there. `normal` is an outward normal of the supporting hyperplane at `target`:
// muscles whose moment-arm column has a positive component along it are at their upper bound, negative at
// zero, and the rest (the face's generators) are free. The free muscles' constraint is projected onto the
// span of their columns, where `target` is interior, so the reduced problem is regular.
bool solveOnFace(const ForceProblem& fp, const std::array<double, kMaxVars>& upper, double p,
                 const std::array<double, kMaxRows>& target, const VecRMax& normal, const ForceOptions& o,
                 SepSolver solver, ForceSolution& s, int& iterations) {
  const int m = fp.rows;
  const double nn = normal.head(m).norm();
  double amax = 0.0;
  for (int i = 0; i < fp.muscles; ++i) amax = std::max(amax, fp.A.col(i).head(m).norm());
  const double tolg = 1e-7 * nn * amax;
  s.force_N.fill(0.0);
  s.reserve_torque_Nm.fill(0.0);
  std::array<int, kMaxVars> freeIdx{};
  int nf = 0;
  VecR rhs(m);
  for (int r = 0; r < m; ++r) rhs(r) = target[static_cast<std::size_t>(r)];
  for (int i = 0; i < fp.muscles; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!(upper[ui] > 0.0)) continue;
    const double g = fp.A.col(i).head(m).dot(normal.head(m));
    if (g > tolg) s.force_N[ui] = upper[ui];
    else if (g < -tolg) s.force_N[ui] = 0.0;
    else { freeIdx[static_cast<std::size_t>(nf++)] = i; continue; }
    rhs -= fp.A.col(i).head(m) * s.force_N[ui];
  }
  iterations = 0;
  if (nf == 0) return true;
  using MatRV = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxVars>;
  MatRV Af(m, nf);
  for (int j = 0; j < nf; ++j) Af.col(j) = fp.A.col(freeIdx[static_cast<std::size_t>(j)]).head(m);
  Eigen::JacobiSVD<MatRV> svd(Af, Eigen::ComputeFullU);
  const auto& sv = svd.singularValues();
  int k = 0;
  for (int j = 0; j < sv.size(); ++j)
    if (sv(j) > 1e-9 * sv(0)) ++k;
  SepProblem P;
  P.m = k;
  P.n = nf;
  P.p = p;
  const auto& U = svd.matrixU();
  P.b.head(k) = U.leftCols(k).transpose() * rhs;
  for (int j = 0; j < nf; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const auto ui = static_cast<std::size_t>(freeIdx[uj]);
    P.A.col(j).head(k) = U.leftCols(k).transpose() * Af.col(j);
    P.c[uj] = 1.0 / std::pow(fp.scale_N[ui], p);
    P.l[uj] = 0.0;
    P.u[uj] = upper[ui];
  }
  std::array<double, kMaxVars> x{};
  const bool ok = solver(P, o, x, iterations);
  for (int j = 0; j < nf; ++j) s.force_N[static_cast<std::size_t>(freeIdx[static_cast<std::size_t>(j)])] = x[static_cast<std::size_t>(j)];
  return ok;
}

void solveFrameWith(const ForceProblem& fp, const ForceOptions& o, SepSolver solver, ForceSolution& s) {
  const double p = o.criterion.exponent;
  SepProblem P;
  std::array<int, kMaxVars> var{};
  makeSep(fp, o, fp.upper_N, p, P, var);
  const bool dual = solver == dualSepSolver;
  DualResult d;
  if (dual) {
    // Fast path: a few dual Newton iterations settle almost every frame (3-6 for p = 2 on the bundled trial);
    // one that needs more is first checked for feasibility.
    d = solveDualContinuation(P, o.torque_tolerance_Nm, P.p == 2.0 ? 12 : 30, s.iterations);
    if (d.converged) {
      scatter(P, var, d.x, s);
      s.status = FrameStatus::Optimal;
      finish(fp, o, p, s);
      return;
    }
  }
  if (!o.reserves.enabled && fp.rows > 0) {
    const BvlsResult bv = boundedLeastSquares(fp, fp.upper_N);
    if (bv.distance > feasibilityTolerance(fp)) {
      solveInfeasible(fp, o, p, bv, solver, s);
      finish(fp, o, p, s);
      return;
    }
  }
  std::array<double, kMaxVars> x{};
  bool ok;
  if (dual) {
    // Feasible but slow: again, with a larger iteration budget per stage. (For p != 2 the multipliers of the
    // fast attempt belong to the scaled problem, so it restarts rather than continues.)
    if (P.p == 2.0) {
      const VecRMax l0 = d.lambda;
      d = solveDual(P, o.torque_tolerance_Nm, std::max(o.max_iterations, 200), &l0);
      s.iterations += d.iterations;
    } else {
      d = solveDualContinuation(P, o.torque_tolerance_Nm, std::max(o.max_iterations, 200), s.iterations);
    }
    x = d.x;
    ok = d.converged;
    if (!ok) {  // the dual stalled (large exponents): finish from its iterate in the primal
      int more = 0;
      const std::array<double, kMaxVars> start = x;
      ok = primalActiveSet(P, o.torque_tolerance_Nm, x, more);
      if (!ok) {  // and if that cycles, from an interior point
        x = start;
        ok = interiorPoint(P, o.torque_tolerance_Nm, x, more);
      }
      s.iterations += more;
    }
  } else {
    int it = 0;
    ok = solver(P, o, x, it);
    s.iterations += it;
  }
  scatter(P, var, x, s);
  s.status = ok ? FrameStatus::Optimal : FrameStatus::IterationLimit;
  finish(fp, o, p, s);
}

}  // namespace detail

void solveForces(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s) {
  s = ForceSolution{};
  const bool minmax = o.criterion.type == CriterionType::MinMax;
  if (o.solver == SolverKind::Ipopt) {
    if (minmax) detail::solveMinMaxWithIpopt(fp, o, s);
    else detail::solveFrameWith(fp, o, detail::ipoptSepSolver, s);
    return;
  }
  if (minmax) solveMinMax(fp, o, s);
  else if (o.criterion.exponent == 1.0) detail::solveFrameWith(fp, o, detail::simplexSepSolver, s);
  else detail::solveFrameWith(fp, o, detail::dualSepSolver, s);
}

// -----------------------------------------------------------------------------------------------------
// Independent KKT check.
// -----------------------------------------------------------------------------------------------------
KktReport checkKkt(const ForceProblem& fp, const Criterion& c, const ForceSolution& s, const ReserveOptions& reserves) {
  KktReport k;
  const int m = fp.rows;
  const double p = c.exponent;
  for (int r = 0; r < m; ++r) {
    double a = s.reserve_torque_Nm[static_cast<std::size_t>(r)];
    for (int i = 0; i < fp.muscles; ++i) a += fp.A(r, i) * s.force_N[static_cast<std::size_t>(i)];
    k.max_torque_residual_Nm = std::max(k.max_torque_residual_Nm, std::abs(a - fp.torque_Nm[static_cast<std::size_t>(r)]));
  }
  // Gradient of the criterion; variables at a bound vs free.
  struct V { Eigen::Matrix<double, kMaxRows, 1> a; double grad; int where; };  // where: -1 lower, 0 free, 1 upper
  std::vector<V> vars;
  double gscale = 0.0;
  for (int i = 0; i < fp.muscles; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double F = s.force_N[ui], u = fp.upper_N[ui];
    k.max_bound_violation_N = std::max({k.max_bound_violation_N, -F, F - u});
    if (!(u > 0.0)) continue;
    V v;
    v.a.setZero();
    v.a.head(m) = fp.A.col(i).head(m);
    v.grad = p * std::pow(std::max(F, 0.0), p - 1.0) / std::pow(fp.scale_N[ui], p);
    const double tolb = 1e-7 * u;
    v.where = F <= tolb ? -1 : (F >= u - tolb ? 1 : 0);
    gscale = std::max(gscale, std::abs(v.grad));
    vars.push_back(v);
  }
  if (reserves.enabled)
    for (int r = 0; r < m; ++r) {
      V v;
      v.a.setZero();
      v.a(r) = 1.0;
      const double tau = s.reserve_torque_Nm[static_cast<std::size_t>(r)];
      v.grad = p * std::pow(std::abs(tau), p - 1.0) * (tau < 0 ? -1.0 : 1.0) / std::pow(reserves.optimal_torque_Nm, p);
      v.where = 0;
      gscale = std::max(gscale, std::abs(v.grad));
      vars.push_back(v);
    }
  if (m == 0 || gscale == 0.0) return k;
  // Multipliers: least squares on the free variables' stationarity.
  Eigen::MatrixXd M(0, m);
  Eigen::VectorXd g(0);
  for (const V& v : vars)
    if (v.where == 0) {
      M.conservativeResize(M.rows() + 1, m);
      g.conservativeResize(g.size() + 1);
      M.row(M.rows() - 1) = v.a.head(m).transpose();
      g(g.size() - 1) = v.grad;
    }
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
  if (M.rows() > 0) lambda = M.completeOrthogonalDecomposition().solve(g);
  double amax = 0.0;
  for (const V& v : vars) amax = std::max(amax, v.a.head(m).norm());
  const double scale = gscale + amax * lambda.norm();
  for (const V& v : vars) {
    const double red = v.grad - v.a.head(m).dot(lambda);  // reduced gradient
    if (v.where == 0) k.stationarity = std::max(k.stationarity, std::abs(red) / scale);
    else if (v.where < 0) k.complementarity = std::max(k.complementarity, std::max(0.0, -red) / scale);
    else k.complementarity = std::max(k.complementarity, std::max(0.0, red) / scale);
  }
  return k;
}

}  // namespace lemmm
