// libFuzzer target: readC3d on arbitrary bytes. Only FormatError may escape (anything else, a crash, a
// hang or a sanitizer report is a finding). On success the layout's invariants below must hold: every
// channel has frames * samples-per-frame finite samples at the analog rate, an integer multiple of the
// point rate, and nothing was read beyond the bytes given (ASan sees that).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "lemmm/formats/c3d.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lemmm::formats;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const C3dFile f = readC3d(bytes, "c3d");
    check(f.processor == C3dProcessor::Intel || f.processor == C3dProcessor::Dec || f.processor == C3dProcessor::Mips);
    check(std::isfinite(f.point_rate_Hz) && f.point_rate_Hz > 0);
    check(f.analog.empty() == (f.analog_samples_per_frame == 0));
    // The data section holds every frame: points of 4 words and the analog words, 2 or 4 bytes each.
    const std::size_t word = f.float_storage ? 4 : 2;
    const std::size_t frame_bytes = (4 * f.points + f.analog.size() * f.analog_samples_per_frame) * word;
    check(frame_bytes == 0 || f.frames <= size / frame_bytes);
    for (const C3dAnalogChannel& c : f.analog) {
      check(!c.label.empty() && c.rate_Hz == f.analog_rate_Hz);
      check(std::fabs(c.rate_Hz / f.point_rate_Hz - static_cast<double>(f.analog_samples_per_frame)) <= 1e-6 * c.rate_Hz / f.point_rate_Hz);
      check(c.samples.size() == f.frames * f.analog_samples_per_frame);
      check(std::isfinite(c.scale) && std::isfinite(c.offset));
      // Raw values, offsets and scales all come from 16-bit integers or 32-bit floats: the products stay finite.
      for (double v : c.samples) check(std::isfinite(v));
    }
    for (const C3dGroup& g : f.groups) {
      check(g.id > 0 && !g.name.empty());
      for (const C3dParameter& p : g.parameters) check(p.type == -1 ? p.numbers.empty() : p.strings.empty());
    }
  } catch (const FormatError& e) {
    check(e.part() == "c3d" && e.line() == 0 && e.column() == 0 && std::string_view(e.what()).starts_with("c3d: "));
  }
  return 0;
}
