// Muscle-state stage (Section 4.2; DESIGN section 4): curves, the fiber-tendon equilibrium on every frame
// of the bundled trial, fiber velocity by implicit differentiation, and constructed slack, over-stretched
// and optimal cases.
#include "lemmm/muscle_state.hpp"

#include <cmath>

#include "lemmm/geometry.hpp"
#include "lemmm/trial.hpp"
#include "test_support.hpp"

namespace lemmm {
namespace {

TEST(Curves, SplinesReproduceTheirControlPoints) {
  const Model& m = test::bundledModel();
  for (const NaturalCubicSpline* s :
       {&m.curves.active_force_length, &m.curves.passive_force_length, &m.curves.force_velocity, &m.curves.tendon_force_strain})
    for (std::size_t i = 0; i < s->knots().size(); ++i) EXPECT_NEAR(s->value(s->knots()[i]), s->values()[i], 1e-12);
}

TEST(Curves, ForceVelocityIsOneAtRestAndZeroAtMaximumVelocity) {
  const Model& m = test::bundledModel();
  EXPECT_DOUBLE_EQ(evalForceVelocity(m, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(evalForceVelocity(m, 1.0), 0.0);
  // Clamped to the curve's own range: the raw spline overshoots 1.8 beyond the last lengthening knot and
  // dips below zero between the flat knots past V^max.
  EXPECT_GT(m.curves.force_velocity.value(-7.69), 1.8);
  EXPECT_DOUBLE_EQ(evalForceVelocity(m, -7.69), 1.8);
  EXPECT_LT(m.curves.force_velocity.value(1.5), 0.0);
  EXPECT_DOUBLE_EQ(evalForceVelocity(m, 1.5), 0.0);
  for (double v = -10.0; v <= 10.0; v += 0.001) {
    const double f = evalForceVelocity(m, v);
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.8);
  }
}

TEST(Curves, ActiveCurveAtOptimalLengthIsJustBelowOne) {
  const Model& m = test::bundledModel();
  const double f1 = evalActiveForceLength(m, 1.0).value;
  EXPECT_LT(f1, 1.0);
  EXPECT_NEAR(f1, 0.99984527, 1e-8);
  EXPECT_EQ(evalPassiveForceLength(m, 1.0).value, 0.0);
}

// L~MT as a function of the fiber length along the equilibrium; strictly increasing means the equilibrium
// has exactly one root for every L^MT (docs/deviations.md).
TEST(Equilibrium, HasAUniqueRootForEveryMuscle) {
  const Model& m = test::bundledModel();
  for (const Muscle& mu : m.muscles) {
    const auto& p = mu.params;
    const double w = std::sin(p.pennation_angle_rad), ls = p.tendon_slack_length_m / p.optimal_fiber_length_m;
    const double k = m.mt.tendon_stiffness_numerator / ls;
    double prev = -1.0;
    for (int j = 0; j <= 40000; ++j) {
      const double l = w + 1e-9 + (2.5 - w) * j / 40000.0;
      const double h = std::sqrt(l * l - w * w);
      const double f = evalActiveForceLength(m, l).value + evalPassiveForceLength(m, l).value;
      const double lmt = h + ls + f * (h / l) / k;
      ASSERT_GT(lmt, prev) << mu.id << " at L~M = " << l;
      prev = lmt;
    }
  }
}

struct TrialStates {
  std::vector<Data> geometry;
  std::vector<std::vector<MuscleState>> states;
};

TrialStates computeBundledTrial(const Model& m) {
  const PreparedTrial p = prepareTrial(m, test::bundledTrial());
  TrialStates out;
  for (const FrameCoordinates& f : p.frames) {
    out.geometry.emplace_back(m);
    computeGeometry(m, out.geometry.back(), f);
    std::vector<MuscleState> s(m.muscles.size());
    for (std::size_t i = 0; i < m.muscles.size(); ++i)
      detail::computeMusculotendon(m, m.muscles[i].params, out.geometry.back().geometry[i].mt_length_m,
                                   out.geometry.back().geometry[i].mt_shortening_velocity_m_s, s[i]);
    out.states.push_back(std::move(s));
  }
  return out;
}

TEST(Equilibrium, HoldsOnEveryFrameAndMuscleOfTheBundledTrial) {
  const Model& m = test::bundledModel();
  const TrialStates t = computeBundledTrial(m);
  ASSERT_EQ(t.states.size(), 69u);
  int taut = 0, slack = 0;
  for (std::size_t fr = 0; fr < t.states.size(); ++fr)
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      const MuscleState& s = t.states[fr][i];
      const double lmt = t.geometry[fr].geometry[i].mt_length_m;
      const auto& p = m.muscles[i].params;
      SCOPED_TRACE(m.muscles[i].id + " frame " + std::to_string(fr));
      for (double v : {s.fiber_length_m, s.tendon_length_m, s.tendon_strain, s.pennation_angle_rad, s.fiber_shortening_velocity_m_s, s.static_force_N,
                       s.tendon_force_N, s.dynamic_force_N})
        ASSERT_TRUE(std::isfinite(v));
      EXPECT_TRUE(s.converged);
      EXPECT_LE(std::abs(s.equilibrium_residual), kEquilibriumTolerance);
      // Eq. 4.25: L^MT = L^T + L^M cos(alpha), to rounding.
      EXPECT_NEAR(lmt, s.tendon_length_m + s.fiber_length_m * std::cos(s.pennation_angle_rad), 1e-12);
      // Eq. 4.27: constant thickness.
      EXPECT_NEAR(s.fiber_length_m * std::sin(s.pennation_angle_rad), p.optimal_fiber_length_m * std::sin(p.pennation_angle_rad), 1e-12);
      EXPECT_GE(s.dynamic_force_N, 0.0);
      EXPECT_LE(s.dynamic_force_N, 1.8 * s.static_force_N + 1e-12);
      if (s.state == FiberState::Slack) {
        ++slack;
        EXPECT_EQ(s.static_force_N, 0.0);
        EXPECT_EQ(s.tendon_force_N, 0.0);
      } else {
        ++taut;
        // Eq. 4.26, and the linear tendon of Eq. 4.34 giving the same force.
        EXPECT_NEAR(s.tendon_force_N, s.static_force_N * std::cos(s.pennation_angle_rad), 1e-9);
        const double kT = m.mt.tendon_stiffness_numerator * p.max_isometric_force_N / p.tendon_slack_length_m;
        EXPECT_NEAR(s.tendon_force_N, kT * (s.tendon_length_m - p.tendon_slack_length_m), kEquilibriumTolerance * p.max_isometric_force_N * 1.0001);
      }
    }
  EXPECT_GT(taut, 0);
  EXPECT_GT(slack, 0);  // the trial has slack muscles too (both branches are exercised)
}

TEST(FiberVelocity, MatchesTheRateOfFiberLengthAlongTheResampledTrial) {
  const Model& m = test::bundledModel();
  const test::ResampledTrial traj(m);
  Data g(m), gp(m), gm(m);
  const double dt = 1e-5;
  int compared = 0;
  double worstRel = 0.0;
  test::forEachResampledSample(m, traj, 0.0029, dt, [&](double t, const FrameCoordinates& f, const FrameCoordinates& fp, const FrameCoordinates& fm) {
    computeGeometry(m, g, f);
    computeGeometry(m, gp, fp);
    computeGeometry(m, gm, fm);
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      MuscleState s, sp, sm;
      const auto& p = m.muscles[i].params;
      detail::computeMusculotendon(m, p, g.geometry[i].mt_length_m, g.geometry[i].mt_shortening_velocity_m_s, s);
      detail::computeMusculotendon(m, p, gp.geometry[i].mt_length_m, 0.0, sp);
      detail::computeMusculotendon(m, p, gm.geometry[i].mt_length_m, 0.0, sm);
      if (s.state == FiberState::Slack || sp.state != s.state || sm.state != s.state) continue;
      // Skip the kinks of the clamped curves (where a spline leaves zero), across which the derivative jumps.
      auto kink = [&](const MuscleState& a, const MuscleState& b) {
        const double la = a.fiber_length_m / p.optimal_fiber_length_m, lb = b.fiber_length_m / p.optimal_fiber_length_m;
        return (evalActiveForceLength(m, la).value > 0) != (evalActiveForceLength(m, lb).value > 0) ||
               (evalPassiveForceLength(m, la).value > 0) != (evalPassiveForceLength(m, lb).value > 0);
      };
      if (kink(sp, sm)) continue;
      const double fd = -(sp.fiber_length_m - sm.fiber_length_m) / (2 * dt);
      const double err = std::abs(s.fiber_shortening_velocity_m_s - fd);
      EXPECT_LE(err, 1e-4 * std::abs(fd) + 1e-8) << m.muscles[i].id << " t=" << t;
      if (std::abs(fd) > 1e-3) worstRel = std::max(worstRel, err / std::abs(fd));
      ++compared;
    }
  });
  EXPECT_GT(compared, 43 * 200);
  EXPECT_GT(worstRel, 0.0);  // the comparison is not vacuous: the two differ by round-off and truncation
}

TEST(MuscleStateCases, SlackMuscle) {
  const Model& m = test::bundledModel();
  const Muscle& mu = m.muscles[static_cast<std::size_t>(*m.muscleIndex("glut_med3"))];
  const auto& p = mu.params;
  const double lmt = slackMtLength(m, p) - 1e-3;
  MuscleState s;
  detail::computeMusculotendon(m, p, lmt, 0.2, s);
  EXPECT_EQ(s.state, FiberState::Slack);
  EXPECT_EQ(s.static_force_N, 0.0);
  EXPECT_EQ(s.tendon_force_N, 0.0);
  EXPECT_EQ(s.dynamic_force_N, 0.0);
  EXPECT_DOUBLE_EQ(s.tendon_length_m, p.tendon_slack_length_m);
  EXPECT_NEAR(lmt, s.tendon_length_m + s.fiber_length_m * std::cos(s.pennation_angle_rad), 1e-15);
  // Slack rule for the fiber velocity: the tendon keeps its slack length, so V^M = V^MT cos(alpha).
  EXPECT_NEAR(s.fiber_shortening_velocity_m_s, 0.2 * std::cos(s.pennation_angle_rad), 1e-15);
  // Shorter than the tendon itself: the fiber lies at 90 degrees and carries no velocity.
  MuscleState b;
  detail::computeMusculotendon(m, p, p.tendon_slack_length_m - 0.01, 0.2, b);
  EXPECT_EQ(b.state, FiberState::Slack);
  EXPECT_NEAR(b.pennation_angle_rad, M_PI / 2, 1e-15);
  EXPECT_NEAR(b.tendon_length_m, p.tendon_slack_length_m - 0.01, 1e-15);
  EXPECT_EQ(b.fiber_shortening_velocity_m_s, 0.0);
}

TEST(MuscleStateCases, SlackTransitionIsContinuousUnlikeTheThesisRule) {
  // Routine Iterate declares a muscle slack up to L_s^T + 0.4 L_o^M cos(alpha_0); with the constant-thickness
  // pennation of Eq. 4.28 the fiber there is longer than 0.4 L_o^M and pulls. Gluteus medius 3 (19 deg):
  const Model& m = test::bundledModel();
  const auto& p = m.muscles[static_cast<std::size_t>(*m.muscleIndex("glut_med3"))].params;
  const double thesis = p.tendon_slack_length_m + 0.4 * p.optimal_fiber_length_m * std::cos(p.pennation_angle_rad);
  MuscleState atThesis;
  detail::computeMusculotendon(m, p, thesis, 0.0, atThesis);
  EXPECT_EQ(atThesis.state, FiberState::Taut);
  EXPECT_GT(atThesis.tendon_force_N, 0.1 * p.max_isometric_force_N);  // the thesis would report 0 N here
  // Ours: the force rises continuously from zero at the slack length.
  const double ours = slackMtLength(m, p);
  MuscleState below, above;
  detail::computeMusculotendon(m, p, ours - 1e-7, 0.0, below);
  detail::computeMusculotendon(m, p, ours + 1e-7, 0.0, above);
  EXPECT_EQ(below.state, FiberState::Slack);
  EXPECT_EQ(above.state, FiberState::Taut);
  EXPECT_LT(std::abs(above.tendon_force_N - below.tendon_force_N), 1e-3);
}

TEST(MuscleStateCases, OverstretchedMuscleKeepsItsPassiveForce) {
  const Model& m = test::bundledModel();
  const auto& p = m.muscles[static_cast<std::size_t>(*m.muscleIndex("vas_lat"))].params;
  const double lmt = p.tendon_slack_length_m + 1.9 * p.optimal_fiber_length_m * std::cos(p.pennation_angle_rad);
  MuscleState s;
  detail::computeMusculotendon(m, p, lmt, 0.0, s);
  EXPECT_EQ(s.state, FiberState::Overstretched);
  EXPECT_TRUE(s.converged);
  EXPECT_LE(std::abs(s.equilibrium_residual), kEquilibriumTolerance);
  // Beyond L~M = 1.62 the passive curve is flat at 2 F_o^M and the active curve is zero; the tendon stretch
  // takes part of the length, so the fiber sits below 1.9.
  const double l = s.fiber_length_m / p.optimal_fiber_length_m;
  EXPECT_GT(l, 1.62);
  EXPECT_LT(l, 1.9);
  EXPECT_EQ(evalActiveForceLength(m, l).value, 0.0);
  EXPECT_NEAR(s.static_force_N, p.max_isometric_force_N * evalPassiveForceLength(m, l).value, 1e-9);
  EXPECT_GT(s.static_force_N, 1.9 * p.max_isometric_force_N);  // the thesis' Iterate returns 0 N here
}

TEST(MuscleStateCases, OptimalFiberLength) {
  const Model& m = test::bundledModel();
  for (const char* id : {"soleus", "rect_fem", "add_brev"}) {
    const auto& p = m.muscles[static_cast<std::size_t>(*m.muscleIndex(id))].params;
    MuscleState s;
    detail::computeMusculotendon(m, p, optimalMtLength(m, p), 0.0, s);
    EXPECT_EQ(s.state, FiberState::Taut) << id;
    EXPECT_NEAR(s.fiber_length_m, p.optimal_fiber_length_m, 1e-9 * p.optimal_fiber_length_m) << id;
    EXPECT_NEAR(s.static_force_N, p.max_isometric_force_N * evalActiveForceLength(m, 1.0).value, 1e-6) << id;
    EXPECT_LT(s.static_force_N, p.max_isometric_force_N) << id;  // not F_o^M: the spline is 0.99985 at 1
    EXPECT_NEAR(s.pennation_angle_rad, p.pennation_angle_rad, 1e-9) << id;
    EXPECT_NEAR(s.dynamic_force_N, s.static_force_N, 1e-12) << id;  // zero velocity
  }
}

TEST(MuscleStateCases, LimbFollowsTheOptimalLength) {
  // The thesis' limb test (Iterate): ascending limb below the optimal-length L^MT, descending above.
  const Model& m = test::bundledModel();
  for (const Muscle& mu : m.muscles) {
    const double lopt = optimalMtLength(m, mu.params);
    MuscleState a, d;
    detail::computeMusculotendon(m, mu.params, lopt - 0.002, 0.0, a);
    detail::computeMusculotendon(m, mu.params, lopt + 0.002, 0.0, d);
    EXPECT_LT(a.fiber_length_m, mu.params.optimal_fiber_length_m) << mu.id;
    EXPECT_GT(d.fiber_length_m, mu.params.optimal_fiber_length_m) << mu.id;
  }
}

TEST(MuscleStateCases, FastShorteningMuscleHasNoDynamicForceAndAWarning) {
  const Model& m = test::bundledModel();
  const auto& p = m.muscles[static_cast<std::size_t>(*m.muscleIndex("soleus"))].params;
  MuscleState s;
  detail::computeMusculotendon(m, p, optimalMtLength(m, p), 5.0, s);  // V^MT 5 m/s >> V^max = 0.3 m/s
  EXPECT_TRUE(s.velocity_warning);
  EXPECT_EQ(s.dynamic_force_N, 0.0);
  EXPECT_GT(s.static_force_N, 0.0);
}

// The tendon strain warning (StatMusc's 10 %) on constructed cases. The thesis' linear tendon carries
// k~ e L~s = 37.5 e F_o^M at strain e (Eq. 4.34), and the fiber gives little more than 2 F_o^M (the passive
// plateau from L~M = 1.6, plus the active curve's tail to 1.618), so with its stiffness the strain stays
// near 2 / 37.5 = 5.3 % and the warning cannot fire; with a tendon 2.5 times as compliant it reaches 12 %,
// and warns there but not at 5 %.
TEST(MuscleStateCases, TendonStrainWarningFiresAboveTheModelsLimit) {
  const Model& nominal = test::bundledModel();
  const MuscleParameters p = nominal.muscles[static_cast<std::size_t>(*nominal.muscleIndex("soleus"))].params;
  const auto stateAtStrain = [&](const Model& m, double target) {
    double lo = p.tendon_slack_length_m, hi = 2.0 * p.tendon_slack_length_m + 3.0 * p.optimal_fiber_length_m;
    MuscleState s;
    for (int k = 0; k < 200; ++k) {  // the strain grows with L^MT
      const double mid = 0.5 * (lo + hi);
      detail::computeMusculotendon(m, p, mid, 0.0, s);
      (s.tendon_strain < target ? lo : hi) = mid;
    }
    return s;
  };
  const MuscleState stiffest = stateAtStrain(nominal, 1.0);  // as far as the nominal tendon goes
  EXPECT_GT(stiffest.tendon_strain, 2.0 / nominal.mt.tendon_stiffness_numerator);
  EXPECT_LT(stiffest.tendon_strain, 2.2 / nominal.mt.tendon_stiffness_numerator);
  EXPECT_FALSE(stiffest.strain_warning);
  Model compliant = nominal;
  compliant.mt.tendon_stiffness_numerator = 15.0;
  const MuscleState high = stateAtStrain(compliant, 0.12), low = stateAtStrain(compliant, 0.05);
  ASSERT_NEAR(high.tendon_strain, 0.12, 1e-9);
  ASSERT_NEAR(low.tendon_strain, 0.05, 1e-9);
  EXPECT_TRUE(high.strain_warning);
  EXPECT_FALSE(low.strain_warning);
}

}  // namespace
}  // namespace lemmm

namespace lemmm {
namespace {

// A port of the thesis' equilibrium search (routines Iterate, AscendFL, DescendFL, CalcForc of Appendix
// F) on the raw Block Data splines, to measure how our bracketed Newton solution differs from what its
// bisection gives. Returns the normalized fiber length, or NaN where the thesis would not produce one
// (slack, over-stretched and exact-optimum branches are left out: they are not iterations).
double thesisFiberLength(const Model& m, const MuscleParameters& p, double lmt, double& error) {
  const double lo = p.optimal_fiber_length_m, ca = std::cos(p.pennation_angle_rad), sa = std::sin(p.pennation_angle_rad);
  const double ls = p.tendon_slack_length_m;
  if (lmt <= ls + 0.4 * lo * ca || lmt >= ls + 1.6 * lo * ca) return std::nan("");
  const double nlmt = lmt / lo, nls = ls / lo, nkt = 37.5 / nls;
  double ntf2 = 0.0;
  auto calc = [&](double l) {  // CalcForc: Error = Ntf1 - Ntf2
    const double f = m.curves.active_force_length.value(l) + m.curves.passive_force_length.value(l);
    const double c = std::sqrt(1.0 - (sa / l) * (sa / l));
    ntf2 = nkt * (nlmt - l * c - nls);
    return f * c - ntf2;
  };
  const double optimum = lo * ca + ls * (1.0 + 0.027 * ca);
  double norml, incrm, start;
  if (lmt < optimum) {  // AscendFL
    norml = 0.7;
    incrm = 0.15;
    start = 0.7;
  } else {  // DescendFL: which half of the descending limb
    norml = 1.33;
    const double e0 = calc(norml);
    if (ntf2 < 0.0 || e0 > 0.0) {
      norml = 1.165;
      incrm = 0.0825;
    } else {
      norml = 1.465;
      incrm = 0.0675;
    }
    start = norml;
  }
  double err = calc(norml);
  if (std::abs(err) <= 1e-6) {
    error = err;
    return norml;
  }
  // Stage one: halving steps towards a sign change (15 at most).
  std::vector<double> nm(16), er(16);
  int j = 1;
  bool found = false;
  for (; j <= 15; ++j) {
    const double inc = incrm / std::pow(2.0, j - 1);
    const double prevErr = j == 1 ? err : er[static_cast<std::size_t>(j - 1)];
    norml += prevErr < 0.0 ? inc : -inc;
    nm[static_cast<std::size_t>(j)] = norml;
    er[static_cast<std::size_t>(j)] = calc(norml);
    if (std::abs(er[static_cast<std::size_t>(j)]) <= 1e-6) {
      error = er[static_cast<std::size_t>(j)];
      return norml;
    }
    if ((er[static_cast<std::size_t>(j)] > 0.0) != (prevErr > 0.0)) {
      found = true;
      break;
    }
  }
  if (!found) {
    error = calc(norml);
    return norml;
  }  // the thesis returns here, unconverged (goto 190)
  // Stage two: bisection between the last two points (25 halvings), keeping the best of each sign.
  const double a = j == 1 ? start : nm[static_cast<std::size_t>(j - 1)], b = nm[static_cast<std::size_t>(j)];
  norml = 0.5 * (a + b);
  double inc2 = std::abs(0.5 * (a + b) - b) / 2.0;
  double e2 = calc(norml);
  double nn = norml, ne = e2, pn = norml, pe = e2;
  for (int k = 1; k <= 25 && std::abs(e2) > 1e-6; ++k) {
    norml += e2 < 0.0 ? inc2 : -inc2;
    inc2 /= 2.0;
    e2 = calc(norml);
    if (e2 < 0.0) {
      nn = norml;
      ne = e2;
    } else {
      pn = norml;
      pe = e2;
    }
  }
  if (std::abs(e2) > 1e-6) norml = std::abs(ne) >= pe ? pn : nn;
  error = calc(norml);
  return norml;
}

// Both solve the same equation (Eq. 4.30 = Eq. 4.35); they differ by the thesis' tolerance (it stops at
// |error| <= 1e-6 in normalised force, or keeps the best bracket end) and by our clamping of the curves
// where the raw splines ring below zero. So, per muscle-frame, by the mean value theorem on the thesis'
// residual g (raw curves): |l_thesis - l_ours| <= (|g(l_thesis)| + |g(l_ours)|) / g'(l_ours), with a factor
// 2 for the change of g' between the two points; and the normalised forces differ by at most the clamping
// depth plus the largest curve slope times that length difference.
TEST(Equilibrium, DiffersFromTheThesisBisectionOnlyWithinItsTolerance) {
  const Model& m = test::bundledModel();
  const PreparedTrial p = prepareTrial(m, test::bundledTrial());
  // Clamping depth and largest slope of the raw curves over the fiber lengths that occur.
  double depth = 0.0, slopeMax = 0.0;
  for (double l = 0.3; l <= 1.8; l += 1e-4) {
    const SplineValue a = m.curves.active_force_length.eval(l), pa = m.curves.passive_force_length.eval(l);
    depth = std::max({depth, -a.value, -pa.value});
    slopeMax = std::max(slopeMax, std::abs(a.slope + pa.slope));
  }
  Data g(m);
  int compared = 0, unconverged = 0;
  for (const FrameCoordinates& f : p.frames) {
    computeGeometry(m, g, f);
    for (std::size_t i = 0; i < m.muscles.size(); ++i) {
      const auto& par = m.muscles[i].params;
      const double lmt = g.geometry[i].mt_length_m;
      double err = 0.0;
      const double lt = thesisFiberLength(m, par, lmt, err);
      if (std::isnan(lt)) continue;
      MuscleState s;
      detail::computeMusculotendon(m, par, lmt, 0.0, s);
      if (std::abs(err) > 1e-3) {  // the thesis' stage one never brackets the root; it prints a warning and keeps the value
        ++unconverged;
        continue;
      }
      ++compared;
      const double lo = s.fiber_length_m / par.optimal_fiber_length_m;
      const auto rawResidual = [&](double l) {
        const double fl = m.curves.active_force_length.value(l) + m.curves.passive_force_length.value(l);
        const double sa = std::sin(par.pennation_angle_rad), c = std::sqrt(1.0 - (sa / l) * (sa / l));
        const double ls = par.tendon_slack_length_m / par.optimal_fiber_length_m;
        return fl * c - m.mt.tendon_stiffness_numerator / ls * (lmt / par.optimal_fiber_length_m - l * c - ls);
      };
      const double slope = (rawResidual(lo + 1e-6) - rawResidual(lo - 1e-6)) / 2e-6;
      ASSERT_GT(slope, 0.0) << m.muscles[i].id;  // the root is unique (HasAUniqueRootForEveryMuscle)
      const double dlBound = 2.0 * (std::abs(err) + std::abs(rawResidual(lo))) / slope;
      EXPECT_LE(std::abs(lt - lo), dlBound) << m.muscles[i].id;
      const double fThesis = m.curves.active_force_length.value(lt) + m.curves.passive_force_length.value(lt);
      EXPECT_LE(std::abs(fThesis - s.static_force_N / par.max_isometric_force_N), 2.0 * depth + slopeMax * dlBound) << m.muscles[i].id;
    }
  }
  EXPECT_GT(compared, 1000);
  // The thesis' search fails to bracket at two muscle-frames of the trial (per_tert and iliacus near
  // L~M = 1, where its starting step straddles the optimum); ours converges there (residual ~1e-15).
  EXPECT_EQ(unconverged, 2);
}

}  // namespace
}  // namespace lemmm
