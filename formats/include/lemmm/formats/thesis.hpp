#pragma once
// The thesis' own files (docs/formats.md, "The thesis' files"): its input file (Appendix H, read by
// Subroutine Input of Appendix F) and its 16 output files (Subroutine Output, Appendix G), written here as
// CSV.
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/formats/format_error.hpp"
#include "lemmm/trial.hpp"

namespace lemmm::formats {

// ---- Input file ----------------------------------------------------------------------------------------
// The layout of Subroutine Input: npts (I4), then npts lines of each block in this order: time (F6.4);
// hip angles theta1..3 (3F13.8); knee angle theta4 (F13.8); ankle film angles D/PFlex, Inv/Eversion, MTP
// (3F13.8); hip, knee and ankle film angular velocities (same layouts); hip torques X, Y, Z (3F13.8); knee
// torque (F13.8); ankle torques D/PFlex, Inv/Eversion, MTP (3F13.8). Angles in rad, rates in rad/s,
// torques in N m.
//
// Signs and columns (as data/trials/PROVENANCE.md section 3 transcribed the bundled trial):
//  - the ankle D/PFlex film angle and its rate are printed plantarflexion-positive (Winter's sign), the
//    opposite of Table 4.3: reading negates both, writing negates them back. Its torque is not negated
//    (Section 5.1: the sagittal torque conventions agree);
//  - the hip torque columns are X, Y, Z: X -> hip_adduction, Y -> hip_rotation, Z -> hip_flexion;
//  - the MTP torque (third ankle torque column) has no place in a Trial: it is read and dropped, and
//    written as 0.
//
// Reading: one row per line, as the FORTRAN's READ takes them. Text from "/*" to the end of a line is a
// comment (Appendix H prints its comments so); blank lines are allowed only after the last block, since the
// thesis' program would read a blank line as a row of zeros. Every field must have a decimal point: under
// F13.8 the thesis' program reads "12" as 0.00000012. A D exponent (1.5D0) is accepted. Refused, with a
// FormatError of part "thesis": a wrong field count on a line, a field that is not a number, a non-finite
// number, npts outside 1..kMaxThesisRows, times not strictly increasing, missing rows, and text after the
// last block.
inline constexpr std::size_t kMaxThesisRows = 1'000'000;
Trial readThesisInput(std::string_view text);

// Writes the layout above. Numbers have their shortest round-trip digits (std::to_chars), with a decimal
// point, right-justified in the FORTRAN field widths (I4, F6.4, F13.8), so readThesisInput(write(t)) gives
// t's doubles exactly. A number that needs more columns than its field (7+ characters of time, 13+ of an
// F13.8 field, where at least one blank must separate it from its neighbour) gets a field one wider than
// its text: our reader reads it, the thesis' fixed-column READ would not. Angles, rates and torques of 8
// decimals or fewer below 100 in magnitude, and times of 4 decimals below 10 s, always fit. Needs a Trial
// with film foot angles (FootAngles::Film) and every speed and torque series given (the file cannot say
// "derive" or "unconstrained"); a coordinate left out is written as zeros. Throws std::invalid_argument
// otherwise, or for a series of the wrong length, a non-finite number or times not strictly increasing.
std::string writeThesisInput(const Trial& trial);

// ---- Output files --------------------------------------------------------------------------------------
// The 16 files of Subroutine Output and the lemmm series each one corresponds to. Each thesis file holds
// the time and one column per muscle for the muscles first_muscle..last_muscle (Table 4.4 numbers; the
// moment-vector files hold only the muscles crossing their joint) or, for theta, the eight generalized
// coordinates theta1..theta8 (kThesisThetaColumns). Units are the same on both sides (m, m/s, rad, N: the
// FORTRAN converts Table 4.4's centimetres to metres). `note` says where lemmm's numbers differ from the
// thesis' by definition (DESIGN section 10).
struct ThesisOutputSeries {
  std::string_view file;       // the thesis' file without ".out": "Lmt" is Lmt.out
  std::string_view quantity;   // lemmm's quantity (the API's name), or "coordinates" for theta
  std::string_view component;  // the moment_vectors key, or ""
  std::string_view unit;
  int first_muscle;  // 0 for theta
  int last_muscle;
  std::string_view note;
};
extern const std::array<ThesisOutputSeries, 16> kThesisOutputSeries;

// theta.out's eight columns: Table 4.3's theta1..theta8 by lemmm's names (theta5 is the patella angle,
// theta6..8 the joint angles converted from the film angles).
inline constexpr std::array<std::string_view, 8> kThesisThetaColumns = {"hip_flexion",   "hip_adduction", "hip_rotation",   "knee_angle",
                                                                        "patella_angle", "ankle_angle",   "subtalar_angle", "mtp_angle"};

// One thesis output file as CSV: a header row "time,<id>,<id>...", then one line per frame, numbers in
// their shortest round-trip form; value(m, f) is column m's value at frame f. The thesis' own files have
// no header, fixed-width numbers (F8.6 to F12.6) and a comma after every number, the last one included.
// Throws std::invalid_argument for a non-finite number.
std::string writeThesisOutputCsv(const std::vector<double>& time, const std::vector<std::string>& muscle_ids,
                                 const std::function<double(std::size_t muscle, std::size_t frame)>& value);

}  // namespace lemmm::formats
