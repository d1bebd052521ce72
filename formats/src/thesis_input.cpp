// The thesis' input file (thesis.hpp): Subroutine Input's READ statements (Appendix F, seed lines
// 1362-1376) and their formats I4, F6.4, 3F13.8, F13.8 (lines 1378-1382), as Appendix H prints the file.
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "lemmm/formats/thesis.hpp"
#include "text.hpp"

namespace lemmm::formats {
namespace {

constexpr std::string_view kPart = "thesis";

// The blocks in the order Subroutine Input reads them, with their fields per line and FORTRAN format.
struct Block {
  std::string_view name;
  std::size_t fields;
  std::string_view format;
};
enum BlockIndex : std::size_t { kTime, kHipAng, kKneeAng, kAnkAng, kHipVel, kKneeVel, kAnkVel, kHipMom, kKneeMom, kAnkMom };
constexpr std::array<Block, 10> kBlocks = {{{"time", 1, "F6.4"},
                                            {"hip angles", 3, "3F13.8"},
                                            {"knee angle", 1, "F13.8"},
                                            {"ankle film angles", 3, "3F13.8"},
                                            {"hip angular velocities", 3, "3F13.8"},
                                            {"knee angular velocity", 1, "F13.8"},
                                            {"ankle film angular velocities", 3, "3F13.8"},
                                            {"hip torques", 3, "3F13.8"},
                                            {"knee torque", 1, "F13.8"},
                                            {"ankle torques", 3, "3F13.8"}}};

// Where each block's columns go in a Trial. Angles and rates: hip theta1..3, knee theta4, ankle film
// angles D/PFlex (negated: printed plantarflexion-positive), Inv/Eversion, MTP. Torques: hip X, Y, Z are
// adduction, rotation, flexion (Section 4.1.2); the ankle's D/PFlex and Inv/Eversion as printed, its MTP
// torque has no place in a Trial.
struct Slot {
  std::size_t coord;  // kNumCoords: dropped
  double sign;
};
constexpr std::array<Slot, 3> kHipAngleSlots = {{{kHipFlexion, 1.0}, {kHipAdduction, 1.0}, {kHipRotation, 1.0}}};
constexpr std::array<Slot, 3> kAnkleAngleSlots = {{{kAnkleAngle, -1.0}, {kSubtalarAngle, 1.0}, {kMtpAngle, 1.0}}};
constexpr std::array<Slot, 3> kHipTorqueSlots = {{{kHipAdduction, 1.0}, {kHipRotation, 1.0}, {kHipFlexion, 1.0}}};
constexpr std::array<Slot, 3> kAnkleTorqueSlots = {{{kAnkleAngle, 1.0}, {kSubtalarAngle, 1.0}, {kNumCoords, 1.0}}};
constexpr std::array<Slot, 1> kKneeSlot = {{{kKneeAngle, 1.0}}};

[[noreturn]] void fail(std::size_t line, std::size_t column, std::string message) {
  throw FormatError(std::string(kPart), line, column, std::move(message));
}

// A line without its comment ("/*" to the end).
std::string_view uncommented(std::string_view line) {
  const std::size_t c = line.find("/*");
  return c == std::string_view::npos ? line : line.substr(0, c);
}

double parseField(std::string_view field, std::size_t line, std::size_t column) {
  std::string buffer;
  std::string_view number = field;
  if (field.find_first_of("dD") != std::string_view::npos) {
    buffer.assign(field);
    for (char& c : buffer)
      if (c == 'd' || c == 'D') c = 'e';
    number = buffer;
  }
  double v = 0.0;
  const detail::NumberStatus status = detail::parseDouble(number, v);
  if (status != detail::NumberStatus::Ok) fail(line, column, detail::numberProblem(field, status));
  if (field.find('.') == std::string_view::npos)
    fail(line, column, detail::quoted(field) + " has no decimal point: the thesis' F-format READ would scale it by 10^-d");
  return v;
}

std::size_t readCount(detail::LineReader& lines) {
  std::string_view line;
  if (!lines.next(line) || detail::isBlankLine(uncommented(line))) fail(1, 0, "the first line must hold npts, the number of rows (I4)");
  detail::FieldReader fields(uncommented(line));
  std::string_view field;
  fields.next(field);
  long long n = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), n);
  if (ec != std::errc() || ptr != field.data() + field.size() || n < 1 || n > static_cast<long long>(kMaxThesisRows))
    fail(1, 1, "npts " + detail::quoted(field) + " must be a whole number from 1 to " + std::to_string(kMaxThesisRows));
  if (fields.next(field)) fail(1, 2, "the first line holds only npts; " + detail::quoted(field) + " follows it");
  return static_cast<std::size_t>(n);
}

// One block: npts lines of `fields` numbers each, row-major.
std::vector<double> readBlock(detail::LineReader& lines, const Block& b, std::size_t npts) {
  std::vector<double> out;
  out.reserve(npts * b.fields);
  std::string_view line;
  for (std::size_t r = 0; r < npts; ++r) {
    if (!lines.next(line))
      fail(lines.lineNumber() + 1, 0,
           "the file ends in the " + std::string(b.name) + " block, after " + std::to_string(r) + " of its " + std::to_string(npts) + " rows");
    const std::size_t number = lines.lineNumber();
    detail::FieldReader fields(uncommented(line));
    std::string_view field;
    std::size_t count = 0;
    bool more = false;
    while (!more && fields.next(field)) {
      more = count == b.fields;
      if (!more) out.push_back(parseField(field, number, ++count));
    }
    if (count == 0)
      fail(number, 0, "a line without numbers inside the " + std::string(b.name) + " block: the thesis' program would read it as a row of zeros");
    if (count != b.fields || more)
      fail(number, count < b.fields ? count + 1 : b.fields + 1,
           "a line of the " + std::string(b.name) + " block holds " + std::to_string(b.fields) + " number" + (b.fields == 1 ? "" : "s") + " (" +
               std::string(b.format) + "), this one " + (count < b.fields ? std::to_string(count) : "more") + " (its row " + std::to_string(r + 1) +
               " of npts = " + std::to_string(npts) + ": is npts on line 1 the number of frames?)");
  }
  return out;
}

template <std::size_t N>
void scatter(const std::vector<double>& block, const std::array<Slot, N>& slots, std::size_t npts,
             std::array<std::vector<double>, kNumCoords>& into) {
  for (std::size_t k = 0; k < N; ++k) {
    if (slots[k].coord >= into.size()) continue;
    auto& v = into[slots[k].coord];
    v.resize(npts);
    for (std::size_t r = 0; r < npts; ++r) v[r] = slots[k].sign * block[r * N + k];
  }
}

}  // namespace

Trial readThesisInput(std::string_view text) {
  detail::LineReader lines(text);
  const std::size_t npts = readCount(lines);
  std::array<std::vector<double>, kBlocks.size()> blocks;
  for (std::size_t b = 0; b < kBlocks.size(); ++b) blocks[b] = readBlock(lines, kBlocks[b], npts);
  std::string_view line;
  while (lines.next(line))
    if (!detail::isBlankLine(uncommented(line)))
      fail(lines.lineNumber(), 0, "text after the last block (the file's npts is " + std::to_string(npts) + ")");

  Trial t;
  t.foot_angles = FootAngles::Film;
  t.time_s = blocks[kTime];
  for (std::size_t r = 1; r < npts; ++r)
    if (!(t.time_s[r] > t.time_s[r - 1]))
      fail(2 + r, 1, "time " + detail::shortest(t.time_s[r]) + " is not greater than the previous row's " + detail::shortest(t.time_s[r - 1]));
  scatter(blocks[kHipAng], kHipAngleSlots, npts, t.coordinates_rad);
  scatter(blocks[kKneeAng], kKneeSlot, npts, t.coordinates_rad);
  scatter(blocks[kAnkAng], kAnkleAngleSlots, npts, t.coordinates_rad);
  scatter(blocks[kHipVel], kHipAngleSlots, npts, t.speeds_rad_s);
  scatter(blocks[kKneeVel], kKneeSlot, npts, t.speeds_rad_s);
  scatter(blocks[kAnkVel], kAnkleAngleSlots, npts, t.speeds_rad_s);
  std::array<std::vector<double>, kNumCoords> torques;
  scatter(blocks[kHipMom], kHipTorqueSlots, npts, torques);
  scatter(blocks[kKneeMom], kKneeSlot, npts, torques);
  scatter(blocks[kAnkMom], kAnkleTorqueSlots, npts, torques);
  for (std::size_t c = 0; c < kNumTorqueCoords; ++c) t.torques_Nm[c] = std::move(torques[c]);
  return t;
}

namespace {

// A number for a FORTRAN F field: shortest round-trip digits, fixed notation when it is not absurdly
// long, always with a decimal point.
std::string fortranNumber(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (r.ec != std::errc()) r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find('.') == std::string::npos) {
    const std::size_t e = s.find('e');
    s.insert(e == std::string::npos ? s.size() : e, ".0");
  }
  return s;
}

// Right-justified in `width` columns when it fits with `gap` blanks to spare, else after one blank.
void appendField(std::string& out, const std::string& text, std::size_t width, std::size_t gap) {
  const std::size_t w = text.size() + gap <= width ? width : text.size() + 1;
  out.append(w - text.size(), ' ');
  out += text;
}

template <std::size_t N>
void appendBlock(std::string& out, const std::array<Slot, N>& slots, const std::array<const std::vector<double>*, kNumCoords>& from, std::size_t n) {
  for (std::size_t r = 0; r < n; ++r) {
    for (const Slot& s : slots) {
      const std::vector<double>* v = s.coord < from.size() ? from[s.coord] : nullptr;
      const double x = v && !v->empty() ? s.sign * (*v)[r] : 0.0;
      appendField(out, fortranNumber(x), 13, 1);
    }
    out += '\n';
  }
}

[[noreturn]] void refuse(const std::string& why) { throw std::invalid_argument("writeThesisInput: " + why); }

template <std::size_t N>
std::array<const std::vector<double>*, kNumCoords> checked(const std::array<std::vector<double>, N>& series, std::size_t n, std::string_view what,
                                                           bool required) {
  std::array<const std::vector<double>*, kNumCoords> out{};
  for (std::size_t c = 0; c < N; ++c) {
    const std::string name = std::string(what) + "." + std::string(kCoordIds[c]);
    if (series[c].empty() && required) refuse(name + " is not given: the thesis' file has no way to leave it out");
    if (!series[c].empty() && series[c].size() != n)
      refuse(name + " has " + std::to_string(series[c].size()) + " values for " + std::to_string(n) + " times");
    for (double x : series[c])
      if (!std::isfinite(x)) refuse(name + " holds a non-finite number");
    out[c] = &series[c];
  }
  return out;
}

}  // namespace

std::string writeThesisInput(const Trial& t) {
  const std::size_t n = t.time_s.size();
  if (t.foot_angles != FootAngles::Film) refuse("the thesis' file holds film foot angles (FootAngles::Film)");
  if (n == 0) refuse("the trial has no frames");
  for (std::size_t r = 0; r < n; ++r)
    if (!std::isfinite(t.time_s[r]) || (r > 0 && !(t.time_s[r] > t.time_s[r - 1]))) refuse("time must be finite and strictly increasing");
  const auto q = checked(t.coordinates_rad, n, "coordinates", false);
  const auto qdot = checked(t.speeds_rad_s, n, "speeds", true);
  const auto tau = checked(t.torques_Nm, n, "torques", true);
  std::string out;
  out.reserve(64 + n * 400);
  appendField(out, std::to_string(n), 4, 0);
  out += '\n';
  for (double x : t.time_s) {
    appendField(out, fortranNumber(x), 6, 0);
    out += '\n';
  }
  appendBlock(out, kHipAngleSlots, q, n);
  appendBlock(out, kKneeSlot, q, n);
  appendBlock(out, kAnkleAngleSlots, q, n);
  appendBlock(out, kHipAngleSlots, qdot, n);
  appendBlock(out, kKneeSlot, qdot, n);
  appendBlock(out, kAnkleAngleSlots, qdot, n);
  appendBlock(out, kHipTorqueSlots, tau, n);
  appendBlock(out, kKneeSlot, tau, n);
  appendBlock(out, kAnkleTorqueSlots, tau, n);
  return out;
}

}  // namespace lemmm::formats
