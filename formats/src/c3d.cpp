// readC3d: the header, the parameter section and the analog samples of a C3D file (c3d.hpp). Section
// names in the comments are those of the C3D.ORG user guide, "The C3D File Format".
#include "lemmm/formats/c3d.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <cstdio>
#include <optional>
#include <string>

#include "c3d_words.hpp"

namespace lemmm::formats {

const C3dParameter* C3dGroup::find(std::string_view parameter) const {
  for (const C3dParameter& p : parameters)
    if (p.name == parameter) return &p;
  return nullptr;
}

const C3dGroup* C3dFile::group(std::string_view name) const {
  for (const C3dGroup& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

const C3dParameter* C3dFile::parameter(std::string_view group_name, std::string_view name) const {
  const C3dGroup* g = group(group_name);
  return g ? g->find(name) : nullptr;
}

namespace {

using c3d_detail::Words;

constexpr std::size_t kBlockBytes = 512;  // "C3D file description": every section starts on a 512-byte block

std::string trimmed(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\0' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\0' || s[e - 1] == '\t')) --e;
  return std::string(s.substr(b, e - b));
}

// A number in a message: integers as integers, other values with up to 9 significant digits.
std::string show(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

class C3dReader {
 public:
  C3dReader(std::string_view bytes, const std::string& part) : bytes_(bytes), part_(part), words_(bytes, C3dProcessor::Intel) {}

  C3dFile read() {
    readHeaderStart();
    readParameters();
    layout();
    readAnalog();
    return std::move(f_);
  }

 private:
  [[noreturn]] void fail(std::string message) const { throw FormatError(part_, 0, 0, std::move(message)); }
  // `at` is 0-based; messages count bytes from 1, like a hex editor's "offset + 1".
  [[noreturn]] void failAt(std::size_t at, const std::string& message) const { fail("byte " + std::to_string(at + 1) + ": " + message); }

  // "The Header Section": the first block. Its first byte points to the parameter section, whose header
  // gives the processor type that every other word of the header needs ("Parameter header").
  void readHeaderStart() {
    if (bytes_.size() < kBlockBytes) fail("the file has " + std::to_string(bytes_.size()) + " bytes, shorter than the 512-byte C3D header");
    if (bytes_.size() > kMaxC3dBytes) fail("the file is larger than " + std::to_string(kMaxC3dBytes) + " bytes");
    const auto* b = reinterpret_cast<const unsigned char*>(bytes_.data());
    // Byte 2 is 0x50 ('P') for the 3D point storage format, the only one the guide defines.
    if (b[1] != 0x50) failAt(1, "the second byte is " + std::to_string(b[1]) + ", not 80 (0x50): this is not a C3D file");
    param_block_ = b[0];
    if (param_block_ == 0) failAt(0, "the parameter section's block number is 0 (blocks count from 1)");
    param_start_ = (param_block_ - 1) * kBlockBytes;
    if (param_start_ + 4 > bytes_.size())
      failAt(0, "the parameter section starts at block " + std::to_string(param_block_) + " (byte " + std::to_string(param_start_ + 1) +
                    "), beyond the end of the file (" + std::to_string(bytes_.size()) + " bytes)");
    const unsigned type = b[param_start_ + 3];
    if (type < 84 || type > 86)
      failAt(param_start_ + 3, "processor type " + std::to_string(type) + " in the parameter header: must be 84 (Intel), 85 (DEC) or 86 (MIPS/SGI)");
    f_.processor = static_cast<C3dProcessor>(type);
    words_ = Words(bytes_, f_.processor);
    header_points_ = words_.u16(2);
    header_analog_words_ = words_.u16(4);
    header_first_frame_ = words_.u16(6);
    header_samples_per_frame_ = words_.u16(18);
  }

  // "C3D Groups and Parameters": records follow the 4-byte parameter header, each linked to the next by
  // a byte offset counted from the offset word itself; a zero offset or a zero name length ends them.
  // Records may come in any order (a parameter before its group), so they are matched by group ID at the
  // end. Records must stay inside the file and move forwards (a loop would never end).
  void readParameters() {
    struct Pending {
      int group_id;
      C3dParameter p;
      std::size_t at;
    };
    std::vector<Pending> pending;
    std::size_t at = param_start_ + 4;
    const std::size_t n = bytes_.size();
    while (true) {
      if (at + 2 > n) failAt(at, "the parameter records run off the end of the file (no terminating record)");
      const auto name_length_byte = static_cast<std::int8_t>(bytes_[at]);
      const auto id = static_cast<std::int8_t>(bytes_[at + 1]);
      const bool locked = name_length_byte < 0;
      const std::size_t name_length = static_cast<std::size_t>(std::abs(static_cast<int>(name_length_byte)));
      if (name_length == 0) break;  // "Notes for programmers - Parameters and Groups": the end of the records
      const std::size_t offset_at = at + 2 + name_length;
      if (offset_at + 2 > n) failAt(at, "the parameter record runs off the end of the file");
      std::string name(bytes_.substr(at + 2, name_length));
      const std::string record_name = name;
      const std::int16_t offset = words_.i16(offset_at);
      if (offset < 0) failAt(offset_at, "the record of " + name + " points backwards to the next one (offset " + std::to_string(offset) + ")");
      const std::size_t next = offset == 0 ? 0 : offset_at + static_cast<std::size_t>(offset);
      // Where the record's own content must end: the next record, or the file's end for the last one.
      const std::size_t limit = next == 0 ? n : std::min(next, n);
      if (next != 0 && next < offset_at + 2)
        failAt(offset_at, "the record of " + name + " points into itself (offset " + std::to_string(offset) + ")");
      std::size_t p = offset_at + 2;
      if (id < 0) {
        C3dGroup g;
        g.name = std::move(name);
        g.id = -static_cast<int>(id);
        g.description = readDescription(p, limit, g.name);
        for (const C3dGroup& other : f_.groups) {
          if (other.id == g.id) failAt(at, "group " + g.name + " has the ID " + std::to_string(g.id) + " of group " + other.name);
          if (other.name == g.name) failAt(at, "group " + g.name + " is given twice");
        }
        f_.groups.push_back(std::move(g));
      } else if (id > 0) {
        C3dParameter prm;
        prm.name = std::move(name);
        prm.locked = locked;
        readParameterValue(prm, p, limit, at);
        pending.push_back({id, std::move(prm), at});
      } else {
        failAt(at + 1, "the record of " + name + " has group ID 0 (groups are numbered from 1)");
      }
      if (next == 0) break;
      if (next >= n) failAt(offset_at, "the record of " + record_name + " points beyond the end of the file to the next one");
      at = next;
    }
    // Parameters of a group that is not in the file are dropped: nothing can name them.
    for (Pending& q : pending) {
      for (C3dGroup& g : f_.groups) {
        if (g.id != q.group_id) continue;
        if (g.find(q.p.name)) failAt(q.at, g.name + ":" + q.p.name + " is given twice");
        g.parameters.push_back(std::move(q.p));
        break;
      }
    }
  }

  std::string readDescription(std::size_t& p, std::size_t limit, const std::string& name) const {
    if (p + 1 > limit) failAt(p, "the description of " + name + " runs past its record");
    const std::size_t length = static_cast<unsigned char>(bytes_[p]);
    if (p + 1 + length > limit) failAt(p, "the description of " + name + " runs past its record");
    std::string d(bytes_.substr(p + 1, length));
    p += 1 + length;
    return d;
  }

  // "Parameter Format": the element type (-1, 1, 2, 4), the dimension count (0-7), the dimensions (bytes),
  // the data, then the description.
  void readParameterValue(C3dParameter& prm, std::size_t p, std::size_t limit, std::size_t record) const {
    if (p + 2 > limit) failAt(record, "the parameter " + prm.name + " runs past its record");
    prm.type = static_cast<std::int8_t>(bytes_[p]);
    if (prm.type != -1 && prm.type != 1 && prm.type != 2 && prm.type != 4)
      failAt(p, "the parameter " + prm.name + " has element type " + std::to_string(prm.type) + ": must be -1, 1, 2 or 4");
    const std::size_t dims = static_cast<unsigned char>(bytes_[p + 1]);
    if (dims > 7) failAt(p + 1, "the parameter " + prm.name + " has " + std::to_string(dims) + " dimensions, at most 7");
    p += 2;
    if (p + dims > limit) failAt(p, "the dimensions of " + prm.name + " run past its record");
    std::size_t count = 1;
    for (std::size_t i = 0; i < dims; ++i) {
      prm.dimensions.push_back(static_cast<unsigned char>(bytes_[p + i]));
      count *= prm.dimensions.back();  // at most 255^7 < 2^56: no overflow
    }
    p += dims;
    const std::size_t element = prm.type < 0 ? 1 : static_cast<std::size_t>(prm.type);
    if (count > limit || p + count * element > limit)
      failAt(p, "the data of " + prm.name + " (" + std::to_string(count) + " elements of " + std::to_string(element) + " bytes) run past its record");
    if (prm.type == -1) {
      // A character array: the first dimension is the length of each string, the others count them
      // ("Parameter Arrays"); a length of 0 gives that many empty strings (task.c3d's EVENT:SUBJECTS
      // is [0, 16]).
      if (dims <= 1) {
        prm.strings.push_back(trimmed(bytes_.substr(p, count)));
      } else {
        const std::size_t length = prm.dimensions[0];
        std::size_t strings = 1;
        for (std::size_t i = 1; i < dims; ++i) strings *= prm.dimensions[i];
        // Strings of length 0 take no bytes, so the file does not bound their count (up to 255^6): one
        // dimension's worth is allowed.
        if (length == 0 && strings > 255)
          failAt(p, "the character array " + prm.name + " has " + std::to_string(strings) + " strings of 0 characters (at most 255)");
        for (std::size_t k = 0; k < strings; ++k) prm.strings.push_back(trimmed(bytes_.substr(p + k * length, length)));
      }
    } else {
      prm.numbers.reserve(count);
      for (std::size_t i = 0; i < count; ++i) {
        const std::size_t q = p + i * element;
        if (prm.type == 1) prm.numbers.push_back(static_cast<double>(static_cast<unsigned char>(bytes_[q])));
        if (prm.type == 2) prm.numbers.push_back(static_cast<double>(words_.i16(q)));
        if (prm.type == 4) prm.numbers.push_back(words_.f32(q));
      }
    }
    p += count * element;
    prm.description = readDescription(p, limit, prm.name);
  }

  // A required parameter ("Required Parameters").
  // `scalar`: its first value is used, so it must have one.
  const C3dParameter& required(std::string_view group, std::string_view name, bool scalar = true) const {
    const C3dParameter* p = f_.parameter(group, name);
    if (!p) fail("the required parameter " + std::string(group) + ":" + std::string(name) + " is missing");
    if (p->type == -1) fail(std::string(group) + ":" + std::string(name) + " holds characters, it must hold numbers");
    if (scalar && p->numbers.empty()) fail(std::string(group) + ":" + std::string(name) + " has no value");
    return *p;
  }

  // A count stored as a 16-bit integer, read as unsigned ("The C3D frame count", "ANALOG:USED"), or as a
  // float or a byte.
  std::size_t count(const C3dParameter& p, std::string_view group) const {
    const double v = p.numbers.front();
    const std::string name = std::string(group) + ":" + p.name;
    if (p.type == 2 && v < 0) return static_cast<std::size_t>(v + 65536.0);
    if (!(v >= 0) || v != std::floor(v) || v > 4294967295.0) fail(name + " is " + show(v) + ", not a count");
    return static_cast<std::size_t>(v);
  }

  double rate(const C3dParameter& p, std::string_view group) const {
    const double v = p.numbers.front();
    if (!std::isfinite(v) || v <= 0) fail(std::string(group) + ":" + p.name + " is " + show(v) + " Hz: a rate must be positive");
    return v;
  }

  // The frame layout from the POINT and ANALOG groups, checked against the header and the file's size.
  void layout() {
    f_.points = count(required("POINT", "USED"), "POINT");
    const double scale = required("POINT", "SCALE").numbers.front();
    if (!std::isfinite(scale)) fail("POINT:SCALE is " + show(scale) + ", not a number");
    f_.float_storage = scale < 0;  // "3D Data - Floating-point Format": a negative POINT:SCALE
    f_.point_rate_Hz = rate(required("POINT", "RATE"), "POINT");
    const std::size_t data_start = count(required("POINT", "DATA_START"), "POINT");
    frames();

    const C3dParameter* used = f_.parameter("ANALOG", "USED");
    channels_ = used && !used->numbers.empty() ? count(*used, "ANALOG") : 0;
    if (channels_ > 0) {
      f_.analog_rate_Hz = rate(required("ANALOG", "RATE"), "ANALOG");
      // "ANALOG:RATE": the analog rate is an integer multiple of POINT:RATE (both are stored as floats, so
      // 599.4 / 59.94 may miss an integer by a rounding error: a relative 1e-6 is accepted).
      const double ratio = f_.analog_rate_Hz / f_.point_rate_Hz;
      const double whole = std::round(ratio);
      if (whole < 1 || std::fabs(ratio - whole) > 1e-6 * whole)
        fail("ANALOG:RATE " + show(f_.analog_rate_Hz) + " Hz is not an integer multiple of POINT:RATE " + show(f_.point_rate_Hz) + " Hz");
      if (whole > 65535) fail("ANALOG:RATE / POINT:RATE is " + show(whole) + " analog samples per frame, more than 65535");
      f_.analog_samples_per_frame = static_cast<std::size_t>(whole);
    }
    // The header's copies must agree, or the frame layout is ambiguous ("Header Record function"): header
    // word 2 is the point count, word 3 the analog words per frame (channels * samples per frame, which a
    // 16-bit word cannot hold past 65535), word 10 the analog samples per frame (0 or anything without
    // analog channels).
    if (header_points_ != (f_.points & 0xffffu))
      failAt(2, "the header says " + std::to_string(header_points_) + " points per frame, POINT:USED " + std::to_string(f_.points));
    const std::size_t analog_words = channels_ * f_.analog_samples_per_frame;
    if (analog_words <= 65535 && header_analog_words_ != analog_words)
      failAt(4, "the header says " + std::to_string(header_analog_words_) + " analog words per frame, ANALOG:USED * ANALOG:RATE / POINT:RATE " +
                    std::to_string(analog_words) + " (" + std::to_string(channels_) + " channels, " + std::to_string(f_.analog_samples_per_frame) +
                    " samples per frame)");
    if (channels_ > 0 && header_samples_per_frame_ != f_.analog_samples_per_frame)
      failAt(18, "the header says " + std::to_string(header_samples_per_frame_) + " analog samples per frame, ANALOG:RATE / POINT:RATE " +
                     std::to_string(f_.analog_samples_per_frame));

    // "POINT:DATA_START": the first block of the data section, after the parameter section.
    if (data_start <= param_block_)
      fail("POINT:DATA_START is block " + std::to_string(data_start) + ", not after the parameter section (block " + std::to_string(param_block_) +
           ")");
    data_at_ = (data_start - 1) * kBlockBytes;
    if (data_at_ > bytes_.size())
      fail("POINT:DATA_START is block " + std::to_string(data_start) + " (byte " + std::to_string(data_at_ + 1) + "), beyond the end of the file (" +
           std::to_string(bytes_.size()) + " bytes)");
    word_bytes_ = f_.float_storage ? 4 : 2;
    // Each frame: POINT:USED points of 4 words, then the analog samples ("Analog Data Storage").
    frame_words_ = 4 * f_.points + analog_words;
    const std::size_t available = bytes_.size() - data_at_;
    const std::size_t frame_bytes = frame_words_ * word_bytes_;
    if (frame_bytes > 0 && f_.frames > available / frame_bytes) {
      const std::size_t whole_frames = available / frame_bytes;
      fail("the data section holds " + std::to_string(whole_frames) + " whole frames of " + std::to_string(frame_bytes) + " bytes (" +
           std::to_string(f_.points) + " points, " + std::to_string(channels_) + " analog channels * " + std::to_string(f_.analog_samples_per_frame) +
           " samples) from byte " + std::to_string(data_at_ + 1) + ", but the file declares " + std::to_string(f_.frames) + " frames");
    }
  }

  // "The C3D frame count": POINT:FRAMES, unless POINT:LONG_FRAMES (a float, C-Motion) or the TRIAL group's
  // ACTUAL_START_FIELD and ACTUAL_END_FIELD (two 16-bit words each, least significant first, Vicon) give
  // more than 65535. The first frame is header word 4, or TRIAL:ACTUAL_START_FIELD. The guide's
  // "TRIAL:ACTUAL_START_FIELD" writes the high word's weight as 65535; it is 65536 (Figure 46's 177 =
  // 0x00B1, 0x0000 does not tell them apart; a 32-bit value does).
  void frames() {
    f_.frames = count(required("POINT", "FRAMES"), "POINT");
    f_.first_frame = header_first_frame_;
    const C3dParameter* start = f_.parameter("TRIAL", "ACTUAL_START_FIELD");
    const C3dParameter* end = f_.parameter("TRIAL", "ACTUAL_END_FIELD");
    const auto field = [&](const C3dParameter& p) -> std::optional<std::size_t> {
      if (p.type != 2 || p.numbers.size() != 2) return std::nullopt;
      const auto word = [](double v) { return static_cast<std::size_t>(v < 0 ? v + 65536.0 : v); };
      return word(p.numbers[0]) + (word(p.numbers[1]) << 16);
    };
    const C3dParameter* long_frames = f_.parameter("POINT", "LONG_FRAMES");
    if (long_frames && !long_frames->numbers.empty()) {
      const std::size_t n = count(*long_frames, "POINT");
      if (f_.frames == 65535 || n == f_.frames) f_.frames = n;
    }
    if (start && end) {
      const std::optional<std::size_t> first = field(*start);
      const std::optional<std::size_t> last = field(*end);
      if (first && last && *last >= *first) {
        f_.first_frame = *first;
        if (f_.frames == 65535 && *last - *first + 1 > 65535) f_.frames = *last - *first + 1;
      }
    }
  }

  // Per-channel values of ANALOG:<name>, <name>2, <name>3, ... as one array ("Additional Analog Parameters").
  std::vector<const C3dParameter*> series(std::string_view name) const {
    std::vector<const C3dParameter*> out;
    const C3dGroup* g = f_.group("ANALOG");
    if (!g) return out;
    for (int i = 1;; ++i) {
      const C3dParameter* p = g->find(i == 1 ? std::string(name) : std::string(name) + std::to_string(i));
      if (!p) break;
      out.push_back(p);
    }
    return out;
  }

  std::vector<double> numbers(std::string_view name) const {
    std::vector<double> out;
    for (const C3dParameter* p : series(name)) {
      if (p->type == -1) fail("ANALOG:" + p->name + " holds characters, it must hold numbers");
      out.insert(out.end(), p->numbers.begin(), p->numbers.end());
    }
    return out;
  }

  std::vector<std::string> strings(std::string_view name) const {
    std::vector<std::string> out;
    for (const C3dParameter* p : series(name)) {
      if (p->type != -1) fail("ANALOG:" + p->name + " holds numbers, it must hold characters");
      out.insert(out.end(), p->strings.begin(), p->strings.end());
    }
    return out;
  }

  void readAnalog() {
    if (channels_ == 0) return;
    (void)required("ANALOG", "SCALE", false);
    (void)required("ANALOG", "OFFSET", false);
    f_.analog_gen_scale = required("ANALOG", "GEN_SCALE").numbers.front();
    if (!std::isfinite(f_.analog_gen_scale)) fail("ANALOG:GEN_SCALE is " + show(f_.analog_gen_scale) + ", not a number");
    const std::vector<double> scales = numbers("SCALE");
    std::vector<double> offsets = numbers("OFFSET");
    if (scales.size() < channels_)
      fail("ANALOG:SCALE has " + std::to_string(scales.size()) + " values for the " + std::to_string(channels_) + " channels of ANALOG:USED");
    if (offsets.size() < channels_)
      fail("ANALOG:OFFSET has " + std::to_string(offsets.size()) + " values for the " + std::to_string(channels_) + " channels of ANALOG:USED");
    // "ANALOG:FORMAT": SIGNED (the default) or UNSIGNED; with UNSIGNED, integer samples and the integer
    // offsets are unsigned 16-bit values ("Notes for programmers - Integer Analog Data").
    bool unsigned_data = false;
    if (const C3dParameter* format = f_.parameter("ANALOG", "FORMAT")) {
      const std::string value = format->type == -1 && !format->strings.empty() ? format->strings.front() : "";
      if (value == "UNSIGNED") {
        unsigned_data = true;
      } else if (value != "SIGNED") {
        fail("ANALOG:FORMAT is \"" + value + "\": must be SIGNED or UNSIGNED");
      }
    }
    if (unsigned_data && !series("OFFSET").empty() && series("OFFSET").front()->type == 2)
      for (double& o : offsets)
        if (o < 0) o += 65536.0;
    const std::vector<std::string> labels = strings("LABELS");
    const std::vector<std::string> units = strings("UNITS");
    f_.analog.resize(channels_);
    for (std::size_t c = 0; c < channels_; ++c) {
      C3dAnalogChannel& ch = f_.analog[c];
      ch.label = c < labels.size() && !labels[c].empty() ? labels[c] : "channel " + std::to_string(c + 1);
      ch.unit = c < units.size() ? units[c] : "";
      ch.rate_Hz = f_.analog_rate_Hz;
      ch.scale = scales[c];
      ch.offset = offsets[c];
      if (!std::isfinite(ch.scale)) fail("ANALOG:SCALE of channel " + std::to_string(c + 1) + " (" + ch.label + ") is " + show(ch.scale));
      if (!std::isfinite(ch.offset)) fail("ANALOG:OFFSET of channel " + std::to_string(c + 1) + " (" + ch.label + ") is " + show(ch.offset));
      ch.samples.resize(f_.frames * f_.analog_samples_per_frame);
    }
    decode(unsigned_data);
  }

  // The hot loop: frame by frame, skip the points, then sample by sample, channel by channel.
  void decode(bool unsigned_data) {
    const std::size_t spf = f_.analog_samples_per_frame;
    const std::size_t frame_bytes = frame_words_ * word_bytes_;
    const std::size_t point_bytes = 4 * f_.points * word_bytes_;
    std::vector<double> factor(channels_);
    std::vector<double> offset(channels_);
    for (std::size_t c = 0; c < channels_; ++c) {
      factor[c] = f_.analog[c].scale;
      offset[c] = f_.analog[c].offset;
    }
    const double gen = f_.analog_gen_scale;
    for (std::size_t frame = 0; frame < f_.frames; ++frame) {
      std::size_t at = data_at_ + frame * frame_bytes + point_bytes;
      for (std::size_t s = 0; s < spf; ++s) {
        const std::size_t k = frame * spf + s;
        for (std::size_t c = 0; c < channels_; ++c, at += word_bytes_) {
          double raw = 0.0;
          if (word_bytes_ == 4) {
            raw = words_.f32(at);
            if (!std::isfinite(raw))
              failAt(at, "analog sample " + std::to_string(k + 1) + " of channel " + std::to_string(c + 1) + " (" + f_.analog[c].label + ", frame " +
                             std::to_string(f_.first_frame + frame) + ") is not a finite number");
          } else {
            raw = unsigned_data ? static_cast<double>(words_.u16(at)) : static_cast<double>(words_.i16(at));
          }
          f_.analog[c].samples[k] = (raw - offset[c]) * factor[c] * gen;
        }
      }
    }
  }

  std::string_view bytes_;
  const std::string& part_;
  Words words_;
  C3dFile f_;
  std::size_t param_block_ = 0;
  std::size_t param_start_ = 0;
  std::size_t header_points_ = 0;
  std::size_t header_analog_words_ = 0;
  std::size_t header_first_frame_ = 0;
  std::size_t header_samples_per_frame_ = 0;
  std::size_t channels_ = 0;
  std::size_t data_at_ = 0;
  std::size_t word_bytes_ = 2;
  std::size_t frame_words_ = 0;
};

}  // namespace

C3dFile readC3d(std::string_view bytes, const std::string& part) { return C3dReader(bytes, part).read(); }

}  // namespace lemmm::formats
