#pragma once
// Tiny inline models for the core's tests: the LEMMM's joints (Table 4.2 translations, Appendix C axes)
// with constant knee functions, simple curves, and two or three one-joint muscles whose geometry has a
// closed form. Tests that only need "a model" use these instead of loading the 43-muscle file.
#include <memory>
#include <string>

#include "lemmm/model_io.hpp"

namespace lemmm::test {

// Muscles: 1 "hip_flexor" (pelvis -> femur, crosses the hip), 2 "knee_extensor" (femur -> tibia, crosses
// the knee), 3 "plantarflexor" (tibia -> calcaneus, crosses ankle and subtalar). `muscles` keeps the first
// 2 or 3.
inline std::string tinyModelJson(int muscles = 3) {
  const std::string m1 = R"({"number": 1, "id": "hip_flexor", "name": "hip flexor", "max_isometric_force_N": 1000.0,
      "optimal_fiber_length_m": 0.10, "pennation_angle_deg": 0.0, "tendon_slack_length_m": 0.10,
      "path": [{"name": "origin", "body": "pelvis", "location_m": [0.03, 0.0, 0.08]},
               {"name": "insertion", "body": "femur", "location_m": [0.0, -0.15, 0.0]}]})";
  const std::string m2 = R"({"number": 2, "id": "knee_extensor", "name": "knee extensor", "max_isometric_force_N": 2000.0,
      "optimal_fiber_length_m": 0.08, "pennation_angle_deg": 10.0, "tendon_slack_length_m": 0.25,
      "path": [{"name": "origin", "body": "femur", "location_m": [0.03, -0.10, 0.0]},
               {"name": "insertion", "body": "tibia", "location_m": [0.04, -0.05, 0.0]}]})";
  const std::string m3 = R"({"number": 3, "id": "plantarflexor", "name": "plantarflexor", "max_isometric_force_N": 3000.0,
      "optimal_fiber_length_m": 0.05, "pennation_angle_deg": 25.0, "tendon_slack_length_m": 0.26,
      "path": [{"name": "origin", "body": "tibia", "location_m": [-0.01, -0.10, 0.0]},
               {"name": "insertion", "body": "calcaneus", "location_m": [0.0, 0.03, 0.0]}]})";
  std::string list = m1 + "," + m2;
  if (muscles >= 3) list += "," + m3;
  return R"({
  "format": "lemmm-model/1", "name": "tiny", "description": "tests/support/tiny_models.hpp",
  "bodies": ["pelvis", "femur", "tibia", "patella", "talus", "calcaneus", "toes"],
  "coordinates": [{"id": "hip_flexion", "range_rad": [-2.0, 2.0]}, {"id": "hip_adduction", "range_rad": [-2.0, 2.0]},
                  {"id": "hip_rotation", "range_rad": [-2.0, 2.0]}, {"id": "knee_angle", "range_rad": [-2.0, 0.2]},
                  {"id": "ankle_angle", "range_rad": [-1.0, 1.0]}, {"id": "subtalar_angle", "range_rad": [-1.0, 1.0]},
                  {"id": "mtp_angle", "range_rad": [-1.0, 1.0]}],
  "joints": {
    "hip": {"parent": "pelvis", "child": "femur", "type": "euler_312",
            "coordinates": ["hip_flexion", "hip_adduction", "hip_rotation"], "translation_m": [-0.0707, -0.0661, 0.0835]},
    "knee": {"parent": "femur", "child": "tibia", "type": "planar_z", "coordinate": "knee_angle",
             "translation_splines": ["femur_tibia_x", "femur_tibia_y"], "translation_z_m": 0.0},
    "patella": {"parent": "tibia", "child": "patella", "type": "planar_z_driven", "driver": "knee_angle",
                "rotation_spline": "tibia_patella_rz", "translation_splines": ["tibia_patella_x", "tibia_patella_y"],
                "translation_z_m": 0.0024},
    "ankle": {"parent": "tibia", "child": "talus", "type": "euler_axis", "coordinate": "ankle_angle",
              "translation_m": [0.0, -0.43, 0.0], "axis": [-0.105, -0.174, 0.979]},
    "subtalar": {"parent": "talus", "child": "calcaneus", "type": "euler_axis", "coordinate": "subtalar_angle",
                 "translation_m": [-0.0488, -0.0419, 0.0079], "axis": [0.781, 0.600, -0.120]},
    "mtp": {"parent": "calcaneus", "child": "toes", "type": "euler_axis", "coordinate": "mtp_angle",
            "translation_m": [0.1788, -0.002, 0.0011], "axis": [-0.581, 0.0, 0.814]}},
  "knee_splines": {
    "femur_tibia_x": {"knee_angle_rad": [-2.0, -1.0, 0.2], "value_m": [0.0, 0.0, 0.0]},
    "femur_tibia_y": {"knee_angle_rad": [-2.0, -1.0, 0.2], "value_m": [-0.396, -0.396, -0.396]},
    "tibia_patella_x": {"knee_angle_rad": [-2.0, -1.0, 0.2], "value_m": [0.05, 0.05, 0.05]},
    "tibia_patella_y": {"knee_angle_rad": [-2.0, -1.0, 0.2], "value_m": [-0.02, -0.02, -0.02]},
    "tibia_patella_rz": {"knee_angle_rad": [-2.0, -1.0, 0.2], "value_rad": [0.0, 0.0, 0.0]}},
  "film_angles": {"ankle_angle": 0.9904, "subtalar_angle": 1.2517, "mtp_angle": 1.228},
  "curves": {
    "active_force_length": {"x_norm_fiber_length": [0.0, 0.4, 0.7, 1.0, 1.3, 1.6, 2.5],
                            "y_norm_force": [0.0, 0.0, 0.6, 1.0, 0.6, 0.0, 0.0]},
    "passive_force_length": {"x_norm_fiber_length": [0.0, 1.0, 1.3, 1.6, 2.5], "y_norm_force": [0.0, 0.0, 0.3, 1.5, 5.0]},
    "force_velocity": {"x_norm_shortening_velocity": [-1.0, -0.5, 0.0, 0.5, 1.0], "y_norm_force": [1.8, 1.6, 1.0, 0.3, 0.0]},
    "tendon_force_strain": {"x_strain": [0.0, 0.01, 0.033], "y_norm_force": [0.0, 0.1, 1.0]}},
  "musculotendon": {"tendon_stiffness_numerator": 37.5, "max_shortening_velocity_per_s": 10.0,
                    "slack_fiber_length_norm": 0.4, "overstretch_fiber_length_norm": 1.6, "tendon_strain_warning": 0.1},
  "muscles": [)" +
         list + "]}";
}

inline std::shared_ptr<const Model> tinyModel(int muscles = 3) { return parseModel(tinyModelJson(muscles), "<tiny>"); }

}  // namespace lemmm::test
