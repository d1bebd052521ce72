// assembleTrial and toTrial (trial_assembly.hpp): columns by name and side, rows paired by time.
#include "lemmm/formats/trial_assembly.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "lemmm/units.hpp"
#include "text.hpp"

namespace lemmm::formats {
namespace {

constexpr std::string_view kMomentSuffix = "_moment";
constexpr std::array<std::string_view, 2> kSideNames = {"right", "left"};

struct Role {
  Side side = Side::Right;
  std::size_t coord = 0;
  bool suffixed = false;
};

// The leg and coordinate a name gives among the first `count` coordinates: hip_flexion (the right leg),
// hip_flexion_r, hip_flexion_l.
std::optional<Role> coordinateRole(std::string_view name, std::size_t count) {
  const auto within = [count](std::optional<int> c) { return c && static_cast<std::size_t>(*c) < count; };
  if (const auto c = coordIndex(name); within(c)) return Role{Side::Right, static_cast<std::size_t>(*c), false};
  if (const SideSplit k = splitSideSuffix(name); k.side)
    if (const auto c = coordIndex(k.name); within(c)) return Role{*k.side, static_cast<std::size_t>(*c), true};
  return std::nullopt;
}

// Which column of one table feeds each leg's coordinate (or torque): 0 for none.
struct ColumnMap {
  std::array<std::array<std::size_t, kNumCoords>, 2> column{};
  bool suffixed = false;
  std::array<bool, 2> side_named{};
};

// readStorage lists repeated names instead of refusing them (storage.hpp). A repeat of a column the trial
// uses is refused: which of the two OpenSim would take is not documented, and a guess could silently
// give the wrong leg's numbers. A repeat of a column nothing uses is ignored like any other, and its entry
// in `ignored` says which column it repeats, so that the warning listing them names it.
ColumnMap mapColumns(const StorageTable& t, bool moments, std::string_view part, std::vector<std::string>& ignored) {
  ColumnMap m;
  std::vector<const RepeatedColumn*> repeat_of(t.columns.size(), nullptr);
  for (const RepeatedColumn& r : t.repeated_columns)
    if (r.index < repeat_of.size()) repeat_of[r.index] = &r;
  for (std::size_t i = 1; i < t.columns.size(); ++i) {
    const std::string_view name = t.columns[i];
    std::optional<Role> role;
    if (!moments)
      role = coordinateRole(name, kNumCoords);
    else if (name.size() > kMomentSuffix.size() && name.ends_with(kMomentSuffix))
      role = coordinateRole(name.substr(0, name.size() - kMomentSuffix.size()), kNumTorqueCoords);
    const RepeatedColumn* repeat = repeat_of[i];
    if (!role) {
      ignored.push_back(repeat ? std::string(name) + " (column " + std::to_string(i + 1) + ", repeats column " +
                                     std::to_string(repeat->first_index + 1) + ")"
                               : std::string(name));
      continue;
    }
    if (repeat)
      throw FormatError(std::string(part), t.columns_line, i + 1,
                        "column name " + detail::quoted(name) + " repeats column " + std::to_string(repeat->first_index + 1) +
                            ", and lemmm reads it as the " + std::string(kSideNames[index(role->side)]) + " leg's " +
                            std::string(kCoordIds[role->coord]) + (moments ? " moment" : ""));
    std::size_t& slot = m.column[index(role->side)][role->coord];
    if (slot != 0)
      throw FormatError(std::string(part), t.columns_line, i + 1,
                        detail::quoted(name) + " and " + detail::quoted(t.columns[slot]) + " (column " + std::to_string(slot + 1) +
                            ") both give the " + std::string(kSideNames[index(role->side)]) + " leg's " + std::string(kCoordIds[role->coord]) +
                            (moments ? " moment" : "") + " (a name without _r or _l means the right leg)");
    slot = i;
    m.suffixed = m.suffixed || role->suffixed;
    m.side_named[index(role->side)] = true;
  }
  return m;
}

void checkShape(const StorageTable& t, std::string_view part) {
  if (t.columns.empty() || t.columns.front() != "time" || t.rows == 0 || t.values.size() != t.rows * t.columns.size())
    throw std::invalid_argument("assembleTrial: the " + std::string(part) + " table is not a table of readStorage's shape");
}

bool sameFrame(double a, double b) {
  const double scale = std::max({1.0, std::abs(a), std::abs(b)});
  return std::abs(a - b) <= kPairingTolerance_s + 8 * std::numeric_limits<double>::epsilon() * scale;
}

std::string seconds(double t) { return detail::shortest(t) + " s"; }

std::string lineNote(std::string_view what, std::size_t line) {
  return line == 0 ? std::string() : ", " + std::string(what) + " line " + std::to_string(line);
}

// For each kinematics row, the kinetics row of the same frame.
std::vector<std::size_t> pairRows(const StorageTable& kin, const StorageTable& dyn) {
  std::vector<std::size_t> partner(kin.rows);
  std::size_t j = 0;
  std::size_t paired = 0;
  std::optional<std::size_t> first_unpaired;
  for (std::size_t r = 0; r < kin.rows; ++r) {
    const double t = kin.time(r);
    while (j + 1 < dyn.rows && std::abs(dyn.time(j + 1) - t) <= std::abs(dyn.time(j) - t)) ++j;
    partner[r] = j;
    if (sameFrame(dyn.time(j), t))
      ++paired;
    else if (!first_unpaired)
      first_unpaired = r;
  }
  if (paired == 0)
    throw FormatError("kinetics", 0, 0,
                      "no row pairs with a kinematics row: kinetics times " + seconds(dyn.time(0)) + " to " + seconds(dyn.time(dyn.rows - 1)) +
                          ", kinematics times " + seconds(kin.time(0)) + " to " + seconds(kin.time(kin.rows - 1)) +
                          ", none within 1e-4 s of another");
  if (first_unpaired) {
    const std::size_t r = *first_unpaired;
    throw FormatError("kinetics", 0, 0,
                      "no row within 1e-4 s of kinematics time " + seconds(kin.time(r)) + lineNote("kinematics", kin.rowLine(r)) + " (nearest " +
                          seconds(dyn.time(partner[r])) + lineNote("kinetics", dyn.rowLine(partner[r])) + ")");
  }
  return partner;
}

}  // namespace

AssembledTrial assembleTrial(const StorageTable& kinematics, const StorageTable* kinetics) {
  checkShape(kinematics, "kinematics");
  if (kinetics) checkShape(*kinetics, "kinetics");
  AssembledTrial out;
  const ColumnMap q = mapColumns(kinematics, false, "kinematics", out.ignored_columns);
  ColumnMap tau;
  if (kinetics) tau = mapColumns(*kinetics, true, "kinetics", out.ignored_columns);
  out.suffixed = q.suffixed || tau.suffixed;
  if (!q.side_named[0] && !q.side_named[1] && !tau.side_named[0] && !tau.side_named[1])
    throw FormatError("kinematics", kinematics.columns_line, 0,
                      "no column names a coordinate (hip_flexion_r, knee_angle_l, ..., or lemmm's unsuffixed "
                      "hip_flexion, ...) or a torque (<coordinate>_moment)");
  const std::vector<std::size_t> partner =
      kinetics && (tau.side_named[0] || tau.side_named[1]) ? pairRows(kinematics, *kinetics) : std::vector<std::size_t>{};
  const double scale = kinematics.in_degrees ? kRadPerDeg : 1.0;
  out.time_s.resize(kinematics.rows);
  for (std::size_t r = 0; r < kinematics.rows; ++r) out.time_s[r] = kinematics.time(r);
  for (Side s : {Side::Right, Side::Left}) {
    const std::size_t si = index(s);
    if (!q.side_named[si] && !tau.side_named[si]) continue;
    SideSeries& series = out.sides[si].emplace();
    for (std::size_t c = 0; c < kNumCoords; ++c) {
      const std::size_t col = q.column[si][c];
      if (col == 0) continue;
      auto& v = series.coordinates_rad[c];
      v.resize(kinematics.rows);
      for (std::size_t r = 0; r < kinematics.rows; ++r) v[r] = kinematics.at(r, col) * scale;
    }
    for (std::size_t c = 0; c < kNumTorqueCoords; ++c) {
      const std::size_t col = tau.column[si][c];
      if (col == 0) continue;
      auto& v = series.torques_Nm[c];
      v.resize(kinematics.rows);
      for (std::size_t r = 0; r < kinematics.rows; ++r) v[r] = kinetics->at(partner[r], col);
    }
  }
  return out;
}

Trial toTrial(const AssembledTrial& trial, Side side) {
  const auto& series = trial.sides[index(side)];
  if (!series)
    throw FormatError("kinematics", 0, 0,
                      "the files give no column of the " + std::string(kSideNames[index(side)]) + " leg (names ending in " +
                          std::string(sideSuffix(side)) + (side == Side::Right ? ", or unsuffixed)" : ")"));
  Trial t;
  t.time_s = trial.time_s;
  t.foot_angles = FootAngles::Joint;
  for (std::size_t c = 0; c < kNumCoords; ++c) t.coordinates_rad[c] = series->coordinates_rad[c];
  for (std::size_t c = 0; c < kNumTorqueCoords; ++c) t.torques_Nm[c] = series->torques_Nm[c];
  return t;
}

}  // namespace lemmm::formats
