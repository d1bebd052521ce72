#pragma once
// C3D files: the binary motion-capture files labs export (docs/formats.md, "C3D files"), read from the
// C3D.ORG user guide, "The C3D File Format". A file is a sequence of 512-byte blocks:
//
//   block 1               the header section (12-word header record: parameter block, points, analog
//                         words per frame, first and last frame, scale, data start, samples per frame, rate)
//   block P (header byte 1) the parameter section: a 4-byte parameter header (block count, processor type
//                         84 Intel, 85 DEC, 86 MIPS/SGI) then group and parameter records
//   block POINT:DATA_START the 3D point and analog data section: frame by frame, POINT:USED points of four
//                         words (X, Y, Z, residual/camera word), then ANALOG:RATE / POINT:RATE analog
//                         samples of ANALOG:USED channels each; words are 16-bit integers, or 32-bit floats
//                         when POINT:SCALE is negative
//
// readC3d returns the analog channels in physical units, the frame layout and every parameter as read;
// the 3D points are skipped. Errors are FormatErrors with line 0 and column 0 (a binary file has no lines):
// the message starts with the byte offset of the problem in the file (1-based, "byte 513: ...") or names
// the parameter (GROUP:NAME) it concerns, so what() reads "<part>: byte 513: ..." or "<part>: ANALOG:RATE ...".
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/formats/format_error.hpp"

namespace lemmm::formats {

// Limits of readC3d: past them a file is refused (the data section's size bounds everything else).
inline constexpr std::size_t kMaxC3dBytes = std::size_t{1} << 31;  // 2 GiB

// The processor type of the parameter header (C3D.ORG user guide, "Parameter header"): it sets the byte
// order of every integer and the format of every float in the file.
enum class C3dProcessor : std::uint8_t {
  Intel = 84,  // little-endian integers, IEEE-754 floats
  Dec = 85,    // little-endian integers, VAX F-floating floats
  Mips = 86,   // big-endian integers, big-endian IEEE-754 floats (SGI/MIPS)
};

// One parameter record as stored ("Parameter Format"). Numbers are converted to double exactly (16-bit
// integers are signed as stored, bytes unsigned, floats from the file's float format); a character array
// of dimensions [n, m, ...] is split into its strings of n characters, trailing blanks and NULs removed.
struct C3dParameter {
  std::string name;                     // as stored (upper case in practice)
  int type = 0;                         // bytes per element: -1 characters, 1 bytes, 2 16-bit integers, 4 floats
  std::vector<std::size_t> dimensions;  // empty for a scalar
  std::vector<double> numbers;          // type 1, 2 or 4: every element, first dimension fastest
  std::vector<std::string> strings;     // type -1: one string per column (one for 0 or 1 dimensions)
  std::string description;
  bool locked = false;  // a negative name length ("Locked Parameters")
};

struct C3dGroup {
  std::string name;
  std::string description;
  int id = 0;  // the group ID, positive (stored negative in the group record)
  std::vector<C3dParameter> parameters;

  [[nodiscard]] const C3dParameter* find(std::string_view parameter) const;
};

struct C3dAnalogChannel {
  std::string label;  // ANALOG:LABELS (then LABELS2, ...), trimmed; "channel <n>" (1-based) if unlabelled
  std::string unit;   // ANALOG:UNITS (then UNITS2, ...), trimmed; "" if none is given
  double rate_Hz = 0.0;
  double scale = 1.0;   // ANALOG:SCALE (SCALE2, ...) of the channel
  double offset = 0.0;  // ANALOG:OFFSET (OFFSET2, ...), unsigned when ANALOG:FORMAT is UNSIGNED
  // (raw - offset) * scale * ANALOG:GEN_SCALE, in that order, in double: frames * samples per frame values.
  std::vector<double> samples;
};

struct C3dFile {
  C3dProcessor processor = C3dProcessor::Intel;
  bool float_storage = false;  // POINT:SCALE < 0
  double point_rate_Hz = 0.0;  // POINT:RATE
  std::size_t frames = 0;      // frames stored
  std::size_t first_frame = 1;
  std::size_t points = 0;                    // POINT:USED (skipped)
  std::size_t analog_samples_per_frame = 0;  // ANALOG:RATE / POINT:RATE (0 without analog channels)
  double analog_rate_Hz = 0.0;               // ANALOG:RATE (0 without analog channels)
  double analog_gen_scale = 1.0;             // ANALOG:GEN_SCALE
  std::vector<C3dAnalogChannel> analog;      // ANALOG:USED channels, in storage order
  std::vector<C3dGroup> groups;              // in file order

  [[nodiscard]] const C3dGroup* group(std::string_view name) const;
  [[nodiscard]] const C3dParameter* parameter(std::string_view group, std::string_view name) const;
};

// Reads a C3D file; `part` names it in errors (e.g. "emg"). Refused, with a FormatError (messages in
// docs/formats.md): a file shorter than its header or past kMaxC3dBytes, a header whose second byte is not
// 0x50, a parameter block pointer of 0 or beyond the file, an unknown processor type, parameter records
// running off the end of the file or pointing backwards, a parameter of an unknown type or whose data
// overrun its record, a group or parameter given twice, missing required parameters (POINT:USED,
// POINT:SCALE, POINT:RATE, POINT:DATA_START, POINT:FRAMES; with analog channels ANALOG:RATE, ANALOG:SCALE,
// ANALOG:OFFSET, ANALOG:GEN_SCALE), a header that disagrees with them on the frame layout, a zero,
// negative or non-finite rate, a non-finite scale or offset (a negative scale is legal: force plates use
// them), an analog rate that is not an integer multiple of the point rate,
// a data start before the parameter section, frames or channels beyond the end of the data, fewer
// scales or offsets than channels, an ANALOG:FORMAT other than SIGNED or UNSIGNED, and a NaN, infinite or
// reserved (DEC) analog sample in a float file.
C3dFile readC3d(std::string_view bytes, const std::string& part);

}  // namespace lemmm::formats
