#pragma once
// Stage 2, the musculotendon actuator at full activation (Section 4.2; DESIGN section 4): fiber-tendon
// equilibrium (Eqs. 4.27-4.35), fiber velocity by implicit differentiation, static and dynamic force.
#include "lemmm/model.hpp"

namespace lemmm {

struct Data;

enum class FiberState : std::uint8_t { Slack, Taut, Overstretched };
std::string_view toString(FiberState s) noexcept;

// Curve values at full activation, clamped to the physical range (docs/deviations.md, "curve overshoot").
struct CurveEval {
  double value;
  double slope;
};
CurveEval evalActiveForceLength(const Model& m, double fiber_length_norm) noexcept;
CurveEval evalPassiveForceLength(const Model& m, double fiber_length_norm) noexcept;
double evalForceVelocity(const Model& m, double shortening_velocity_norm) noexcept;

struct MuscleState {
  double fiber_length_m = 0.0;                 // L^M
  double tendon_length_m = 0.0;                // L^T
  double tendon_strain = 0.0;                  // (L^T - L_s^T) / L_s^T, Eq. 3.6
  double pennation_angle_rad = 0.0;            // alpha, Eq. 4.27
  double fiber_shortening_velocity_m_s = 0.0;  // V^M, shortening > 0
  double static_force_N = 0.0;                 // F^M = F_o^M (F~active + F~passive), Eq. 4.36
  double tendon_force_N = 0.0;                 // F^T = F^M cos(alpha), Eq. 4.26
  double dynamic_force_N = 0.0;                // F^dyn, Eq. 4.37
  FiberState state = FiberState::Taut;
  bool converged = true;              // equilibrium residual <= kEquilibriumTolerance
  double equilibrium_residual = 0.0;  // normalized force error of Eqs. 4.30 vs 4.35 at the root
  int iterations = 0;
  bool strain_warning = false;    // tendon strain >= model.mt.tendon_strain_warning
  bool velocity_warning = false;  // V^M >= V^max (F^dyn set to 0)
};

inline constexpr double kEquilibriumTolerance = 1e-9;  // normalized force (units of F_o^M)
// The equilibrium solver's safeguarded Newton (muscle_state.cpp): it iterates until the residual is below
// kEquilibriumNewtonTolerance (far below kEquilibriumTolerance, so that converged states agree to it), at
// most kEquilibriumMaxIterations evaluations, and stops when the bracket is a few ulps wide
// (kEquilibriumBracketRelative of the fiber length); a Newton step that fails twice to cut the residual by
// kEquilibriumSlowRatio gives way to bisection.
inline constexpr double kEquilibriumNewtonTolerance = 1e-13;
inline constexpr int kEquilibriumMaxIterations = 200;
inline constexpr double kEquilibriumBracketRelative = 4e-16;
inline constexpr double kEquilibriumSlowRatio = 0.5;

// Stage 2 of a frame: the state of every muscle (data.states) from its geometry (data.geometry, filled by
// computeGeometry). No allocation.
void computeMuscleStates(const Model& model, Data& data);

namespace detail {
// The single-muscle kernel behind computeMuscleStates, exposed for constructed cases in tests: the state of
// a musculotendon of parameters p at length L^MT (m) shortening at V^MT (m/s).
void computeMusculotendon(const Model& m, const MuscleParameters& p, double mt_length_m, double mt_shortening_velocity_m_s,
                          MuscleState& out) noexcept;
}  // namespace detail

// Musculotendon length at which the fiber sits at L~M = 1 in equilibrium (the thesis' limb boundary).
double optimalMtLength(const Model& m, const MuscleParameters& p) noexcept;
// Largest musculotendon length that is slack (zero tendon force): the fiber at the slack length of the
// model (0.4 L_o^M) with the tendon at its slack length.
double slackMtLength(const Model& m, const MuscleParameters& p) noexcept;

}  // namespace lemmm
