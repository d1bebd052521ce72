#pragma once
// Deriving a Model from a Model (DESIGN section 6a). A transform returns a new, validated, immutable Model
// and leaves its argument untouched; the kernels never know whether a Model was loaded or derived.
#include <array>
#include <memory>

#include "lemmm/model.hpp"

namespace lemmm {

// OpenSim Scale tool factors: per body, component-wise in the body's own frame.
struct SegmentScales {
  std::array<Vec3, kNumBodies> factors = {Vec3::Ones(), Vec3::Ones(), Vec3::Ones(), Vec3::Ones(), Vec3::Ones(), Vec3::Ones(), Vec3::Ones()};
  // F_o^M of every muscle is multiplied by this (strength scaling; 1: OpenSim's default, forces unchanged).
  double max_isometric_force_factor = 1.0;
  [[nodiscard]] Vec3& operator[](Body b) noexcept { return factors[static_cast<std::size_t>(b)]; }
  [[nodiscard]] const Vec3& operator[](Body b) const noexcept { return factors[static_cast<std::size_t>(b)]; }
  [[nodiscard]] static SegmentScales uniform(double s);
};

// The model scaled with OpenSim's semantics:
//  - every path point, and every joint location given in a body's frame, is multiplied component-wise by
//    that body's factors; a joint's location in its parent by the parent's factors (hip: pelvis; ankle:
//    tibia; subtalar: talus; MTP: calcaneus);
//  - the femur-to-tibia translation functions by the femur's factors, the tibia-to-patella translations by
//    the tibia's (the patella's own factors scale the points fixed on the patella);
//  - each muscle's L_o^M and L_s^T by L^MT(scaled) / L^MT(nominal), both at the default pose (every
//    coordinate 0): OpenSim's Muscle::postScale, which keeps the normalised fiber and tendon lengths there;
//  - F_o^M by scales.max_isometric_force_factor;
//  - Euler axes, the film-angle constants, the pennation angles, the curves and the coordinate ranges are
//    unchanged.
// Throws ModelError (pointer "/<body>/<axis index>") for a factor that is not finite and positive.
std::shared_ptr<const Model> scaleModel(const Model& model, const SegmentScales& scales);

}  // namespace lemmm
