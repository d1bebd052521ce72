#pragma once
// The separable problem that every force solver of the core works on (internal, not part of the API):
//
//   minimise sum_j c_j |x_j|^p  subject to  A x = b (m <= 6 rows),  l <= x <= u.
//
// A frame's ForceProblem becomes one (makeSeparable): its muscles with F^dyn > 0 and, with reserves, one
// free variable per constrained coordinate. Each algorithm lives in its own file of this folder; the frame
// policy (frame_policy.cpp) chooses among them.
#include <Eigen/Core>
#include <array>

#include "lemmm/optimization.hpp"
#include "lemmm/testing/kkt.hpp"

namespace lemmm::detail {

using Index = Eigen::Index;
// Fixed 6-row arithmetic: rows beyond m are zero in A and b and stay zero in every multiplier and residual,
// so every vector is a fixed-size Eigen type and nothing depends on the run-time row count.
using Vec6 = Eigen::Matrix<double, kMaxRows, 1>;
using Mat6 = Eigen::Matrix<double, kMaxRows, kMaxRows>;
using VecR = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;  // m entries
using VarArray = std::array<double, kMaxVars>;
// Guards divisions and powers against exact zeros; not a tolerance.
inline constexpr double kTiny = 1e-300;

struct SepProblem {
  Index m = 0, n = 0;
  double p = 2.0;
  Eigen::Matrix<double, kMaxRows, kMaxVars> A = Eigen::Matrix<double, kMaxRows, kMaxVars>::Zero();
  Vec6 b = Vec6::Zero();
  VarArray c{}, l{}, u{};
  // argmin over l <= x <= u of c|x|^p - s x, and its derivative d x / d s (0 at an active bound).
  void minimizer(Index j, double s, double& x, double& dxds) const noexcept;
  [[nodiscard]] double cost(Index j, double x) const noexcept;
  // d cost / d x = p c |x|^(p-1) sign(x), and the curvature p (p-1) c |x|^(p-2).
  [[nodiscard]] double gradient(Index j, double x) const noexcept;
  [[nodiscard]] double curvature(Index j, double abs_x) const noexcept;
  // max_q |b_q - sum_j A_qj x_j| (plain loops: GCC 12 misreads Eigen's head(m) on fixed vectors).
  [[nodiscard]] double torqueResidual(const VarArray& x) const noexcept;
};

// The separable form of a frame: muscles with F^dyn > 0 (bounds `upper`), weights 1/d_i^p, and the reserves
// when enabled. var[j] is the muscle of variable j, or -1 - row for a reserve.
void makeSeparable(const ForceProblem& fp, const ForceOptions& o, const VarArray& upper, double p, SepProblem& P, std::array<int, kMaxVars>& var);

// The same problem in scaled variables y_j = x_j / s_j, with s_j the upper bound (F^dyn) of a muscle and
// the optimal torque of a reserve (activations of order one, weights c_j s_j^p of order one), rows scaled to
// unit largest coefficient. x = s * y.
SepProblem scaleToActivations(const SepProblem& P, VarArray& s);
// A torque tolerance (N m, on P's rows) carried to the rows of scaleToActivations(P, s).
double scaledTolerance(const SepProblem& P, const VarArray& s, double tol) noexcept;

// The optimality conditions of P at x, checked directly: torque residual, bound violation, stationarity on
// the variables strictly inside their bounds (a value within bound_rel x its range of a bound is at it) with
// least-squares multipliers, and the sign of the reduced gradient at the bounds, both relative to the
// largest gradient. The one KKT checker of the core (the interior point's exit test and the tests').
KktReport kktReport(const SepProblem& P, const VarArray& x, double bound_rel);

// ---------------------------------------------------------------------------------------- the solvers
struct DualResult {
  VarArray x{};
  Vec6 lambda = Vec6::Zero();
  int iterations = 0;
  bool converged = false;
};
// Dual Newton (dual_newton.cpp): maximise the concave dual psi(lambda) = lambda.b + sum_i min_x (c|x|^p -
// (a_i.lambda) x) by Newton steps on its gradient b - A x(lambda) with Armijo backtracking.
DualResult solveDual(const SepProblem& P, double tol, int max_iterations, const Vec6* lambda0, const SolverSettings::DualNewton& s) noexcept;
// solveDual for any exponent p > 1, by continuation in p from p = 2 (adds the iterations to `total`).
DualResult solveDualContinuation(const SepProblem& P, double tol, int iterations, const SolverSettings::DualNewton& s, int& total);

// Primal active-set Newton method from a starting point x (the dual's last iterate); fills x.
bool primalActiveSet(const SepProblem& P, double tol, const SolverSettings::ActiveSet& s, VarArray& x, int& iterations);
// Interior-point method, then the active-set method from its point; fills x.
bool interiorPoint(const SepProblem& P, double tol, const SolverSettings& s, VarArray& x, int& iterations);

// Nearest achievable torque: min ||A F - T||^2 over 0 <= F <= upper (bounded-variable least squares, Stark &
// Parker). `achieved` = A F is unique.
struct BvlsResult {
  VarArray F{};
  std::array<double, kMaxRows> achieved{};
  double distance = 0.0;  // ||A F - T|| (N m)
  int iterations = 0;
};
BvlsResult boundedLeastSquares(const ForceProblem& p, const VarArray& upper, const SolverSettings::BoundedLeastSquares& s);

// A solver of whole separable problems: fills x, returns convergence, counts iterations.
using SepSolver = bool (*)(const SepProblem& P, const SolverSettings& s, VarArray& x, int& iterations);
bool dualSepSolver(const SepProblem& P, const SolverSettings& s, VarArray& x, int& iterations);     // dual_newton.cpp
bool simplexSepSolver(const SepProblem& P, const SolverSettings& s, VarArray& x, int& iterations);  // bounded_simplex.cpp
bool ipoptSepSolver(const SepProblem& P, const SolverSettings& s, VarArray& x, int& iterations);    // ipopt_solver.cpp

// ------------------------------------------------------------------------ the frame policy's pieces
// Forces that achieve `target` (a point on the boundary of the achievable set) and minimise the criterion
// there; `normal` is an outward normal of the supporting hyperplane at `target` (frame_policy.cpp).
bool solveOnFace(const ForceProblem& fp, const VarArray& upper, double p, const std::array<double, kMaxRows>& target, const Vec6& normal,
                 const ForceOptions& o, SepSolver solver, ForceSolution& s, int& iterations);
// Infeasible frame: the nearest achievable torque T* (bv), then the criterion's forces on its face.
void solveInfeasible(const ForceProblem& fp, const ForceOptions& o, double p, const BvlsResult& bv, SepSolver solver, ForceSolution& s);
// The whole frame with a given separable solver: feasible frames directly, infeasible ones through the
// nearest achievable torque and its face.
void solveFrameWith(const ForceProblem& fp, const ForceOptions& o, SepSolver solver, ForceSolution& s);
// Scatters the variables of P back into muscle forces and reserve torques.
void scatter(const SepProblem& P, const std::array<int, kMaxVars>& var, const VarArray& x, ForceSolution& s);
// Objective, largest activation and residuals of the forces in s, for the criterion's exponent p.
void finishSolution(const ForceProblem& fp, const ForceOptions& o, double p, ForceSolution& s);

// Min-max activation (min_max.cpp), and Ipopt on its epigraph form (ipopt_solver.cpp, the reference).
void solveMinMax(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s);
void solveMinMaxWithIpopt(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s);

}  // namespace lemmm::detail
