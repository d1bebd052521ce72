#pragma once
// The LEMMM model: immutable after loading (DESIGN section 1). Every number comes from data/models/*.json
// (docs/model-format.md); nothing physical is a constant of the code.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/errors.hpp"
#include "lemmm/spline.hpp"

namespace lemmm {

// Body segments of Table 4.1, in tree order (a parent precedes its children).
enum class Body : std::uint8_t { Pelvis, Femur, Tibia, Patella, Talus, Calcaneus, Toes };
inline constexpr int kNumBodies = 7;
inline constexpr std::array<std::string_view, kNumBodies> kBodyNames = {"pelvis", "femur", "tibia", "patella", "talus", "calcaneus", "toes"};
// Parent of each body in the kinematic tree (pelvis is the root; the patella hangs on the tibia).
inline constexpr std::array<int, kNumBodies> kBodyParent = {-1, 0, 1, 2, 2, 4, 5};

// Generalized coordinates of Table 4.3 (theta5, the patella angle, is computed, never an input).
enum Coord : int { kHipFlexion = 0, kHipAdduction, kHipRotation, kKneeAngle, kAnkleAngle, kSubtalarAngle, kMtpAngle };
inline constexpr int kNumCoords = 7;
inline constexpr std::array<std::string_view, kNumCoords> kCoordIds = {"hip_flexion", "hip_adduction",  "hip_rotation", "knee_angle",
                                                                       "ankle_angle", "subtalar_angle", "mtp_angle"};
std::optional<int> coordIndex(std::string_view id) noexcept;
std::optional<Body> bodyFromName(std::string_view name) noexcept;

// The joints whose muscle moment vectors the thesis reports (Section 4.1.5; DESIGN section 3): each has a
// coordinate whose crossing gives a muscle the vector, and the body whose subtree lies distal to the joint
// (its origin is the joint centre).
enum class MomentJoint : std::uint8_t { Hip, Knee, Ankle };
inline constexpr int kNumMomentJoints = 3;
inline constexpr std::array<MomentJoint, kNumMomentJoints> kMomentJoints = {MomentJoint::Hip, MomentJoint::Knee, MomentJoint::Ankle};
inline constexpr std::array<int, kNumMomentJoints> kMomentJointCoordinate = {kHipFlexion, kKneeAngle, kAnkleAngle};
inline constexpr std::array<Body, kNumMomentJoints> kMomentJointDistalBody = {Body::Femur, Body::Tibia, Body::Talus};
inline constexpr std::size_t index(MomentJoint j) noexcept { return static_cast<std::size_t>(j); }

// The reported components of the moment vectors (output files MAhipx/y/z, MAknee, MAankz, MAankx): the
// ankle and subtalar components both come from the one vector about the talus origin, as the thesis does.
struct MomentComponent {
  std::string_view key;
  MomentJoint joint;
  int axis;  // 0 x, 1 y, 2 z of the joint's vector
};
inline constexpr std::array<MomentComponent, 6> kMomentComponents = {{{"hip_x", MomentJoint::Hip, 0},
                                                                      {"hip_y", MomentJoint::Hip, 1},
                                                                      {"hip_z", MomentJoint::Hip, 2},
                                                                      {"knee_z", MomentJoint::Knee, 2},
                                                                      {"ankle_z", MomentJoint::Ankle, 2},
                                                                      {"subtalar_x", MomentJoint::Ankle, 0}}};

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct CoordinateInfo {
  std::string id;
  double min_rad = 0.0;
  double max_rad = 0.0;
};

// Knee-angle interval in which a conditional (wrapping) point is on the path, ends as in the FORTRAN IFs.
struct ActiveInterval {
  double min_rad = 0.0;
  double max_rad = 0.0;
  bool min_inclusive = false;
  bool max_inclusive = false;
  [[nodiscard]] bool contains(double q) const noexcept {
    return (min_inclusive ? q >= min_rad : q > min_rad) && (max_inclusive ? q <= max_rad : q < max_rad);
  }
};

struct PathPoint {
  std::string name;
  Body body = Body::Pelvis;
  Vec3 location_m = Vec3::Zero();        // in the body's frame
  std::optional<ActiveInterval> active;  // on knee_angle; absent: always on the path
};

struct MuscleParameters {
  double max_isometric_force_N = 0.0;   // F_o^M
  double optimal_fiber_length_m = 0.0;  // L_o^M
  double pennation_angle_rad = 0.0;     // alpha_0 (the file holds degrees)
  double tendon_slack_length_m = 0.0;   // L_s^T
};

inline constexpr int kMaxPathPoints = 12;
// The thesis' 43 muscles (Table 4.4); a model may hold fewer (the tests' tiny models), never more: the
// per-frame workspaces of the force solvers are sized by it (static_asserts in optimization.hpp).
inline constexpr int kMaxMuscles = 43;

struct Muscle {
  int number = 0;  // 1..43, Table 4.4
  std::string id;
  std::string name;
  std::string routine;  // FORTRAN subroutine
  MuscleParameters params;
  std::vector<PathPoint> path;
  // Derived from the path's bodies (deriveMuscleTopology):
  std::array<bool, kNumCoords> crosses{};                  // coordinates whose joint some segment spans
  std::array<bool, kNumMomentJoints> has_moment_vector{};  // by MomentJoint: the joint's coordinate crossed
  [[nodiscard]] bool hasMomentVector(MomentJoint j) const noexcept { return has_moment_vector[index(j)]; }
};

struct MusculotendonConstants {
  double tendon_stiffness_numerator = 37.5;  // k~T = numerator / L~s (Eq. 4.34)
  double max_shortening_velocity_per_s = 10.0;
  double slack_fiber_length_norm = 0.4;
  double overstretch_fiber_length_norm = 1.6;
  double tendon_strain_warning = 0.10;
};

struct Curves {
  NaturalCubicSpline active_force_length;   // x: L~M, y: F~ (active, full activation)
  NaturalCubicSpline passive_force_length;  // x: L~M, y: F~ (passive)
  NaturalCubicSpline force_velocity;        // x: V^M / V^max (shortening > 0), y: F~dyn / F~M
  double force_velocity_max = 1.0;          // largest control value (the eccentric limit, 1.8), set at load
  NaturalCubicSpline tendon_force_strain;   // tabulated in the thesis, unused by its linear tendon
};

struct KneeSplines {
  NaturalCubicSpline femur_tibia_x, femur_tibia_y;                        // ^f r^t (m) vs knee_angle
  NaturalCubicSpline tibia_patella_x, tibia_patella_y, tibia_patella_rz;  // ^t r^pa (m), theta5 (rad)
  double femur_tibia_z_m = 0.0;
  double tibia_patella_z_m = 0.0;
};

struct Model {
  std::string name;
  std::string description;
  std::string source;  // file it was loaded from

  std::array<CoordinateInfo, kNumCoords> coordinates;

  Vec3 hip_translation_m = Vec3::Zero();       // ^p r^f
  Vec3 ankle_translation_m = Vec3::Zero();     // ^t r^ta
  Vec3 subtalar_translation_m = Vec3::Zero();  // ^ta r^c
  Vec3 mtp_translation_m = Vec3::Zero();       // ^c r^to
  Vec3 ankle_axis = Vec3::UnitZ();             // unit (normalised at load; DESIGN section 2), tibia frame
  Vec3 subtalar_axis = Vec3::UnitX();          // unit, talus frame
  Vec3 mtp_axis = Vec3::UnitZ();               // unit, calcaneus frame
  Vec3 ankle_axis_printed = Vec3::UnitZ();     // as in the file (Eqs. C.6, C.11, C.16), for reporting
  Vec3 subtalar_axis_printed = Vec3::UnitX();
  Vec3 mtp_axis_printed = Vec3::UnitZ();
  KneeSplines knee;

  // theta = atan(k tan(alpha)) for ankle, subtalar, mtp (Eqs. 4.1-4.3); index by Coord - kAnkleAngle.
  std::array<double, 3> film_factor{1.0, 1.0, 1.0};

  Curves curves;
  MusculotendonConstants mt;
  std::vector<Muscle> muscles;

  [[nodiscard]] std::optional<int> muscleIndex(std::string_view id) const noexcept;
};

// Topology queries (model.cpp).
[[nodiscard]] bool isAncestorOrSelf(Body ancestor, Body b) noexcept;
// The coordinate(s) of the joint that connects body b to its parent (hip: three; none for the pelvis).
[[nodiscard]] std::vector<int> jointCoordinates(Body b);
// Fills a muscle's derived fields (crosses, has_moment_vector) from its path's bodies. The loader and every
// model transform call it, so that a derived Model is as complete as a loaded one.
void deriveMuscleTopology(Muscle& muscle);

}  // namespace lemmm
