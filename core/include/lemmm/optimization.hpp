#pragma once
// Stage 3, static optimization of the individual muscle forces (Section 4.3; DESIGN section 5).
//
//   minimise  sum_i (F_i / d_i)^p          d_i = F^dyn_i ("activation") or F_o^M ("stress")
//   subject to 0 <= F_i <= F^dyn_i,  sum_i r_q,i F_i = T_q  for every coordinate q whose torque is given.
//
// Default solver: a dual Newton method that exploits the structure (separable objective, box bounds, at
// most six equality constraints): each iteration is a 6x6 solve. Ipopt (exact gradient and Hessian) is
// the reference solver. See docs/optimization.md.
#include <Eigen/Core>
#include <array>
#include <string_view>
#include <vector>

#include "lemmm/geometry.hpp"
#include "lemmm/model.hpp"
#include "lemmm/muscle_state.hpp"
#include "lemmm/trial.hpp"

namespace lemmm {

inline constexpr int kMaxRows = kNumTorqueCoords;
inline constexpr int kMaxVars = 64;  // 43 muscles + up to 6 reserves

enum class CriterionType : std::uint8_t { Activation, Stress, MinMax };
struct Criterion {
  CriterionType type = CriterionType::Activation;
  double exponent = 2.0;  // p, 1 <= p <= 10 (ignored by MinMax)
};

enum class SolverKind : std::uint8_t { DualNewton, Ipopt };

struct ReserveOptions {
  bool enabled = false;
  // Each constrained coordinate gets an ideal torque actuator tau_q whose cost (tau_q / optimal_torque)^p
  // joins the objective, as OpenSim's reserve (CoordinateActuator) with optimal_force = optimal_torque.
  double optimal_torque_Nm = 1.0;
};

struct ForceOptions {
  Criterion criterion;
  SolverKind solver = SolverKind::DualNewton;
  ReserveOptions reserves;
  double torque_tolerance_Nm = 1e-9;  // |sum r F - T| at convergence (feasible frames)
  int max_iterations = 100;
};

enum class FrameStatus : std::uint8_t {
  Optimal,         // KKT conditions met, every torque matched
  Infeasible,      // no forces within bounds meet the torques: nearest achievable torque, see DESIGN section 5
  IterationLimit,  // the solver stopped before convergence (forces are its last iterate)
  SolverFailure,   // the solver reported an error (forces are zero)
};
std::string_view toString(FrameStatus s) noexcept;

// One frame's problem, built from the geometry and state stages.
struct ForceProblem {
  int rows = 0;                          // constrained coordinates
  std::array<int, kMaxRows> coord{};     // Coord index of each row
  std::array<double, kMaxRows> torque_Nm{};
  int muscles = 0;
  // Column i: generalized moment arms of muscle i on the constrained coordinates (m).
  Eigen::Matrix<double, kMaxRows, kMaxVars> A = Eigen::Matrix<double, kMaxRows, kMaxVars>::Zero();
  std::array<double, kMaxVars> upper_N{};   // F^dyn_i
  std::array<double, kMaxVars> scale_N{};   // d_i of the criterion (F^dyn or F_o^M)
};

struct ForceSolution {
  FrameStatus status = FrameStatus::Optimal;
  std::array<double, kMaxVars> force_N{};           // muscles
  std::array<double, kMaxRows> reserve_torque_Nm{}; // per row (zero without reserves)
  std::array<double, kMaxRows> residual_Nm{};       // achieved - required, per row
  double objective = 0.0;                            // criterion value (including reserve terms)
  double max_activation = 0.0;                       // max_i F_i / F^dyn_i
  int iterations = 0;
};

// Builds the problem of one frame from the geometry (generalized moment arms) and state (F^dyn) stages;
// rows in coordinate order, one per coordinate with a torque.
void buildForceProblem(const Model& model, const GeometryData& geometry, const std::vector<MuscleState>& states,
                       const std::array<bool, kNumTorqueCoords>& constrained,
                       const std::array<double, kNumTorqueCoords>& torque_Nm, const Criterion& criterion,
                       ForceProblem& out) noexcept;

// Solves one frame with the solver of `options`. Thread-safe for DualNewton; the Ipopt path serializes
// itself (MUMPS keeps global state).
void solveForces(const ForceProblem& problem, const ForceOptions& options, ForceSolution& out);

// Pieces exposed for tests and for the reference solver.
namespace detail {
// Nearest achievable torque: min ||A F - T||^2 over 0 <= F <= u (bounded-variable least squares, Stark &
// Parker). Returns F; `achieved` = A F (unique).
struct BvlsResult {
  std::array<double, kMaxVars> F{};
  std::array<double, kMaxRows> achieved{};
  double distance = 0.0;
  int iterations = 0;
  bool converged = false;
};
BvlsResult boundedLeastSquares(const ForceProblem& p, const std::array<double, kMaxVars>& upper);
}  // namespace detail

// Independent check of the optimality conditions of a solution (used by tests): returns the largest
// violation, in relative units, of primal feasibility (torques, bounds) and stationarity with the best
// multipliers (least squares on the free variables). Criterion must be Activation or Stress with p > 1.
struct KktReport {
  double max_torque_residual_Nm = 0.0;
  double max_bound_violation_N = 0.0;
  double stationarity = 0.0;          // max relative violation of d(objective)/dF_i - r_i . lambda
  double complementarity = 0.0;       // wrong-signed reduced gradient at active bounds (relative)
};
KktReport checkKkt(const ForceProblem& p, const Criterion& c, const ForceSolution& s, const ReserveOptions& reserves);

}  // namespace lemmm
