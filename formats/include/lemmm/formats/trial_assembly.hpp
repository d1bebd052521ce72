#pragma once
// A trial from an inverse-kinematics table and an optional inverse-dynamics table, one leg or both
// (DESIGN section 6a; docs/formats.md, "Assembling a trial").
//
// Columns. The kinematics table gives coordinates, named as OpenSim's gait2392 names them
// (hip_flexion_r, hip_adduction_r, hip_rotation_r, knee_angle_r, ankle_angle_r, subtalar_angle_r,
// mtp_angle_r and the same with _l) or by lemmm's own unsuffixed ids (hip_flexion, ...), which mean the
// right leg. The kinetics table gives torques named <coordinate>_moment (knee_angle_r_moment,
// knee_angle_moment) for the six constrained coordinates. Every other column (pelvis_*, lumbar_*, arm_*,
// *_force, pelvis_*_moment, knee_angle_r_beta, mtp_angle_r_moment: the MTP carries no torque in LEMMM,
// coordinates in the kinetics table, moments in the kinematics table) is ignored and listed. A table that
// names one coordinate of a leg twice (hip_flexion and hip_flexion_r, or hip_flexion_r twice: a repeated
// column name, StorageTable::repeated_columns) is refused at the second column. A repeated name the trial
// does not use (a Visual3D export's ground_force_vx, once per force plate) is ignored like any other
// column, listed as "ground_force_vx (column 8, repeats column 2)".
//
// Units and signs. Coordinates are converted from degrees when the kinematics table says inDegrees=yes;
// torques are never scaled. In gait2392's conventions, which the thesis shares, a positive coordinate or
// torque means the same anatomical motion on either side, so nothing is negated for the left leg.
//
// Pairing. Rows whose times agree within kPairingTolerance_s are one frame; each kinematics row takes the
// kinetics row nearest in time, whose values are used as they are (nothing is interpolated). A
// kinematics row with no kinetics row that near is refused, naming both times; kinetics rows that pair
// with no kinematics row (outside the kinematics' range, or between its rows) are ignored.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lemmm/formats/storage.hpp"
#include "lemmm/model.hpp"
#include "lemmm/trial.hpp"

namespace lemmm::formats {

using lemmm::index;
using lemmm::Side;  // trial.hpp: one right-leg model for both sides

// Two times are one frame when they differ by at most this (OpenSim's ID writes 0.39999934 for the IK's
// 0.4); a difference that prints as 0.0001 counts as within it.
inline constexpr double kPairingTolerance_s = 1e-4;

struct SideSeries {
  // By lemmm's coordinate index (kCoordIds); an empty series was not given (a coordinate is then zero, a
  // torque unconstrained).
  std::array<std::vector<double>, kNumCoords> coordinates_rad;
  std::array<std::vector<double>, kNumTorqueCoords> torques_Nm;
};

struct AssembledTrial {
  std::vector<double> time_s;                      // the kinematics table's times
  std::array<std::optional<SideSeries>, 2> sides;  // by Side; present when any of its columns is
  bool suffixed = false;                           // some column had a side suffix
  std::vector<std::string> ignored_columns;        // the kinematics table's, then the kinetics table's
};

// The trial of both tables (kinetics may be null). Throws FormatError (parts "kinematics" and
// "kinetics", the line of the column names and the column) when a table names a coordinate of a leg twice
// (including a repeated column name it would use), when neither table names any coordinate
// or torque, or when a kinematics row has no kinetics partner (the message names the kinematics time and
// the nearest kinetics time). Throws std::invalid_argument for a table whose values do not have
// rows * columns entries, that has no rows or whose first column is not time (readStorage never
// returns one).
AssembledTrial assembleTrial(const StorageTable& kinematics, const StorageTable* kinetics);

// One leg as a lemmm Trial: joint-convention foot angles (FootAngles::Joint), no speeds (the core derives
// them), torques where the kinetics gave them. Throws FormatError (part "kinematics") when the trial has
// no column of that side.
Trial toTrial(const AssembledTrial& trial, Side side);

}  // namespace lemmm::formats
