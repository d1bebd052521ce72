// libFuzzer target: the file readers of lemmm_formats on arbitrary bytes. The first byte chooses what the
// rest is: (even) one kinematics Storage file; (odd, not 3 mod 4) a kinematics and a kinetics file, split at
// the first NUL byte; (3 mod 4) a thesis input file. Only FormatError may escape a reader (anything else,
// a crash, a hang or a sanitizer report is a finding). On success the invariants below must hold, and
// what was read must write and read back to the same doubles, bit for bit (unless it repeats a column
// name, which writeStorage refuses).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string_view>

#include "lemmm/formats/storage.hpp"
#include "lemmm/formats/thesis.hpp"
#include "lemmm/formats/trial_assembly.hpp"

namespace {

using namespace lemmm::formats;

void check(bool ok) {
  if (!ok) std::abort();
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

void checkTable(const StorageTable& t) {
  check(!t.columns.empty() && t.columns.front() == "time" && t.columns.size() <= kMaxStorageColumns);
  check(t.rows >= 1 && t.rows <= kMaxStorageRows && t.values.size() == t.rows * t.columns.size());
  // Repeated names are listed, each once, after the column they repeat (which has that name).
  check(std::set<std::string>(t.columns.begin(), t.columns.end()).size() + t.repeated_columns.size() == t.columns.size());
  for (std::size_t i = 0; i < t.repeated_columns.size(); ++i) {
    const RepeatedColumn& r = t.repeated_columns[i];
    check(r.first_index < r.index && r.index < t.columns.size() && t.columns[r.index] == r.name && t.columns[r.first_index] == r.name);
    check(t.columnIndex(r.name) == r.first_index && (i == 0 || t.repeated_columns[i - 1].index < r.index));
  }
  for (double v : t.values) check(std::isfinite(v));
  for (std::size_t r = 1; r < t.rows; ++r) check(t.time(r) > t.time(r - 1));
  check(t.columns_line >= 1);
  // Written and read back: the same table (the four keys the writer writes itself aside). A table with
  // repeated names is read (storage.hpp) but writeStorage refuses to write one: that refusal is checked.
  if (!t.repeated_columns.empty()) {
    try {
      (void)writeStorage(t);
      check(false);
    } catch (const std::invalid_argument&) {
    }
    (void)writeCsv(t);
    return;
  }
  const StorageTable back = readStorage(writeStorage(t), "back");
  check(back.name == t.name && back.notes == t.notes && back.columns == t.columns && back.in_degrees == t.in_degrees);
  check(back.rows == t.rows && sameBits(back.values, t.values));
  (void)writeCsv(t);
}

void checkSeries(const std::vector<double>& s, std::size_t n) {
  check(s.empty() || s.size() == n);
  for (double v : s) check(std::isfinite(v));
}

void checkAssembled(const AssembledTrial& a, const StorageTable& ik) {
  check(a.time_s.size() == ik.rows);
  check(a.sides[0] || a.sides[1]);
  for (Side side : {Side::Right, Side::Left}) {
    const auto& s = a.sides[index(side)];
    if (!s) {
      try {
        (void)toTrial(a, side);
        check(false);
      } catch (const FormatError&) {
      }
      continue;
    }
    for (const auto& q : s->coordinates_rad) checkSeries(q, ik.rows);
    for (const auto& tau : s->torques_Nm) checkSeries(tau, ik.rows);
    const lemmm::Trial t = toTrial(a, side);
    check(t.time_s == a.time_s && t.foot_angles == lemmm::FootAngles::Joint);
  }
}

void storage(std::string_view ik_text, const std::string_view* id_text) {
  StorageTable ik;
  StorageTable id;
  try {
    ik = readStorage(ik_text, "kinematics");
    checkTable(ik);
    if (id_text) {
      id = readStorage(*id_text, "kinetics");
      checkTable(id);
    }
    checkAssembled(assembleTrial(ik, id_text ? &id : nullptr), ik);
  } catch (const FormatError& e) {
    check(!e.part().empty() && std::string_view(e.what()).starts_with(e.part() + ": "));
  }
}

void thesis(std::string_view text) {
  try {
    const lemmm::Trial t = readThesisInput(text);
    const std::size_t n = t.time_s.size();
    check(n >= 1 && t.foot_angles == lemmm::FootAngles::Film);
    for (std::size_t r = 1; r < n; ++r) check(t.time_s[r] > t.time_s[r - 1]);
    const lemmm::Trial back = readThesisInput(writeThesisInput(t));
    check(sameBits(back.time_s, t.time_s));
    for (std::size_t c = 0; c < t.coordinates_rad.size(); ++c) {
      check(t.coordinates_rad[c].size() == n && sameBits(back.coordinates_rad[c], t.coordinates_rad[c]));
      check(sameBits(back.speeds_rad_s[c], t.speeds_rad_s[c]));
    }
    for (std::size_t c = 0; c < t.torques_Nm.size(); ++c) check(sameBits(back.torques_Nm[c], t.torques_Nm[c]));
  } catch (const FormatError& e) {
    check(e.part() == "thesis");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 4 == 3) {
    thesis(rest);
  } else if (data[0] % 2 == 0) {
    storage(rest, nullptr);
  } else {
    const std::size_t nul = rest.find('\0');
    const std::size_t cut = nul == std::string_view::npos ? rest.size() / 2 : nul;
    const std::string_view id = rest.substr(std::min(cut + 1, rest.size()));
    storage(rest.substr(0, cut), &id);
  }
  return 0;
}
