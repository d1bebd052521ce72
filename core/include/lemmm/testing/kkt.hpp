#pragma once
// Test support: an independent check of a frame's optimality conditions, for the tests of the force
// solvers (the library's callers never need it). The core's interior-point method exits through the same
// checker (core/src/optimization/separable.cpp), so there is one KKT check, not two.
#include "lemmm/optimization.hpp"

namespace lemmm {

struct KktReport {
  double max_torque_residual_Nm = 0.0;  // max_q |sum_i r_q,i F_i + tau_q - T_q|
  double max_bound_violation_N = 0.0;   // max_i max(-F_i, F_i - F^dyn_i, 0)
  double stationarity = 0.0;            // max relative |d(objective)/dF_i - r_i . lambda| over the free variables
  double complementarity = 0.0;         // max relative wrong-signed reduced gradient at the active bounds
};

// The KKT conditions of a frame's solution for criterion c (Activation or Stress with p > 1), with the best
// multipliers (least squares on the free variables' stationarity), relative to the largest gradient.
KktReport checkKkt(const ForceProblem& p, const Criterion& c, const ForceSolution& s, const ReserveOptions& reserves);

}  // namespace lemmm
