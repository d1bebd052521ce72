// Static optimization (Section 4.3; DESIGN section 5) on every frame of the bundled trial: the default
// dual Newton solver against Ipopt and against the KKT conditions checked independently, infeasible
// frames, reserves, and the other criteria.
#include "lemmm/optimization.hpp"

#include <cmath>

#include "lemmm/pipeline.hpp"
#include "lemmm/testing/kkt.hpp"
#include "test_support.hpp"

namespace lemmm {
namespace {

constexpr double kCycle_s = 69.0 / 69.9;
double gaitPercent(double t) { return std::fmod(t - 0.386 + kCycle_s, kCycle_s) / kCycle_s * 100.0; }

struct TrialRun {
  Trial trial;
  PreparedTrial prepared;
  std::vector<Data> frames;
};

TrialRun runTrial(const ForceOptions& o, const Trial* override = nullptr) {
  const Model& m = test::bundledModel();
  TrialRun r;
  r.trial = override ? *override : test::bundledTrial();
  r.prepared = prepareTrial(m, r.trial);
  for (std::size_t i = 0; i < r.prepared.frames.size(); ++i) {
    r.frames.emplace_back(m);
    computeFrame(m, r.frames.back(), r.prepared.frames[i], Stage::Forces, frameTorques(r.trial, i), o);
  }
  return r;
}

const TrialRun& defaultRun() {
  static const TrialRun r = runTrial(ForceOptions{});
  return r;
}

bool forcesAgree(const ForceSolution& a, const ForceSolution& b, int n, std::string& why) {
  for (int i = 0; i < n; ++i) {
    const double fa = a.force_N[static_cast<std::size_t>(i)], fb = b.force_N[static_cast<std::size_t>(i)];
    if (std::abs(fa - fb) > std::max(1e-6, 1e-6 * std::abs(fb))) {
      why = "muscle " + std::to_string(i) + ": " + std::to_string(fa) + " vs " + std::to_string(fb);
      return false;
    }
  }
  return true;
}

TEST(StaticOptimization, FeasibleFramesAreOptimalWithTorquesMet) {
  const TrialRun& r = defaultRun();
  int optimal = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const ForceSolution& s = r.frames[i].forces;
    ASSERT_EQ(r.frames[i].problem.rows, 6);  // all six torques of the trial constrain
    if (s.status == FrameStatus::Infeasible) continue;
    EXPECT_EQ(s.status, FrameStatus::Optimal) << "frame " << i;
    for (int q = 0; q < 6; ++q) EXPECT_LE(std::abs(s.residual_Nm[static_cast<std::size_t>(q)]), 1e-6) << "frame " << i;
    ++optimal;
  }
  EXPECT_EQ(optimal, 64);
}

TEST(StaticOptimization, InfeasibleFramesArePushOffFramesNearHalfTheCycle) {
  const TrialRun& r = defaultRun();
  std::vector<std::size_t> infeasible;
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    if (r.frames[i].forces.status == FrameStatus::Infeasible) infeasible.push_back(i);
  // Rows 61-65 of Appendix H (indices 60-64), 47.8-53.6 % of the gait cycle: the plantarflexors and
  // evertors, shortening fast, cannot reach Winter's peak plantarflexor moment (-89.8 N m) even fully active.
  EXPECT_EQ(infeasible, (std::vector<std::size_t>{60, 61, 62, 63, 64}));
  for (std::size_t i : infeasible) {
    const double pct = gaitPercent(r.trial.time_s[i]);
    EXPECT_GT(pct, 47.0);
    EXPECT_LT(pct, 54.0);
    // The shortfall is in plantarflexion: achieved ankle torque above (less negative than) the required one.
    EXPECT_GT(r.frames[i].forces.residual_Nm[4], 0.1) << "frame " << i;
  }
}

TEST(StaticOptimization, InfeasibleFramesGiveTheUniqueNearestTorqueAndItsForces) {
  const TrialRun& r = defaultRun();
  for (std::size_t fr = 0; fr < r.frames.size(); ++fr) {
    const ForceSolution& s = r.frames[fr].forces;
    if (s.status != FrameStatus::Infeasible) continue;
    const ForceProblem& p = r.frames[fr].problem;
    SCOPED_TRACE("frame " + std::to_string(fr));
    Eigen::Matrix<double, 6, 1> y, T;
    for (int q = 0; q < 6; ++q) {
      y(q) = s.residual_Nm[static_cast<std::size_t>(q)];
      T(q) = p.torque_Nm[static_cast<std::size_t>(q)];
    }
    // (a) The achieved torque T* = T + y minimises |A F - T| over the box: KKT of the bounded least
    // squares, checked independently: with g_i = a_i . y, g_i > 0 only at F_i = 0, g_i < 0 only at F_i = F^dyn.
    const double gtol = 1e-9 * y.norm() * p.A.topRows(6).colwise().norm().maxCoeff();
    for (int i = 0; i < p.muscles; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double g = p.A.col(i).head(6).dot(y), F = s.force_N[ui], u = p.upper_N[ui];
      if (u <= 0.0) {
        EXPECT_EQ(F, 0.0);
        continue;
      }
      if (g > gtol) {
        EXPECT_LE(F, 1e-9 * u) << "muscle " << i;
      }
      if (g < -gtol) {
        EXPECT_GE(F, u * (1 - 1e-9)) << "muscle " << i;
      }
      EXPECT_GE(F, 0.0);
      EXPECT_LE(F, u);
    }
    // (b) The forces achieve T* (residuals are computed from them) and (c) minimise the criterion among the
    // forces that do: stationarity on the muscles the face leaves free, with multipliers fitted there.
    std::vector<int> freeMuscles;
    for (int i = 0; i < p.muscles; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (s.force_N[ui] > 1e-7 * p.upper_N[ui] && s.force_N[ui] < p.upper_N[ui] * (1 - 1e-7)) freeMuscles.push_back(i);
    }
    ASSERT_FALSE(freeMuscles.empty());
    Eigen::MatrixXd M(freeMuscles.size(), 6);
    Eigen::VectorXd g(freeMuscles.size());
    for (std::size_t k = 0; k < freeMuscles.size(); ++k) {
      const auto ui = static_cast<std::size_t>(freeMuscles[k]);
      M.row(static_cast<Eigen::Index>(k)) = p.A.col(freeMuscles[k]).head(6).transpose();
      g(static_cast<Eigen::Index>(k)) = 2.0 * s.force_N[ui] / (p.upper_N[ui] * p.upper_N[ui]);
    }
    const Eigen::VectorXd lambda = M.completeOrthogonalDecomposition().solve(g);
    EXPECT_LT((M * lambda - g).cwiseAbs().maxCoeff(), 1e-7 * g.cwiseAbs().maxCoeff());
  }
}

TEST(StaticOptimization, DefaultSolverAgreesWithIpoptOnEveryFrame) {
  ForceOptions ipopt;
  ipopt.solver = SolverKind::Ipopt;
  const TrialRun ref = runTrial(ipopt);
  const TrialRun& r = defaultRun();
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    EXPECT_EQ(ref.frames[i].forces.status, r.frames[i].forces.status) << "frame " << i;
    std::string why;
    EXPECT_TRUE(forcesAgree(r.frames[i].forces, ref.frames[i].forces, r.frames[i].problem.muscles, why)) << "frame " << i << " " << why;
    for (int q = 0; q < 6; ++q)
      EXPECT_NEAR(r.frames[i].forces.residual_Nm[static_cast<std::size_t>(q)], ref.frames[i].forces.residual_Nm[static_cast<std::size_t>(q)], 1e-6);
  }
}

TEST(StaticOptimization, SolutionsSatisfyTheKktConditions) {
  const TrialRun& r = defaultRun();
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    if (r.frames[i].forces.status != FrameStatus::Optimal) continue;
    const KktReport k = checkKkt(r.frames[i].problem, Criterion{}, r.frames[i].forces, ReserveOptions{});
    EXPECT_LE(k.max_torque_residual_Nm, 1e-6) << i;
    EXPECT_LE(k.max_bound_violation_N, 0.0) << i;
    EXPECT_LE(k.stationarity, 1e-8) << i;
    EXPECT_LE(k.complementarity, 1e-8) << i;
  }
}

TEST(StaticOptimization, ReservesMakeEveryFrameOptimal) {
  ForceOptions o;
  o.reserves.enabled = true;
  o.reserves.optimal_torque_Nm = 1.0;
  const TrialRun r = runTrial(o);
  const TrialRun& plain = defaultRun();
  double largestTorque = 0.0;
  for (const Data& f : plain.frames) largestTorque = std::max(largestTorque, std::abs(f.problem.torque_Nm[4]));
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const ForceSolution& s = r.frames[i].forces;
    EXPECT_EQ(s.status, FrameStatus::Optimal) << i;
    for (int q = 0; q < 6; ++q) EXPECT_LE(std::abs(s.residual_Nm[static_cast<std::size_t>(q)]), 1e-6) << i;
    const KktReport k = checkKkt(r.frames[i].problem, o.criterion, s, o.reserves);
    EXPECT_LE(k.stationarity, 1e-8) << i;
    EXPECT_LE(k.complementarity, 1e-8) << i;
    const double tau = std::abs(s.reserve_torque_Nm[4]);
    if (plain.frames[i].forces.status == FrameStatus::Infeasible) {
      // The reserve makes up the plantarflexion shortfall of the frame without reserves (its residual),
      // at least the part the fully active muscles cannot: the muscles now give at most what they gave.
      EXPECT_GE(tau, std::abs(plain.frames[i].forces.residual_Nm[4]) - 1e-6) << i;
    } else {
      // Where the muscles can meet the torques, the reserve (cost (tau / 1 N m)^2, as dear as a fully
      // active muscle per N m) takes only the share the criterion prices it at: under 1 % of the largest
      // ankle torque of the trial (measured: 0.17 %).
      EXPECT_LT(tau, 0.01 * largestTorque) << i;
    }
  }
  ForceOptions ipopt = o;
  ipopt.solver = SolverKind::Ipopt;
  const TrialRun ref = runTrial(ipopt);
  for (std::size_t i = 0; i < r.frames.size(); i += 3) {
    std::string why;
    EXPECT_TRUE(forcesAgree(r.frames[i].forces, ref.frames[i].forces, r.frames[i].problem.muscles, why)) << i << " " << why;
    for (int q = 0; q < 6; ++q)
      EXPECT_NEAR(r.frames[i].forces.reserve_torque_Nm[static_cast<std::size_t>(q)],
                  ref.frames[i].forces.reserve_torque_Nm[static_cast<std::size_t>(q)], 1e-6);
  }
}

TEST(StaticOptimization, MusclesWithoutDynamicForceCarryNone) {
  const TrialRun& r = defaultRun();
  int zero = 0;
  for (const Data& f : r.frames)
    for (int i = 0; i < f.problem.muscles; ++i)
      if (f.problem.upper_N[static_cast<std::size_t>(i)] == 0.0) {
        EXPECT_EQ(f.forces.force_N[static_cast<std::size_t>(i)], 0.0);
        ++zero;
      }
  // Not vacuous: slack muscles (no static force) and fast-shortening ones (V^M >= V^max) occur on the trial.
  EXPECT_GT(zero, 0);
}

class OtherCriteria : public ::testing::TestWithParam<Criterion> {};

TEST_P(OtherCriteria, AgreeWithIpoptAndTheKktConditions) {
  const Criterion c = GetParam();
  ForceOptions o;
  o.criterion = c;
  ForceOptions oi = o;
  oi.solver = SolverKind::Ipopt;
  const Model& m = test::bundledModel();
  const Trial t = test::bundledTrial();
  const PreparedTrial p = prepareTrial(m, t);
  for (std::size_t i = 0; i < p.frames.size(); i += 4) {
    Data a(m), b(m);
    computeFrame(m, a, p.frames[i], Stage::Forces, frameTorques(t, i), o);
    computeFrame(m, b, p.frames[i], Stage::Forces, frameTorques(t, i), oi);
    SCOPED_TRACE("frame " + std::to_string(i));
    ASSERT_EQ(a.forces.status, b.forces.status);
    for (int q = 0; q < 6; ++q)
      EXPECT_NEAR(a.forces.residual_Nm[static_cast<std::size_t>(q)], b.forces.residual_Nm[static_cast<std::size_t>(q)], 1e-6);
    if (c.type == CriterionType::MinMax) {
      // The largest activation is unique; the rest of the min-max optimum is not (Ipopt returns an interior
      // point of the optimal face, we the tie-break of docs/optimization.md).
      EXPECT_NEAR(a.forces.max_activation, b.forces.max_activation, 1e-6);
      continue;
    }
    if (c.exponent == 1.0) {
      // Linear criterion: the optimal value is unique even where the vertex is not.
      EXPECT_NEAR(a.forces.objective, b.forces.objective, 1e-6 * std::max(1.0, b.forces.objective));
      continue;
    }
    std::string why;
    EXPECT_TRUE(forcesAgree(a.forces, b.forces, a.problem.muscles, why)) << why;
    if (a.forces.status == FrameStatus::Optimal) {
      const KktReport k = checkKkt(a.problem, c, a.forces, o.reserves);
      EXPECT_LE(k.stationarity, 1e-7);
      EXPECT_LE(k.complementarity, 1e-7);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Criteria, OtherCriteria,
                         ::testing::Values(Criterion{CriterionType::Activation, 3.0}, Criterion{CriterionType::Activation, 1.5},
                                           Criterion{CriterionType::Activation, 4.0}, Criterion{CriterionType::Stress, 2.0},
                                           Criterion{CriterionType::Stress, 3.0}, Criterion{CriterionType::Activation, 1.0},
                                           Criterion{CriterionType::MinMax, 2.0}));

// Large exponents (docs/optimization.md, "Limits"): the forces grow like s^(1/(p-1)) in the dual, so the
// dual Newton method can stall on some frames for p above about 3, and the primal fallbacks do not always
// recover (1 frame at p = 10). Such frames must say so
// (iteration_limit, with their residuals); the frames it reports optimal must be optimal.
TEST(StaticOptimization, LargeExponentsAreSolvedOrSayTheyAreNot) {
  ForceOptions o;
  o.criterion.exponent = 10.0;
  const TrialRun r = runTrial(o);
  int optimal = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const ForceSolution& s = r.frames[i].forces;
    double worst = 0.0;
    for (int q = 0; q < 6; ++q) worst = std::max(worst, std::abs(s.residual_Nm[static_cast<std::size_t>(q)]));
    if (s.status == FrameStatus::Optimal) {
      ++optimal;
      EXPECT_LE(worst, 1e-6) << i;
      const KktReport k = checkKkt(r.frames[i].problem, o.criterion, s, o.reserves);
      EXPECT_LE(k.stationarity, 1e-7) << i;
      EXPECT_LE(k.complementarity, 1e-7) << i;
    } else {
      EXPECT_TRUE(s.status == FrameStatus::IterationLimit || s.status == FrameStatus::Infeasible) << i;
    }
  }
  // docs/optimization.md ("Limits") states the solver's reach at p = 10 on this trial: every feasible frame
  // but two. A frame more or less is a change of the documented behaviour, in either direction.
  EXPECT_EQ(optimal, 62);
}

TEST(StaticOptimization, UnconstrainedFramesNeedNoForce) {
  Trial t = test::bundledTrial();
  for (auto& tq : t.torques_Nm) tq.clear();
  t.torques_Nm[kKneeAngle] = std::vector<double>(69, 0.0);
  const TrialRun r = runTrial(ForceOptions{}, &t);
  for (const Data& f : r.frames) {
    EXPECT_EQ(f.problem.rows, 1);
    EXPECT_EQ(f.forces.status, FrameStatus::Optimal);
    for (int i = 0; i < f.problem.muscles; ++i) EXPECT_NEAR(f.forces.force_N[static_cast<std::size_t>(i)], 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace lemmm
