#pragma once
// Internals shared by the optimization solvers (not part of the public API).
#include <Eigen/Core>

#include "lemmm/optimization.hpp"

namespace lemmm::detail {

using VecRMax = Eigen::Matrix<double, kMaxRows, 1>;

// min sum_i c_i |x_i|^p  s.t.  A x = b (m rows), l <= x <= u.
struct SepProblem {
  int m = 0, n = 0;
  double p = 2.0;
  Eigen::Matrix<double, kMaxRows, kMaxVars> A = Eigen::Matrix<double, kMaxRows, kMaxVars>::Zero();
  VecRMax b = VecRMax::Zero();
  std::array<double, kMaxVars> c{}, l{}, u{};
  // argmin over l <= x <= u of c|x|^p - s x, and its derivative d x / d s (0 at an active bound).
  void minimizer(int i, double s, double& x, double& dxds) const noexcept;
  [[nodiscard]] double cost(int i, double x) const noexcept;
};

struct DualResult {
  std::array<double, kMaxVars> x{};
  VecRMax lambda = VecRMax::Zero();
  int iterations = 0;
  bool converged = false;
  double residual_inf = 0.0;
};

// Dual Newton: maximise the concave dual psi(lambda) = lambda.b + sum_i min_x (c|x|^p - (a_i.lambda) x) by
// Newton steps on its gradient b - A x(lambda) with Armijo backtracking.
DualResult solveDual(const SepProblem& P, double tol, int max_iterations, const VecRMax* lambda0) noexcept;

// The same problem in scaled variables y_j = x_j / s_j, with s_j the upper bound (F^dyn) of a muscle and
// the optimal torque of a reserve (activations of order one, weights c_j s_j^p of order one), rows scaled to
// unit largest coefficient. x = s * y.
SepProblem scaleToActivations(const SepProblem& P, std::array<double, kMaxVars>& s);

// solveDual for any exponent p > 1, by continuation in p from p = 2 (adds the iterations to `total`).
DualResult solveDualContinuation(const SepProblem& P, double tol, int iterations, int& total);

// Primal active-set Newton method from a starting point x (the dual's last iterate); fills x.
bool primalActiveSet(const SepProblem& P, double tol, std::array<double, kMaxVars>& x, int& iterations);

// Interior-point method (then the active-set method from its point); fills x.
bool interiorPoint(const SepProblem& P, double tol, std::array<double, kMaxVars>& x, int& iterations);

// A solver of separable problems: fills x, returns convergence, counts iterations.
using SepSolver = bool (*)(const SepProblem& P, const ForceOptions& o, std::array<double, kMaxVars>& x, int& iterations);
bool dualSepSolver(const SepProblem& P, const ForceOptions& o, std::array<double, kMaxVars>& x, int& iterations);
bool simplexSepSolver(const SepProblem& P, const ForceOptions& o, std::array<double, kMaxVars>& x, int& iterations);
bool ipoptSepSolver(const SepProblem& P, const ForceOptions& o, std::array<double, kMaxVars>& x, int& iterations);

// Builds the separable form of a frame: muscles with F^dyn > 0 (bounds `upper`), weights 1/d_i^p, and the
// reserves when enabled. var[j] is the muscle of variable j, or -1 - row for a reserve.
void makeSep(const ForceProblem& fp, const ForceOptions& o, const std::array<double, kMaxVars>& upper, double p,
             SepProblem& P, std::array<int, kMaxVars>& var);

bool solveOnFace(const ForceProblem& fp, const std::array<double, kMaxVars>& upper, double p,
                 const std::array<double, kMaxRows>& target, const VecRMax& normal, const ForceOptions& o,
                 SepSolver solver, ForceSolution& s, int& iterations);

// The whole frame with a given separable solver: feasible frames directly, infeasible ones through the
// nearest achievable torque and its face.
void solveFrameWith(const ForceProblem& fp, const ForceOptions& o, SepSolver solver, ForceSolution& s);

// Ipopt on the min-max epigraph problem (reference for the min-max criterion).
void solveMinMaxWithIpopt(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s);

}  // namespace lemmm::detail
