// Derived models (core/src/model_transforms.cpp): OpenSim's Scale semantics. The identity must give the
// nominal numbers bit for bit; a uniform factor s must scale every length by s and leave every
// normalised quantity and every force that meets torques scaled by s unchanged.
#include "lemmm/model_transforms.hpp"

#include <cmath>
#include <cstring>

#include "lemmm/pipeline.hpp"
#include "test_support.hpp"
#include "tiny_models.hpp"

namespace lemmm {
namespace {

TEST(ScaleModel, FactorsOfOneReproduceTheModelBitForBit) {
  const Model& m = test::bundledModel();
  const auto same = scaleModel(m, SegmentScales{});
  const Trial t = test::bundledTrial();
  const PreparedTrial p = prepareTrial(m, t);
  Data a(m), b(*same);
  for (std::size_t i = 0; i < p.frames.size(); i += 7) {
    computeFrame(m, a, p.frames[i], Stage::Forces, frameTorques(t, i), ForceOptions{});
    computeFrame(*same, b, p.frames[i], Stage::Forces, frameTorques(t, i), ForceOptions{});
    for (std::size_t k = 0; k < m.muscles.size(); ++k) {
      EXPECT_EQ(a.geometry[k].mt_length_m, b.geometry[k].mt_length_m);
      EXPECT_EQ(0, std::memcmp(a.geometry[k].moment_arm_m.data(), b.geometry[k].moment_arm_m.data(), sizeof(double) * kNumCoords));
      EXPECT_EQ(a.states[k].fiber_length_m, b.states[k].fiber_length_m);
      EXPECT_EQ(a.forces.force_N[k], b.forces.force_N[k]);
    }
  }
  for (std::size_t k = 0; k < m.muscles.size(); ++k) {
    EXPECT_EQ(m.muscles[k].params.optimal_fiber_length_m, same->muscles[k].params.optimal_fiber_length_m);
    EXPECT_EQ(m.muscles[k].params.tendon_slack_length_m, same->muscles[k].params.tendon_slack_length_m);
  }
}

TEST(ScaleModel, UniformFactorScalesLengthsAndKeepsNormalisedStateAndForces) {
  const Model& m = test::bundledModel();
  const double s = 0.83;  // a 1.5 m subject of the nominal 1.8 m
  const auto scaled = scaleModel(m, SegmentScales::uniform(s));
  const Trial t = test::bundledTrial();
  const PreparedTrial p = prepareTrial(m, t);
  Data a(m), b(*scaled);
  for (std::size_t i = 0; i < p.frames.size(); i += 5) {
    FrameTorques torques = frameTorques(t, i), scaledTorques = torques;
    for (double& q : scaledTorques.torque_Nm) q *= s;
    computeFrame(m, a, p.frames[i], Stage::Forces, torques, ForceOptions{});
    computeFrame(*scaled, b, p.frames[i], Stage::Forces, scaledTorques, ForceOptions{});
    SCOPED_TRACE("frame " + std::to_string(i));
    for (std::size_t k = 0; k < m.muscles.size(); ++k) {
      const auto &ga = a.geometry[k], &gb = b.geometry[k];
      // Lengths scale by s up to rounding (relative 1e-13: a path is a sum of a few dozen products).
      EXPECT_NEAR(gb.mt_length_m, s * ga.mt_length_m, 1e-13 * ga.mt_length_m);
      EXPECT_NEAR(gb.mt_shortening_velocity_m_s, s * ga.mt_shortening_velocity_m_s, 1e-12);
      for (int c = 0; c < kNumCoords; ++c) EXPECT_NEAR(gb.moment_arm_m[c], s * ga.moment_arm_m[c], 1e-13);
      for (const MomentComponent& mc : kMomentComponents) EXPECT_NEAR(gb.moment_vectors.component(mc), s * ga.moment_vectors.component(mc), 1e-13);
      const auto &pa = m.muscles[k].params, &pb = scaled->muscles[k].params;
      EXPECT_NEAR(pb.optimal_fiber_length_m, s * pa.optimal_fiber_length_m, 1e-15);
      EXPECT_NEAR(pb.tendon_slack_length_m, s * pa.tendon_slack_length_m, 1e-15);
      EXPECT_EQ(pb.max_isometric_force_N, pa.max_isometric_force_N);
      // Normalised fiber length and tendon strain unchanged: the equilibrium is solved to 1e-13 in
      // normalised force, which fixes the normalised length to about 1e-12.
      EXPECT_NEAR(b.states[k].fiber_length_m / pb.optimal_fiber_length_m, a.states[k].fiber_length_m / pa.optimal_fiber_length_m, 1e-11);
      EXPECT_NEAR(b.states[k].tendon_strain, a.states[k].tendon_strain, 1e-11);
      EXPECT_EQ(b.states[k].state, a.states[k].state);
      // Forces that meet the torques times s: unchanged (to the solvers' 1e-9 N m torque tolerance).
      EXPECT_NEAR(b.forces.force_N[k], a.forces.force_N[k], 1e-6 * std::max(1.0, a.forces.force_N[k]));
    }
    EXPECT_EQ(b.forces.status, a.forces.status);
  }
}

TEST(ScaleModel, SegmentFactorsScaleTheirOwnPointsAndTheirChildsJointLocation) {
  const auto m = test::tinyModel();
  SegmentScales f;
  f[Body::Pelvis] = Vec3(1.1, 1.0, 1.0);
  f[Body::Femur] = Vec3(1.0, 1.2, 0.9);
  f[Body::Tibia] = Vec3(1.0, 0.8, 1.0);
  const auto s = scaleModel(*m, f);
  EXPECT_TRUE(s->hip_translation_m.isApprox(m->hip_translation_m.cwiseProduct(Vec3(1.1, 1.0, 1.0))));
  EXPECT_TRUE(s->ankle_translation_m.isApprox(m->ankle_translation_m.cwiseProduct(Vec3(1.0, 0.8, 1.0))));
  EXPECT_NEAR(s->knee.femur_tibia_y.value(-0.5), 1.2 * m->knee.femur_tibia_y.value(-0.5), 1e-15);
  EXPECT_NEAR(s->knee.tibia_patella_x.value(-0.5), m->knee.tibia_patella_x.value(-0.5), 1e-15);  // tibia x factor 1
  EXPECT_TRUE(s->muscles[1].path[0].location_m.isApprox(m->muscles[1].path[0].location_m.cwiseProduct(f[Body::Femur])));
  EXPECT_TRUE(s->muscles[1].path[1].location_m.isApprox(m->muscles[1].path[1].location_m.cwiseProduct(f[Body::Tibia])));
  EXPECT_TRUE(s->ankle_axis.isApprox(m->ankle_axis));  // axes unchanged
  // L_o^M and L_s^T follow L^MT at the default pose (Muscle::postScale).
  const std::array<double, kNumCoords> pose{};
  for (int k = 0; k < 3; ++k) {
    const double ratio = calcMtLength(*s, k, pose) / calcMtLength(*m, k, pose);
    EXPECT_NEAR(s->muscles[k].params.optimal_fiber_length_m, ratio * m->muscles[k].params.optimal_fiber_length_m, 1e-15);
  }
}

TEST(ScaleModel, NonPositiveOrNonFiniteFactorsAreRefused) {
  const auto m = test::tinyModel(2);
  SegmentScales f;
  f[Body::Tibia] = Vec3(1.0, 0.0, 1.0);
  try {
    (void)scaleModel(*m, f);
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.pointer(), "/tibia/1");
  }
  f[Body::Tibia] = Vec3(1.0, std::nan(""), 1.0);
  EXPECT_THROW((void)scaleModel(*m, f), ModelError);
}

}  // namespace
}  // namespace lemmm
