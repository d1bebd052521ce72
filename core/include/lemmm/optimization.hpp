#pragma once
// Stage 3, static optimization of the individual muscle forces (Section 4.3; DESIGN section 5).
//
//   minimise  sum_i (F_i / d_i)^p          d_i = F^dyn_i ("activation") or F_o^M ("stress")
//   subject to 0 <= F_i <= F^dyn_i,  sum_i r_q,i F_i = T_q  for every coordinate q whose torque is given.
//
// Default solver: a dual Newton method that exploits the structure (separable objective, box bounds, at
// most six equality constraints): each iteration is a 6x6 solve. Ipopt (exact gradient and Hessian) is
// the reference solver. docs/optimization.md describes every solver and the frame policy among them.
#include <Eigen/Core>
#include <array>
#include <string_view>

#include "lemmm/model.hpp"
#include "lemmm/trial.hpp"

namespace lemmm {

struct Data;

inline constexpr int kMaxRows = kNumTorqueCoords;
// Variables of one frame's problem: every muscle, and a reserve actuator per constrained coordinate.
inline constexpr int kMaxVars = kMaxMuscles + kMaxRows;
static_assert(kMaxVars >= kMaxMuscles + kNumTorqueCoords, "every muscle and every reserve needs a variable");
static_assert(kMaxRows == kNumTorqueCoords, "one equality row per constrained coordinate");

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

// Every tolerance and iteration cap of the force solvers, in one place. The defaults are the values the
// validation (tests/unit/optimization_test.cpp and the per-solver tests) and the benchmarks were measured
// with; docs/optimization.md explains each method.
struct SolverSettings {
  // A feasible frame converges when every torque is met to this (N m).
  double torque_tolerance_Nm = 1e-9;
  // A frame is infeasible when the nearest achievable torque is farther from the required one than
  // feasibility_rel * (1 + max_q |T_q|) N m (the same test for every solver, Ipopt's route included).
  double feasibility_rel = 1e-9;

  struct DualNewton {
    int fast_iterations_quadratic = 12;     // first attempt at p = 2 (3-6 iterations settle almost every frame)
    int fast_iterations = 30;               // first attempt per continuation stage, p != 2
    int max_iterations = 200;               // second attempt (and fallbacks' dual solves), per stage
    int line_search_halvings = 60;          // backtracking steps before the ascent is declared impossible
    double armijo = 1e-4;                   // sufficient increase of the dual function
    double flat_dual_rel = 1e-13;           // dual increase below this (relative) is rounding: the residual decides
    double diagonal_floor_rel = 1e-300;     // a Newton-matrix row below this x its largest diagonal has no free variable...
    double empty_row_diagonal_rel = 1e-12;  // ...and gets this x the largest diagonal, keeping it positive definite
    double regularization = 1e-14;          // added to the Jacobi-scaled Newton matrix's diagonal
    double stall_factor = 100.0;            // stalled at machine precision: converged within stall_factor x tolerance
    double stall_improvement = 0.9;         // a step improves when the residual drops below 0.9 x the best so far
    int stall_steps = 5;                    // steps without improvement that make a stall
    double continuation_step = 0.5;         // largest exponent step of the continuation from p = 2
    double continuation_tolerance = 1e-6;   // tolerance floor of the intermediate continuation stages (scaled rows)
  } dual;

  struct BoundedLeastSquares {
    double exact_rel = 1e-14;     // |A F - T| below this x max(1, |T|): T achieved exactly
    double kkt_cosine = 1e-12;    // smallest cosine between residual and column that frees a variable
    double bound_rel = 1e-14;     // a free variable this close (x max(1, u)) to a bound is at it
    int iterations_per_var = 10;  // outer iterations: iterations_per_var x (n + m) + iterations_extra
    int iterations_extra = 20;
  } bvls;

  struct ActiveSet {
    int max_iterations = 200;
    double bound_snap = 1e-12;            // a starting value this close to a bound (activations) is at it
    double curvature_floor_rel = 1e-6;    // smallest curvature, relative to the largest free one (p > 2)
    double schur_regularization = 1e-14;  // relative, on the 6x6 Schur complement's diagonal
    double step_tolerance = 1e-9;         // a Newton step below this (activations) is stationary...
    double torque_factor = 100.0;         // ...once the torques are met to torque_factor x tolerance (as the dual's stall)
    double release_rel = 1e-10;           // wrong-signed multiplier (relative to the gradients) that releases a bound
  } active_set;

  struct InteriorPoint {
    double initial_barrier = 0.1;
    double barrier_reduction = 0.1;  // mu is multiplied by this once each barrier problem is solved
    double final_barrier = 1e-14;
    int outer_iterations = 40;          // barrier problems
    int inner_iterations = 50;          // Newton steps per barrier problem
    double boundary_fraction = 0.995;   // fraction-to-the-boundary rule
    double step_tolerance = 1e-10;      // a barrier problem is solved when a full step is below this...
    double residual_tolerance = 1e-12;  // ...and the torques (scaled rows) are met to this
    double snap = 1e-9;                 // values this close to a bound (activations) are put on it
    double kkt_bound_rel = 1e-7;        // the optimality check: a value within this x the range of a bound is at it...
    double kkt_rel = 1e-7;              // ...and stationarity and complementarity hold to this (relative)
  } interior_point;

  struct Face {
    double classification_rel = 1e-7;  // column component along the normal (x |normal| max|a|) that fixes a muscle
    double rank_rel = 1e-9;            // singular values below this x the largest are dropped
  } face;

  struct MinMax {
    int bisections = 60;
    double bisection_rel = 1e-12;     // bisection on t stops when the bracket is this narrow (relative)
    double probe_shrink = 1e-6;       // the supporting hyperplane is probed at t* (1 - probe_shrink)
    double residual_check_Nm = 1e-6;  // the face's forces must meet the torques to this, else the fallback...
    double cap_opening = 1e-6;        // ...solves the regular problem with the caps opened by this (relative)
  } minmax;

  struct Simplex {
    double cost_rel = 1e-11;  // reduced costs below this x max|c| max(1, max|a|) are zero
    double pivot = 1e-11;     // smallest pivot
    int max_pivots = 20000;
    double phase_one_rel = 1e-9;  // artificial variables left above this x (1 + max|b|): infeasible
  } simplex;

  struct Ipopt {
    double tol = 1e-12;
    double constr_viol_tol = 1e-12;
    double acceptable_tol = 1e-10;
    // Activations of small muscles are ~1e-5: a larger objective scale keeps the barrier term mu/x from
    // biasing them (the agreement target is 1e-6 N).
    double obj_scaling_factor = 1e4;
    int max_iter = 3000;
    double hessian_floor = 1e-12;  // |x| below this is taken as this in the Hessian of |x|^p (p < 2)
  } ipopt;
};

struct ForceOptions {
  Criterion criterion;
  SolverKind solver = SolverKind::DualNewton;
  ReserveOptions reserves;
  SolverSettings settings;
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
  int rows = 0;                       // constrained coordinates
  std::array<int, kMaxRows> coord{};  // Coord index of each row
  std::array<double, kMaxRows> torque_Nm{};
  int muscles = 0;
  // Column i: generalized moment arms of muscle i on the constrained coordinates (m).
  Eigen::Matrix<double, kMaxRows, kMaxVars> A = Eigen::Matrix<double, kMaxRows, kMaxVars>::Zero();
  std::array<double, kMaxVars> upper_N{};  // F^dyn_i
  std::array<double, kMaxVars> scale_N{};  // d_i of the criterion (F^dyn or F_o^M)
};

struct ForceSolution {
  FrameStatus status = FrameStatus::Optimal;
  std::array<double, kMaxVars> force_N{};            // muscles
  std::array<double, kMaxRows> reserve_torque_Nm{};  // per row (zero without reserves)
  std::array<double, kMaxRows> residual_Nm{};        // achieved - required, per row
  double objective = 0.0;                            // criterion value (including reserve terms)
  double max_activation = 0.0;                       // max_i F_i / F^dyn_i
  int iterations = 0;
};

// Builds the problem of one frame from the geometry (generalized moment arms) and state (F^dyn) stages of
// `data`; rows in coordinate order, one per coordinate with a torque.
void buildForceProblem(const Model& model, const Data& data, const FrameTorques& torques, const Criterion& criterion, ForceProblem& out) noexcept;

// Solves one frame with the solver of `options` (the frame policy: docs/optimization.md). Thread-safe for
// DualNewton; the Ipopt path serializes itself (MUMPS keeps global state).
void solveForces(const ForceProblem& problem, const ForceOptions& options, ForceSolution& out);

// The frame's infeasibility threshold (N m): SolverSettings::feasibility_rel x (1 + max_q |T_q|).
double feasibilityTolerance(const ForceProblem& problem, const SolverSettings& settings) noexcept;

}  // namespace lemmm
