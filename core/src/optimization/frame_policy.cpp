// The frame policy (docs/optimization.md): which solver a frame gets, and how an infeasible frame becomes
// well posed. Feasible frames: the criterion's minimum, by the dual Newton method (p > 1; its primal
// fallbacks when it stalls), the bounded simplex (p = 1), bisection (min-max) or Ipopt. Infeasible frames:
// the nearest achievable torque (bounded least squares), then the criterion's forces on the face of the
// achievable set that holds it.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "lemmm/data.hpp"
#include "separable.hpp"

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

void buildForceProblem(const Model& model, const Data& d, const FrameTorques& torques, const Criterion& criterion, ForceProblem& out) noexcept {
  out.rows = 0;
  for (int q = 0; q < kNumTorqueCoords; ++q)
    if (torques.given[q]) {
      out.coord[out.rows] = q;
      out.torque_Nm[out.rows] = torques.torque_Nm[q];
      ++out.rows;
    }
  out.muscles = static_cast<int>(model.muscles.size());
  out.A.setZero();
  for (int i = 0; i < out.muscles; ++i) {
    for (int r = 0; r < out.rows; ++r) out.A(r, i) = d.geometry[i].moment_arm_m[out.coord[r]];
    out.upper_N[i] = std::max(d.states[i].dynamic_force_N, 0.0);
    out.scale_N[i] = criterion.type == CriterionType::Stress ? model.muscles[i].params.max_isometric_force_N : out.upper_N[i];
  }
}

double feasibilityTolerance(const ForceProblem& fp, const SolverSettings& settings) noexcept {
  double tmax = 0.0;
  for (int r = 0; r < fp.rows; ++r) tmax = std::max(tmax, std::abs(fp.torque_Nm[r]));
  return settings.feasibility_rel * (1.0 + tmax);
}

namespace detail {

void scatter(const SepProblem& P, const std::array<int, kMaxVars>& var, const VarArray& x, ForceSolution& s) {
  s.force_N.fill(0.0);
  s.reserve_torque_Nm.fill(0.0);
  for (Index j = 0; j < P.n; ++j) {
    if (var[j] >= 0)
      s.force_N[var[j]] = x[j];
    else
      s.reserve_torque_Nm[-1 - var[j]] = x[j];
  }
}

void finishSolution(const ForceProblem& fp, const ForceOptions& o, double p, ForceSolution& s) {
  s.max_activation = 0.0;
  s.objective = 0.0;
  for (int i = 0; i < fp.muscles; ++i) {
    const double F = s.force_N[i];
    if (fp.upper_N[i] > 0.0) s.max_activation = std::max(s.max_activation, F / fp.upper_N[i]);
    if (fp.scale_N[i] > 0.0 && F != 0.0) s.objective += std::pow(F / fp.scale_N[i], p);
  }
  for (int r = 0; r < fp.rows; ++r) {
    double achieved = s.reserve_torque_Nm[r];
    for (int i = 0; i < fp.muscles; ++i) achieved += fp.A(r, i) * s.force_N[i];
    s.residual_Nm[r] = achieved - fp.torque_Nm[r];
    if (o.reserves.enabled && s.reserve_torque_Nm[r] != 0.0)
      s.objective += std::pow(std::abs(s.reserve_torque_Nm[r]) / o.reserves.optimal_torque_Nm, p);
  }
  if (o.criterion.type == CriterionType::MinMax) s.objective = s.max_activation;
}

void solveInfeasible(const ForceProblem& fp, const ForceOptions& o, double p, const BvlsResult& bv, SepSolver solver, ForceSolution& s) {
  Vec6 normal = Vec6::Zero();
  for (int r = 0; r < fp.rows; ++r) normal(r) = fp.torque_Nm[r] - bv.achieved[r];
  int it = 0;
  const bool ok = solveOnFace(fp, fp.upper_N, p, bv.achieved, normal, o, solver, s, it);
  s.iterations += it + bv.iterations;
  s.status = ok ? FrameStatus::Infeasible : FrameStatus::IterationLimit;
}

// Muscles whose moment-arm column has a positive component along `normal` are at their upper bound,
// negative at zero, and the rest (the face's generators) are free. The free muscles' constraint is
// projected onto the span of their columns, where `target` is interior, so the reduced problem is regular.
bool solveOnFace(const ForceProblem& fp, const VarArray& upper, double p, const std::array<double, kMaxRows>& target, const Vec6& normal,
                 const ForceOptions& o, SepSolver solver, ForceSolution& s, int& iterations) {
  const Index m = fp.rows;
  const double nn = normal.head(m).norm();
  double amax = 0.0;
  for (int i = 0; i < fp.muscles; ++i) amax = std::max(amax, fp.A.col(i).head(m).norm());
  const double tolg = o.settings.face.classification_rel * nn * amax;
  s.force_N.fill(0.0);
  s.reserve_torque_Nm.fill(0.0);
  std::array<int, kMaxVars> freeIdx{};
  Index nf = 0;
  VecR rhs(m);
  for (Index r = 0; r < m; ++r) rhs(r) = target[r];
  for (int i = 0; i < fp.muscles; ++i) {
    if (!(upper[i] > 0.0)) continue;
    const double g = fp.A.col(i).head(m).dot(normal.head(m));
    if (g > tolg)
      s.force_N[i] = upper[i];
    else if (g < -tolg)
      s.force_N[i] = 0.0;
    else {
      freeIdx[nf++] = i;
      continue;
    }
    rhs -= fp.A.col(i).head(m) * s.force_N[i];
  }
  iterations = 0;
  if (nf == 0) return true;
  using MatRV = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxVars>;
  MatRV Af(m, nf);
  for (Index j = 0; j < nf; ++j) Af.col(j) = fp.A.col(freeIdx[j]).head(m);
  Eigen::JacobiSVD<MatRV> svd(Af, Eigen::ComputeFullU);
  const auto& sv = svd.singularValues();
  Index k = 0;
  for (Index j = 0; j < sv.size(); ++j)
    if (sv(j) > o.settings.face.rank_rel * sv(0)) ++k;
  SepProblem P;
  P.m = k;
  P.n = nf;
  P.p = p;
  const auto& U = svd.matrixU();
  P.b.head(k) = U.leftCols(k).transpose() * rhs;
  for (Index j = 0; j < nf; ++j) {
    const int i = freeIdx[j];
    P.A.col(j).head(k) = U.leftCols(k).transpose() * Af.col(j);
    P.c[j] = 1.0 / std::pow(fp.scale_N[i], p);
    P.l[j] = 0.0;
    P.u[j] = upper[i];
  }
  VarArray x{};
  const bool ok = solver(P, o.settings, x, iterations);
  for (Index j = 0; j < nf; ++j) s.force_N[freeIdx[j]] = x[j];
  return ok;
}

void solveFrameWith(const ForceProblem& fp, const ForceOptions& o, SepSolver solver, ForceSolution& s) {
  const SolverSettings& st = o.settings;
  const double p = o.criterion.exponent;
  SepProblem P;
  std::array<int, kMaxVars> var{};
  makeSeparable(fp, o, fp.upper_N, p, P, var);
  const bool dual = solver == dualSepSolver;
  DualResult d;
  if (dual) {
    // Fast path: a few dual Newton iterations settle almost every frame (3-6 for p = 2 on the bundled trial);
    // one that needs more is first checked for feasibility.
    d = solveDualContinuation(P, st.torque_tolerance_Nm, P.p == 2.0 ? st.dual.fast_iterations_quadratic : st.dual.fast_iterations, st.dual,
                              s.iterations);
    if (d.converged) {
      scatter(P, var, d.x, s);
      s.status = FrameStatus::Optimal;
      finishSolution(fp, o, p, s);
      return;
    }
  }
  if (!o.reserves.enabled && fp.rows > 0) {
    const BvlsResult bv = boundedLeastSquares(fp, fp.upper_N, st.bvls);
    if (bv.distance > feasibilityTolerance(fp, st)) {
      solveInfeasible(fp, o, p, bv, solver, s);
      finishSolution(fp, o, p, s);
      return;
    }
  }
  VarArray x{};
  bool ok;
  if (dual) {
    // Feasible but slow: again, with the full iteration budget per stage. (For p != 2 the multipliers of the
    // fast attempt belong to the scaled problem, so it restarts rather than continues.)
    if (P.p == 2.0) {
      const Vec6 l0 = d.lambda;
      d = solveDual(P, st.torque_tolerance_Nm, st.dual.max_iterations, &l0, st.dual);
      s.iterations += d.iterations;
    } else {
      d = solveDualContinuation(P, st.torque_tolerance_Nm, st.dual.max_iterations, st.dual, s.iterations);
    }
    x = d.x;
    ok = d.converged;
    if (!ok) {  // the dual stalled (large exponents): finish from its iterate in the primal
      int more = 0;
      const VarArray start = x;
      ok = primalActiveSet(P, st.torque_tolerance_Nm, st.active_set, x, more);
      if (!ok) {  // and if that cycles, from an interior point
        x = start;
        ok = interiorPoint(P, st.torque_tolerance_Nm, st, x, more);
      }
      s.iterations += more;
    }
  } else {
    int it = 0;
    ok = solver(P, st, x, it);
    s.iterations += it;
  }
  scatter(P, var, x, s);
  s.status = ok ? FrameStatus::Optimal : FrameStatus::IterationLimit;
  finishSolution(fp, o, p, s);
}

}  // namespace detail

void solveForces(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s) {
  LEMMM_DEMAND(fp.rows <= kMaxRows && fp.muscles <= kMaxMuscles, "a force problem larger than the fixed workspaces");
  s = ForceSolution{};
  const bool minmax = o.criterion.type == CriterionType::MinMax;
  if (o.solver == SolverKind::Ipopt) {
    if (minmax)
      detail::solveMinMaxWithIpopt(fp, o, s);
    else
      detail::solveFrameWith(fp, o, detail::ipoptSepSolver, s);
    return;
  }
  if (minmax)
    detail::solveMinMax(fp, o, s);
  else if (o.criterion.exponent == 1.0)
    detail::solveFrameWith(fp, o, detail::simplexSepSolver, s);
  else
    detail::solveFrameWith(fp, o, detail::dualSepSolver, s);
}

}  // namespace lemmm
