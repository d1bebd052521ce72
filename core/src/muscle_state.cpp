#include "lemmm/muscle_state.hpp"

#include <algorithm>
#include <cmath>

#include "lemmm/data.hpp"

namespace lemmm {

std::string_view toString(FiberState s) noexcept {
  switch (s) {
    case FiberState::Slack: return "slack";
    case FiberState::Taut: return "taut";
    case FiberState::Overstretched: return "overstretched";
  }
  return "taut";
}

// The natural splines through the Block Data ring slightly below zero between knots where the data are
// flat (down to -1.2e-4 for the active curve), and the force-velocity spline overshoots 1.8 beyond its last
// lengthening knot. A fiber cannot push, and 1.8 is the eccentric limit the curve encodes: clamp.
CurveEval evalActiveForceLength(const Model& m, double l) noexcept {
  const SplineValue s = m.curves.active_force_length.eval(l);
  return s.value > 0.0 ? CurveEval{s.value, s.slope} : CurveEval{0.0, 0.0};
}

CurveEval evalPassiveForceLength(const Model& m, double l) noexcept {
  const SplineValue s = m.curves.passive_force_length.eval(l);
  return s.value > 0.0 ? CurveEval{s.value, s.slope} : CurveEval{0.0, 0.0};
}

double evalForceVelocity(const Model& m, double v) noexcept { return std::clamp(m.curves.force_velocity.value(v), 0.0, m.curves.force_velocity_max); }

namespace {

struct Normalized {
  double w;    // sin(alpha_0): fiber "thickness" L~M sin(alpha) (Eq. 4.27)
  double k;    // normalized tendon stiffness, Eq. 4.34
  double lmt;  // L~MT
  double ls;   // L~s
};

Normalized normalize(const Model& m, const MuscleParameters& p, double mt_length_m) noexcept {
  const double lo = p.optimal_fiber_length_m;
  const double ls = p.tendon_slack_length_m / lo;
  return {std::sin(p.pennation_angle_rad), m.mt.tendon_stiffness_numerator / ls, mt_length_m / lo, ls};
}

struct Eval {
  double g;      // residual
  double dg;     // d g / d l
  double force;  // F~M (active + passive)
  double h;      // l cos(alpha)
};

Eval evalEquilibrium(const Model& m, const Normalized& n, double l) noexcept {
  const double h = std::sqrt(std::max(l * l - n.w * n.w, 0.0));  // L~M cos(alpha), Eq. 4.28
  const CurveEval a = evalActiveForceLength(m, l), pa = evalPassiveForceLength(m, l);
  const double f = a.value + pa.value, df = a.slope + pa.slope;
  const double cosa = h / l;
  Eval e{};
  e.force = f;
  e.h = h;
  e.g = f * cosa - n.k * (n.lmt - h - n.ls);  // Eq. 4.30 minus Eq. 4.35
  // d/dl [f h / l] = f' h / l + f w^2 / (h l^2);  d/dl [k h] = k l / h.
  e.dg = h > 0.0 ? df * cosa + f * n.w * n.w / (h * l * l) + n.k * l / h : HUGE_VAL;
  return e;
}

}  // namespace

double optimalMtLength(const Model& m, const MuscleParameters& p) noexcept {
  const Normalized n = normalize(m, p, 0.0);
  const double h1 = std::sqrt(1.0 - n.w * n.w);  // cos(alpha_0)
  const double f1 = evalActiveForceLength(m, 1.0).value + evalPassiveForceLength(m, 1.0).value;
  return p.optimal_fiber_length_m * (h1 + n.ls + f1 * h1 / n.k);
}

double slackMtLength(const Model& m, const MuscleParameters& p) noexcept {
  const double w = std::sin(p.pennation_angle_rad);
  const double l = m.mt.slack_fiber_length_norm;
  const double h = l > w ? std::sqrt(l * l - w * w) : 0.0;  // projection of a 0.4 L_o fiber (Eq. 4.28)
  return p.tendon_slack_length_m + p.optimal_fiber_length_m * h;
}

namespace detail {

void computeMusculotendon(const Model& m, const MuscleParameters& p, double lmt_m, double vmt_m_s, MuscleState& out) noexcept {
  out = MuscleState{};
  const double lo = p.optimal_fiber_length_m;
  const Normalized n = normalize(m, p, lmt_m);
  const double cos0 = std::cos(p.pennation_angle_rad);
  const double vmax = m.mt.max_shortening_velocity_per_s * lo;  // Eq. 3.5

  if (lmt_m <= slackMtLength(m, p)) {
    // Slack (routine Iterate's first branch, with the pennation of Eq. 4.28; docs/deviations.md): no force,
    // the tendon at its slack length, the fiber spans the rest. Shorter than the tendon's slack length,
    // the fiber lies fully pennated (alpha = 90 deg) and the tendon takes the whole length.
    out.state = FiberState::Slack;
    const double h = std::max(n.lmt - n.ls, 0.0);
    const double l = std::sqrt(h * h + n.w * n.w);
    out.fiber_length_m = l * lo;
    out.tendon_length_m = lmt_m - h * lo;
    out.pennation_angle_rad = l > 0.0 ? std::atan2(n.w, h) : 0.0;
    // Slack rule for velocity: the tendon keeps its length, the fiber takes the whole length change along
    // its line of action: V^M = V^MT cos(alpha) (d(L^M cos alpha) = dL^MT).
    out.fiber_shortening_velocity_m_s = l > 0.0 ? vmt_m_s * (h / l) : 0.0;
  } else {
    out.state = lmt_m >= p.tendon_slack_length_m + m.mt.overstretch_fiber_length_norm * lo * cos0 ? FiberState::Overstretched : FiberState::Taut;
    // Bracket: at l = sin(alpha_0) the fiber is fully pennated and the tendon over-stretched (g < 0); at the
    // length that leaves the tendon exactly slack, g = F~M cos(alpha) >= 0. L~MT(l) is strictly increasing for
    // every LEMMM muscle (tests/unit/muscle_state_test.cpp), so the root is unique; the thesis' limb test
    // (routine Iterate: ascending below the optimal length, descending above) only halves the bracket.
    double lo_l = n.w, hi_l = std::sqrt((n.lmt - n.ls) * (n.lmt - n.ls) + n.w * n.w);
    double g_lo = -n.k * (n.lmt - n.ls);  // g at l = sin(alpha_0), where cos(alpha) = 0
    Eval e = evalEquilibrium(m, n, hi_l);
    double g_hi = e.g, x = hi_l;
    int it = 1;
    bool done = e.g == 0.0;
    if (!done && lo_l < 1.0 && 1.0 < hi_l) {
      const Eval e1 = evalEquilibrium(m, n, 1.0);
      ++it;
      if (e1.g > 0.0) {
        hi_l = 1.0;
        g_hi = e1.g;
      }  // ascending limb (L^MT below optimalMtLength)
      else if (e1.g < 0.0) {
        lo_l = 1.0;
        g_lo = e1.g;
      }  // descending limb
      else {
        x = 1.0;
        e = e1;
        done = true;
      }  // exactly at optimal fiber length
    }
    if (!done) {
      // Safeguarded Newton from the regula-falsi point: a Newton step when it stays inside the bracket,
      // bisection otherwise or when two steps failed to halve the residual. The bracket always holds the root.
      x = hi_l - g_hi * (hi_l - lo_l) / (g_hi - g_lo);
      e = evalEquilibrium(m, n, x);
      ++it;
      int slow = 0;
      while (std::abs(e.g) > kEquilibriumNewtonTolerance && it < kEquilibriumMaxIterations) {
        if (e.g > 0.0)
          hi_l = x;
        else
          lo_l = x;
        if (hi_l - lo_l <= kEquilibriumBracketRelative * hi_l) break;
        double next = x - e.g / e.dg;
        if (slow >= 2 || !(next > lo_l && next < hi_l)) {
          next = 0.5 * (lo_l + hi_l);
          slow = 0;
        }
        const double prev = std::abs(e.g);
        x = next;
        e = evalEquilibrium(m, n, x);
        ++it;
        slow = std::abs(e.g) > kEquilibriumSlowRatio * prev ? slow + 1 : 0;
      }
    }
    out.iterations = it;
    out.equilibrium_residual = e.g;
    out.converged = std::abs(e.g) <= kEquilibriumTolerance;
    const double l = x;
    out.fiber_length_m = l * lo;
    out.tendon_length_m = lmt_m - e.h * lo;  // Eq. 4.25, exact by construction
    out.pennation_angle_rad = std::asin(std::min(n.w / l, 1.0));
    const double fM = e.force;
    out.static_force_N = fM * p.max_isometric_force_N;
    out.tendon_force_N = out.static_force_N * (e.h / l);
    // Implicit function theorem on g(l, L~MT) = 0: dl/dL~MT = k / g_l, and V^M = (dl/dL~MT) V^MT.
    out.fiber_shortening_velocity_m_s = std::isfinite(e.dg) && e.dg > 0.0 ? vmt_m_s * n.k / e.dg : 0.0;
  }
  out.tendon_strain = (out.tendon_length_m - p.tendon_slack_length_m) / p.tendon_slack_length_m;
  out.strain_warning = out.tendon_strain >= m.mt.tendon_strain_warning;
  if (out.fiber_shortening_velocity_m_s >= vmax) {
    out.velocity_warning = true;
    out.dynamic_force_N = 0.0;  // routine DynaMusc
  } else {
    out.dynamic_force_N = evalForceVelocity(m, out.fiber_shortening_velocity_m_s / vmax) * out.static_force_N;
  }
}

}  // namespace detail

void computeMuscleStates(const Model& model, Data& d) {
  LEMMM_DEMAND(d.muscleCount() == model.muscles.size(), "the Data was built for a model with another number of muscles");
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const MuscleGeometry& g = d.geometry[i];
    detail::computeMusculotendon(model, model.muscles[i].params, g.mt_length_m, g.mt_shortening_velocity_m_s, d.states[i]);
  }
}

}  // namespace lemmm
