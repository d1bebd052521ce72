// readC3d (formats/src/c3d.cpp): small C3D files written here, in every storage variant (Intel, DEC,
// MIPS; integer and float; one and several analog samples per frame; with 3D points to skip), whose
// decoded values are known exactly; the real task.c3d of ../shared/data/trials/c3d/ against an independent
// decode (tests/data/c3d/decode_c3d.py); then every refusal with its message.
#include "lemmm/formats/c3d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "formats_fixtures.hpp"

namespace lemmm::formats {
namespace {

using test::expectFormatError;
using test::readFixture;

// ---- A small C3D writer, from the user guide's layout (independent of the reader's code). ----

struct Param {
  std::string group;
  std::string name;
  int type = 2;  // -1 characters, 1 bytes, 2 integers, 4 floats
  std::vector<int> dims;
  std::vector<double> numbers;
  std::vector<std::string> strings;  // type -1: padded to dims[0]
};

struct Spec {
  C3dProcessor processor = C3dProcessor::Intel;
  bool floats = false;
  std::size_t points = 2;
  std::size_t frames = 3;
  std::size_t first_frame = 1;
  double point_rate = 100.0;
  std::size_t spf = 1;  // analog samples per frame
  std::vector<std::string> labels{"EMG1", "Fz1"};
  std::vector<std::string> units{"V", "N"};
  std::vector<double> scale{0.5, -0.25};
  std::vector<double> offset{10, -4};
  double gen_scale = 2.0;
  std::vector<std::vector<double>> raw;  // per channel, frames * spf stored values
};

class Bytes {
 public:
  explicit Bytes(C3dProcessor p) : p_(p) {}
  void u8(int v) { s_.push_back(static_cast<char>(static_cast<unsigned char>(v & 0xff))); }
  void w16(int v) {
    const auto u = static_cast<std::uint16_t>(v);
    if (p_ == C3dProcessor::Mips) {
      u8(u >> 8);
      u8(u & 0xff);
    } else {
      u8(u & 0xff);
      u8(u >> 8);
    }
  }
  void f32(double value) {
    const auto f = static_cast<float>(value);
    std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
    if (p_ == C3dProcessor::Dec) {
      // VAX F: the IEEE bits with an exponent 2 higher (normal numbers only; 0 is all zeros), stored as
      // two little-endian words, the sign/exponent word first.
      if (f == 0.0f) {
        bits = 0;
      } else if (!std::isfinite(f)) {
        bits = 0x80000000u;  // a reserved operand
      } else {
        bits += 2u << 23;
      }
      w16(static_cast<int>(bits >> 16));
      w16(static_cast<int>(bits & 0xffff));
      return;
    }
    for (int i = 0; i < 4; ++i) {
      const int shift = p_ == C3dProcessor::Mips ? 24 - 8 * i : 8 * i;
      u8(static_cast<int>((bits >> shift) & 0xff));
    }
  }
  void text(const std::string& t) { s_ += t; }
  void pad(std::size_t to) { s_.resize(to, '\0'); }
  std::string& str() { return s_; }

 private:
  C3dProcessor p_;
  std::string s_;
};

std::vector<Param> standardParams(const Spec& s) {
  const auto channels = static_cast<double>(s.labels.size());
  std::vector<Param> ps;
  ps.push_back({"POINT", "USED", 2, {}, {static_cast<double>(s.points)}, {}});
  ps.push_back({"POINT", "SCALE", 4, {}, {s.floats ? -0.1 : 0.1}, {}});
  ps.push_back({"POINT", "RATE", 4, {}, {s.point_rate}, {}});
  ps.push_back({"POINT", "DATA_START", 2, {}, {0}, {}});  // set by write()
  ps.push_back({"POINT", "FRAMES", 2, {}, {static_cast<double>(s.frames)}, {}});
  ps.push_back({"ANALOG", "USED", 2, {}, {channels}, {}});
  ps.push_back({"ANALOG", "RATE", 4, {}, {s.point_rate * static_cast<double>(s.spf)}, {}});
  ps.push_back({"ANALOG", "GEN_SCALE", 4, {}, {s.gen_scale}, {}});
  ps.push_back({"ANALOG", "SCALE", 4, {static_cast<int>(s.scale.size())}, s.scale, {}});
  ps.push_back({"ANALOG", "OFFSET", 2, {static_cast<int>(s.offset.size())}, s.offset, {}});
  ps.push_back({"ANALOG", "LABELS", -1, {8, static_cast<int>(s.labels.size())}, {}, s.labels});
  ps.push_back({"ANALOG", "UNITS", -1, {4, static_cast<int>(s.units.size())}, {}, s.units});
  return ps;
}

Param* findParam(std::vector<Param>& ps, const std::string& group, const std::string& name) {
  for (Param& p : ps)
    if (p.group == group && p.name == name) return &p;
  return nullptr;
}

void removeParam(std::vector<Param>& ps, const std::string& group, const std::string& name) {
  std::erase_if(ps, [&](const Param& p) { return p.group == group && p.name == name; });
}

// The stored raw values of the standard two channels: integers, or quarters in a float file (exact in
// every float format), different for every sample and channel.
std::vector<std::vector<double>> rawValues(const Spec& s) {
  std::vector<std::vector<double>> raw(s.labels.size());
  for (std::size_t c = 0; c < raw.size(); ++c)
    for (std::size_t k = 0; k < s.frames * s.spf; ++k) {
      const double v = static_cast<double>(k) * (c == 0 ? 3.0 : -7.0) + (c == 0 ? 100.0 : 20.0);
      raw[c].push_back(s.floats ? v + 0.25 : v);
    }
  return raw;
}

// Writes the file: header (block 1), parameters (from block 2; the POINT group has ID 1, ANALOG 2, the
// others 3, 4, ... in order of first use), data. `header_analog_words` < 0: computed.
std::string write(const Spec& s, std::vector<Param> ps, long header_analog_words = -1, long header_points = -1) {
  std::vector<std::string> groups{"POINT", "ANALOG"};
  for (const Param& p : ps)
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  const auto records = [&](int data_start) {
    if (Param* d = findParam(ps, "POINT", "DATA_START")) d->numbers = {static_cast<double>(data_start)};
    Bytes b(s.processor);
    b.u8(1);
    b.u8(0x50);
    b.u8(0);  // block count, set below
    b.u8(static_cast<int>(s.processor));
    for (std::size_t g = 0; g < groups.size(); ++g) {
      b.u8(static_cast<int>(groups[g].size()));
      b.u8(-static_cast<int>(g + 1));
      b.text(groups[g]);
      const std::string description = "group " + groups[g];
      b.w16(static_cast<int>(2 + 1 + description.size()));
      b.u8(static_cast<int>(description.size()));
      b.text(description);
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Param& p = ps[i];
      const int id = static_cast<int>(std::find(groups.begin(), groups.end(), p.group) - groups.begin()) + 1;
      b.u8(static_cast<int>(p.name.size()));
      b.u8(id);
      b.text(p.name);
      Bytes body(s.processor);
      body.u8(p.type);
      body.u8(static_cast<int>(p.dims.size()));
      for (int d : p.dims) body.u8(d);
      if (p.type == -1) {
        for (const std::string& t : p.strings) body.text(t + std::string(static_cast<std::size_t>(p.dims[0]) - t.size(), ' '));
      } else {
        for (double v : p.numbers) {
          if (p.type == 1) body.u8(static_cast<int>(v));
          if (p.type == 2) body.w16(static_cast<int>(v));
          if (p.type == 4) body.f32(v);
        }
      }
      body.u8(0);  // no description
      const bool last = i + 1 == ps.size();
      b.w16(last ? 0 : static_cast<int>(2 + body.str().size()));
      b.text(body.str());
    }
    const std::size_t blocks = (b.str().size() + 511) / 512;
    b.str()[2] = static_cast<char>(blocks);
    b.pad(blocks * 512);
    return b.str();
  };
  std::string params = records(2);
  const int data_start = 2 + static_cast<int>(params.size() / 512);
  params = records(data_start);

  Bytes h(s.processor);
  h.u8(2);
  h.u8(0x50);
  const std::size_t channels = s.raw.size();
  h.w16(static_cast<int>(header_points >= 0 ? static_cast<std::size_t>(header_points) : s.points));
  h.w16(static_cast<int>(header_analog_words >= 0 ? static_cast<std::size_t>(header_analog_words) : channels * s.spf));
  h.w16(static_cast<int>(s.first_frame));
  h.w16(static_cast<int>(std::min<std::size_t>(s.first_frame + s.frames - 1, 65535)));
  h.w16(10);
  h.f32(s.floats ? -0.1 : 0.1);
  h.w16(data_start);
  h.w16(static_cast<int>(s.spf));
  h.f32(s.point_rate);
  h.pad(512);

  Bytes d(s.processor);
  for (std::size_t f = 0; f < s.frames; ++f) {
    for (std::size_t p = 0; p < s.points; ++p)
      for (int w = 0; w < 4; ++w) {
        const double v = 1000.0 + static_cast<double>(f * 10 + p) + w;  // points: nonsense for the analog reader
        if (s.floats) d.f32(v + 0.5);
        if (!s.floats) d.w16(static_cast<int>(v));
      }
    for (std::size_t k = 0; k < s.spf; ++k)
      for (std::size_t c = 0; c < channels; ++c) {
        const double v = s.raw[c][f * s.spf + k];
        if (s.floats) d.f32(v);
        if (!s.floats) d.w16(static_cast<int>(v));
      }
  }
  return h.str() + params + d.str();
}

Spec standardSpec(C3dProcessor processor, bool floats, std::size_t spf) {
  Spec s;
  s.processor = processor;
  s.floats = floats;
  s.spf = spf;
  s.raw = rawValues(s);
  return s;
}

std::string standardFile(const Spec& s) { return write(s, standardParams(s)); }

// ---- Every storage variant ----

class C3dVariants : public ::testing::TestWithParam<std::tuple<C3dProcessor, bool, std::size_t>> {};

TEST_P(C3dVariants, ReturnsTheStoredSamplesScaledExactly) {
  const auto [processor, floats, spf] = GetParam();
  const Spec s = standardSpec(processor, floats, spf);
  const C3dFile f = readC3d(standardFile(s), "emg");
  EXPECT_EQ(f.processor, processor);
  EXPECT_EQ(f.float_storage, floats);
  EXPECT_EQ(f.point_rate_Hz, 100.0);
  EXPECT_EQ(f.frames, 3u);
  EXPECT_EQ(f.first_frame, 1u);
  EXPECT_EQ(f.points, 2u);
  EXPECT_EQ(f.analog_samples_per_frame, spf);
  EXPECT_EQ(f.analog_rate_Hz, 100.0 * static_cast<double>(spf));
  EXPECT_EQ(f.analog_gen_scale, 2.0);
  ASSERT_EQ(f.analog.size(), 2u);
  EXPECT_EQ(f.analog[0].label, "EMG1");
  EXPECT_EQ(f.analog[0].unit, "V");
  EXPECT_EQ(f.analog[1].label, "Fz1");
  EXPECT_EQ(f.analog[1].unit, "N");
  EXPECT_EQ(f.analog[0].scale, 0.5);
  EXPECT_EQ(f.analog[1].offset, -4.0);
  const double frac = floats ? 0.25 : 0.0;
  for (std::size_t k = 0; k < 3 * spf; ++k) {
    const double kk = static_cast<double>(k);
    // (raw - offset) * scale * gen_scale with raw = 100 + 3k (+ 0.25), offset 10, scale 0.5, gen 2:
    EXPECT_EQ(f.analog[0].samples.at(k), 90.0 + 3.0 * kk + frac) << k;
    // raw = 20 - 7k (+ 0.25), offset -4, scale -0.25, gen 2: -(24 - 7k + frac) / 2
    EXPECT_EQ(f.analog[1].samples.at(k), -(24.0 - 7.0 * kk + frac) / 2.0) << k;
  }
  EXPECT_EQ(f.analog[0].samples.size(), 3 * spf);
  EXPECT_EQ(f.analog[0].rate_Hz, 100.0 * static_cast<double>(spf));
  // The parameters as read.
  const C3dParameter* labels = f.parameter("ANALOG", "LABELS");
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->type, -1);
  EXPECT_EQ(labels->dimensions, (std::vector<std::size_t>{8, 2}));
  EXPECT_EQ(labels->strings, (std::vector<std::string>{"EMG1", "Fz1"}));
  ASSERT_NE(f.parameter("POINT", "SCALE"), nullptr);
  EXPECT_EQ(f.parameter("POINT", "SCALE")->numbers, (std::vector<double>{static_cast<double>(floats ? -0.1f : 0.1f)}));
  ASSERT_NE(f.group("ANALOG"), nullptr);
  EXPECT_EQ(f.group("ANALOG")->description, "group ANALOG");
  EXPECT_EQ(f.group("ANALOG")->id, 2);
}

INSTANTIATE_TEST_SUITE_P(C3d, C3dVariants,
                         ::testing::Combine(::testing::Values(C3dProcessor::Intel, C3dProcessor::Dec, C3dProcessor::Mips), ::testing::Bool(),
                                            ::testing::Values(std::size_t{1}, std::size_t{4})),
                         [](const auto& variant) {
                           const C3dProcessor p = std::get<0>(variant.param);
                           const std::string name = p == C3dProcessor::Intel ? "Intel" : p == C3dProcessor::Dec ? "Dec" : "Mips";
                           return name + (std::get<1>(variant.param) ? "Float" : "Integer") + std::to_string(std::get<2>(variant.param)) + "PerFrame";
                         });

// DEC floats decoded from byte patterns written by hand (VAX F: 1.0 is the words 0x4080 0x0000), not by
// the test's writer.
TEST(C3d, DecodesVaxFloatsFromTheirBytes) {
  Spec s = standardSpec(C3dProcessor::Dec, true, 1);
  std::string bytes = standardFile(s);
  const C3dFile f0 = readC3d(bytes, "emg");
  // The first analog word of frame 1 is after the header, the parameter blocks and 2 points of 4 floats.
  const std::size_t at = (static_cast<std::size_t>(f0.parameter("POINT", "DATA_START")->numbers[0]) - 1) * 512 + 2 * 4 * 4;
  const auto put = [&](std::size_t where, std::initializer_list<int> b) {
    std::size_t i = where;
    for (int v : b) bytes[i++] = static_cast<char>(v);
  };
  put(at, {0x80, 0x40, 0x00, 0x00});      // 1.0
  put(at + 4, {0x80, 0xC0, 0x00, 0x00});  // -1.0 (sign bit set: sign-magnitude)
  const std::size_t next = at + (2 * 4 + 2) * 4;
  put(next, {0x20, 0x41, 0x00, 0x00});      // 0x4120: exponent 130, fraction 0.1010... = 0.625 * 4 = 2.5
  put(next + 4, {0x00, 0x00, 0x00, 0x00});  // 0
  const C3dFile f = readC3d(bytes, "emg");
  EXPECT_EQ(f.analog[0].samples[0], (1.0 - 10.0) * 0.5 * 2.0);
  EXPECT_EQ(f.analog[1].samples[0], (-1.0 + 4.0) * -0.25 * 2.0);
  EXPECT_EQ(f.analog[0].samples[1], (2.5 - 10.0) * 0.5 * 2.0);
  EXPECT_EQ(f.analog[1].samples[1], (0.0 + 4.0) * -0.25 * 2.0);
  // The smallest and largest VAX F magnitudes are doubles exactly: 0.5 * 2^-127 and (1 - 2^-24) * 2^127.
  put(next, {0x80, 0x00, 0x00, 0x00});
  put(next + 4, {0xFF, 0x7F, 0xFF, 0xFF});
  const C3dFile g = readC3d(bytes, "emg");
  EXPECT_EQ(g.analog[0].samples[1], (std::ldexp(1.0, -128) - 10.0) * 0.5 * 2.0);
  EXPECT_EQ(g.analog[1].samples[1], (std::ldexp(1.0 - std::ldexp(1.0, -24), 127) + 4.0) * -0.25 * 2.0);
}

TEST(C3d, ReadsMoreThan255ChannelsFromLabels2Scale2Offset2Units2) {
  Spec s;
  s.points = 1;
  s.frames = 2;
  s.labels.clear();
  s.units.clear();
  s.scale.clear();
  s.offset.clear();
  for (std::size_t c = 0; c < 300; ++c) {
    s.labels.push_back("A" + std::to_string(c + 1));
    s.units.push_back(c < 255 ? "V" : "mV");
    s.scale.push_back(c < 255 ? 1.0 : 0.5);
    s.offset.push_back(static_cast<double>(c));
    s.raw.push_back({static_cast<double>(2 * c), static_cast<double>(2 * c + 1)});
  }
  s.gen_scale = 1.0;
  std::vector<Param> ps = standardParams(s);
  const auto split = [&](const std::string& name) {
    Param& p = *findParam(ps, "ANALOG", name);
    Param second = p;
    second.name = name + "2";
    if (p.type == -1) {
      second.strings.assign(p.strings.begin() + 255, p.strings.end());
      p.strings.resize(255);
      p.dims[1] = 255;
      second.dims[1] = 45;
    } else {
      second.numbers.assign(p.numbers.begin() + 255, p.numbers.end());
      p.numbers.resize(255);
      p.dims[0] = 255;
      second.dims[0] = 45;
    }
    ps.push_back(second);
  };
  for (const char* name : {"LABELS", "UNITS", "SCALE", "OFFSET"}) split(name);
  const C3dFile f = readC3d(write(s, ps), "emg");
  ASSERT_EQ(f.analog.size(), 300u);
  EXPECT_EQ(f.analog[254].label, "A255");
  EXPECT_EQ(f.analog[254].unit, "V");
  EXPECT_EQ(f.analog[254].samples, (std::vector<double>{254.0, 255.0}));
  EXPECT_EQ(f.analog[255].label, "A256");
  EXPECT_EQ(f.analog[255].unit, "mV");
  EXPECT_EQ(f.analog[255].samples, (std::vector<double>{127.5, 128.0}));  // (510 - 255) * 0.5, (511 - 255) * 0.5
  EXPECT_EQ(f.analog[299].label, "A300");
  EXPECT_EQ(f.analog[299].samples, (std::vector<double>{149.5, 150.0}));
}

TEST(C3d, UnsignedFormatReadsSamplesAndOffsetsAsUnsigned) {
  Spec s = standardSpec(C3dProcessor::Intel, false, 1);
  s.labels = {"EMG"};
  s.units = {"V"};
  s.scale = {0.125};
  s.offset = {-32768};  // stored as 0x8000: 32768 unsigned
  s.gen_scale = 1.0;
  s.raw = {{40000 - 65536, 32768 - 65536, 0}};  // 40000, 32768, 0 as unsigned words
  std::vector<Param> ps = standardParams(s);
  ps.push_back({"ANALOG", "FORMAT", -1, {8}, {}, {"UNSIGNED"}});
  const C3dFile f = readC3d(write(s, ps), "emg");
  EXPECT_EQ(f.analog[0].offset, 32768.0);
  EXPECT_EQ(f.analog[0].samples, (std::vector<double>{(40000.0 - 32768.0) * 0.125, 0.0, -32768.0 * 0.125}));
  // SIGNED, the default, reads the same words as signed.
  ps.back().strings = {"SIGNED"};
  const C3dFile g = readC3d(write(s, ps), "emg");
  EXPECT_EQ(g.analog[0].samples, (std::vector<double>{(40000.0 - 65536.0 + 32768.0) * 0.125, 0.0, 32768.0 * 0.125}));
}

TEST(C3d, NamesUnlabelledChannelsByNumberAndReadsFilesWithoutAnalog) {
  Spec s = standardSpec(C3dProcessor::Intel, false, 2);
  std::vector<Param> ps = standardParams(s);
  findParam(ps, "ANALOG", "LABELS")->strings = {"EMG1"};
  findParam(ps, "ANALOG", "LABELS")->dims = {8, 1};
  removeParam(ps, "ANALOG", "UNITS");
  const C3dFile f = readC3d(write(s, ps), "emg");
  ASSERT_EQ(f.analog.size(), 2u);
  EXPECT_EQ(f.analog[0].label, "EMG1");
  EXPECT_EQ(f.analog[1].label, "channel 2");
  EXPECT_EQ(f.analog[1].unit, "");

  Spec none = standardSpec(C3dProcessor::Mips, true, 1);
  none.raw.clear();
  none.labels.clear();
  std::vector<Param> np = standardParams(none);
  findParam(np, "ANALOG", "USED")->numbers = {0};
  const C3dFile g = readC3d(write(none, np), "emg");
  EXPECT_TRUE(g.analog.empty());
  EXPECT_EQ(g.analog_samples_per_frame, 0u);
  EXPECT_EQ(g.frames, 3u);
}

TEST(C3d, ReadsMoreThan65535FramesFromTheTrialGroup) {
  Spec s;
  s.points = 0;
  s.frames = 70000;
  s.first_frame = 1;
  s.labels = {"EMG"};
  s.units = {"V"};
  s.scale = {1.0};
  s.offset = {0};
  s.gen_scale = 1.0;
  s.raw.assign(1, {});
  for (std::size_t k = 0; k < s.frames; ++k) s.raw[0].push_back(static_cast<double>(k % 30000));
  std::vector<Param> ps = standardParams(s);
  findParam(ps, "POINT", "FRAMES")->numbers = {65535 - 65536};  // 65535, stored as a signed word
  ps.push_back({"TRIAL", "ACTUAL_START_FIELD", 2, {2}, {5, 0}, {}});
  ps.push_back({"TRIAL", "ACTUAL_END_FIELD", 2, {2}, {(70004 % 65536), 1}, {}});  // 70004 = 4468 + 65536
  const C3dFile f = readC3d(write(s, ps), "emg");
  EXPECT_EQ(f.frames, 70000u);
  EXPECT_EQ(f.first_frame, 5u);
  ASSERT_EQ(f.analog[0].samples.size(), 70000u);
  EXPECT_EQ(f.analog[0].samples[69999], static_cast<double>(69999 % 30000));
}

// ---- task.c3d (../shared/data/trials/c3d/; 2.5 MB, so it is read in place, not copied) ----

std::string sharedFile(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(LEMMM_SHARED_DIR) / relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(C3d, ReadsTaskC3d) {
  const std::string bytes = sharedFile("data/trials/c3d/task.c3d");
  if (bytes.empty()) GTEST_SKIP() << "no " << LEMMM_SHARED_DIR << "/data/trials/c3d/task.c3d";
  const C3dFile f = readC3d(bytes, "emg");
  EXPECT_EQ(f.processor, C3dProcessor::Intel);
  EXPECT_TRUE(f.float_storage);
  EXPECT_EQ(f.point_rate_Hz, 100.0);
  EXPECT_EQ(f.frames, 364u);
  EXPECT_EQ(f.first_frame, 153u);
  EXPECT_EQ(f.points, 332u);
  EXPECT_EQ(f.analog_rate_Hz, 1000.0);
  EXPECT_EQ(f.analog_samples_per_frame, 10u);
  ASSERT_EQ(f.analog.size(), 38u);
  std::vector<std::string> labels;
  std::vector<std::string> units;
  for (const C3dAnalogChannel& c : f.analog) {
    labels.push_back(c.label);
    units.push_back(c.unit);
    EXPECT_EQ(c.rate_Hz, 1000.0);
    EXPECT_EQ(c.samples.size(), 3640u);
  }
  std::vector<std::string> expected{"Fx1", "Fy1", "Fz1", "Mx1", "My1", "Mz1", "Fx2", "Fy2", "Fz2", "Mx2", "My2", "Mz2"};
  for (int i = 1; i <= 16; ++i) expected.push_back("Pin " + std::to_string(i));
  for (const char* m : {"R_RF", "R_ST", "R_TA", "R_GL", "R_PE", "L_RF", "L_ST", "L_TA", "L_GL", "L_PE"}) expected.emplace_back(m);
  EXPECT_EQ(labels, expected);
  // EVENT:SUBJECTS, a character array of dimensions [0, 16]: sixteen empty strings (one per event).
  const C3dParameter* subjects = f.parameter("EVENT", "SUBJECTS");
  ASSERT_NE(subjects, nullptr);
  EXPECT_EQ(subjects->dimensions, (std::vector<std::size_t>{0, 16}));
  EXPECT_EQ(subjects->strings, std::vector<std::string>(16));
  ASSERT_NE(f.parameter("ANALOG", "FORMAT"), nullptr);
  EXPECT_EQ(f.parameter("ANALOG", "FORMAT")->strings, (std::vector<std::string>{"SIGNED"}));

  // The independent decode: tests/data/c3d/task_c3d_decoded.txt, written by decode_c3d.py. Its lines are
  // "label <i> <label>", "unit <i> <unit>", "rate <point Hz> <analog Hz>", "frames <first> <count>" and
  // "sample <channel> <index> <value>", 0-based, values in Python's repr (the shortest text of the double).
  std::istringstream fixture(readFixture("c3d/task_c3d_decoded.txt"));
  std::string line;
  std::size_t samples = 0;
  while (std::getline(fixture, line)) {
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    if (kind == "sample") {
      std::size_t c = 0;
      std::size_t k = 0;
      std::string value;
      in >> c >> k >> value;
      ASSERT_LT(c, f.analog.size());
      ASSERT_LT(k, f.analog[c].samples.size());
      EXPECT_EQ(f.analog[c].samples[k], std::stod(value)) << f.analog[c].label << " sample " << k;
      ++samples;
    } else if (kind == "label" || kind == "unit") {
      std::size_t c = 0;
      in >> c;
      std::string rest;
      std::getline(in, rest);
      if (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
      ASSERT_LT(c, f.analog.size());
      EXPECT_EQ(kind == "label" ? f.analog[c].label : f.analog[c].unit, rest) << kind << " " << c;
    } else if (kind == "rate") {
      double point = 0;
      double analog = 0;
      in >> point >> analog;
      EXPECT_EQ(f.point_rate_Hz, point);
      EXPECT_EQ(f.analog_rate_Hz, analog);
    } else if (kind == "frames") {
      std::size_t first = 0;
      std::size_t count = 0;
      in >> first >> count;
      EXPECT_EQ(f.first_frame, first);
      EXPECT_EQ(f.frames, count);
    }
  }
  EXPECT_GE(samples, 100u);
}

// ---- Refusals ----

std::string standard() { return standardFile(standardSpec(C3dProcessor::Intel, false, 2)); }

void expectRefused(const std::string& bytes, const std::string& words) {
  expectFormatError([&] { (void)readC3d(bytes, "emg"); }, "emg", 0, 0, words);
}

// The variants below change one parameter of the standard file.
std::string withParams(const std::function<void(std::vector<Param>&)>& change, bool floats = false) {
  const Spec s = standardSpec(C3dProcessor::Intel, floats, 2);
  std::vector<Param> ps = standardParams(s);
  change(ps);
  return write(s, ps);
}

TEST(C3dRefuses, AFileShorterThanItsHeader) {
  expectRefused(standard().substr(0, 100), "the file has 100 bytes, shorter than the 512-byte C3D header");
  expectRefused("", "the file has 0 bytes, shorter than the 512-byte C3D header");
}

TEST(C3dRefuses, AFileThatIsNotC3d) {
  std::string b = standard();
  b[1] = 'Q';
  expectRefused(b, "byte 2: the second byte is 81, not 80 (0x50): this is not a C3D file");
}

TEST(C3dRefuses, AParameterBlockPointerBeyondTheFile) {
  std::string b = standard();
  b[0] = static_cast<char>(200);
  expectRefused(
      b, "byte 1: the parameter section starts at block 200 (byte 101889), beyond the end of the file (" + std::to_string(b.size()) + " bytes)");
  b[0] = 0;
  expectRefused(b, "byte 1: the parameter section's block number is 0 (blocks count from 1)");
}

TEST(C3dRefuses, AnUnknownProcessorType) {
  std::string b = standard();
  b[512 + 3] = 83;
  expectRefused(b, "byte 516: processor type 83 in the parameter header: must be 84 (Intel), 85 (DEC) or 86 (MIPS/SGI)");
}

TEST(C3dRefuses, ParameterRecordsRunningOffTheEnd) {
  const std::string b = standard();
  const std::size_t at = b.find("GEN_SCALE");
  ASSERT_NE(at, std::string::npos);
  expectRefused(b.substr(0, at + 3), "byte " + std::to_string(at - 1) + ": the parameter record runs off the end of the file");
  // A record whose data run past the next record: ANALOG:SCALE's two floats claimed as 200.
  std::string c = b;
  const std::size_t scale = c.find("SCALE", c.find("GEN_SCALE") + 9);
  ASSERT_NE(scale, std::string::npos);
  c[scale + 5 + 2 + 2] = static_cast<char>(200);  // past the offset word, the type and the dimension count
  expectRefused(c, "the data of SCALE (200 elements of 4 bytes) run past its record");
  // The chain of records pointing past the file's end, or ending in its last byte with no terminating record.
  expectRefused(b.substr(0, at - 2), "the record of RATE points beyond the end of the file to the next one");
  expectRefused(b.substr(0, at - 1),
                "byte " + std::to_string(at - 1) + ": the parameter records run off the end of the file (no terminating record)");
}

TEST(C3dRefuses, ARecordPointingBackwards) {
  std::string b = standard();
  const std::size_t at = b.find("RATE");
  ASSERT_NE(at, std::string::npos);
  b[at + 4] = static_cast<char>(0xF0);
  b[at + 5] = static_cast<char>(0xFF);  // -16
  expectRefused(b, "byte " + std::to_string(at + 5) + ": the record of RATE points backwards to the next one (offset -16)");
}

TEST(C3dRefuses, AChannelCountBeyondTheData) {
  // ANALOG:USED (and the header) say 3 channels, the data hold frames of 2.
  const Spec s = standardSpec(C3dProcessor::Intel, false, 2);
  std::vector<Param> ps = standardParams(s);
  findParam(ps, "ANALOG", "USED")->numbers = {3};
  findParam(ps, "ANALOG", "SCALE")->numbers = {1, 1, 1};
  findParam(ps, "ANALOG", "SCALE")->dims = {3};
  findParam(ps, "ANALOG", "OFFSET")->numbers = {0, 0, 0};
  findParam(ps, "ANALOG", "OFFSET")->dims = {3};
  expectRefused(write(s, ps, 6),
                "the data section holds 2 whole frames of 28 bytes (2 points, 3 analog channels * 2 samples) from byte 1025, but the file "
                "declares 3 frames");
  // A truncated data section.
  const std::string b = standard();
  expectRefused(b.substr(0, b.size() - 1), "the data section holds 2 whole frames of 24 bytes");
}

TEST(C3dRefuses, AHeaderThatDisagreesWithTheParameters) {
  const Spec s = standardSpec(C3dProcessor::Intel, false, 2);
  expectRefused(write(s, standardParams(s), 5), "byte 5: the header says 5 analog words per frame, ANALOG:USED * ANALOG:RATE / POINT:RATE 4");
  expectRefused(write(s, standardParams(s), -1, 7), "byte 3: the header says 7 points per frame, POINT:USED 2");
}

TEST(C3dRefuses, ZeroOrNegativeRates) {
  expectRefused(withParams([](auto& ps) { findParam(ps, "POINT", "RATE")->numbers = {0}; }), "POINT:RATE is 0 Hz: a rate must be positive");
  expectRefused(withParams([](auto& ps) { findParam(ps, "ANALOG", "RATE")->numbers = {-200}; }), "ANALOG:RATE is -200 Hz: a rate must be positive");
}

TEST(C3dRefuses, AnAnalogRateThatIsNotAMultipleOfThePointRate) {
  expectRefused(withParams([](auto& ps) { findParam(ps, "ANALOG", "RATE")->numbers = {150}; }),
                "ANALOG:RATE 150 Hz is not an integer multiple of POINT:RATE 100 Hz");
  expectRefused(withParams([](auto& ps) { findParam(ps, "ANALOG", "RATE")->numbers = {50}; }),
                "ANALOG:RATE 50 Hz is not an integer multiple of POINT:RATE 100 Hz");
}

TEST(C3dRefuses, MissingRequiredParameters) {
  for (const auto& [group, name] : std::vector<std::pair<std::string, std::string>>{{"POINT", "USED"},
                                                                                    {"POINT", "SCALE"},
                                                                                    {"POINT", "RATE"},
                                                                                    {"POINT", "FRAMES"},
                                                                                    {"ANALOG", "RATE"},
                                                                                    {"ANALOG", "SCALE"},
                                                                                    {"ANALOG", "OFFSET"},
                                                                                    {"ANALOG", "GEN_SCALE"}}) {
    expectRefused(withParams([&](auto& ps) { removeParam(ps, group, name); }), "the required parameter " + group + ":" + name + " is missing");
  }
  // DATA_START is written by the writer: made unreadable by renaming it.
  expectRefused(withParams([](auto& ps) { findParam(ps, "POINT", "DATA_START")->name = "DATA_BEGIN"; }),
                "the required parameter POINT:DATA_START is missing");
}

TEST(C3dRefuses, NanSamplesInFloatFiles) {
  for (C3dProcessor p : {C3dProcessor::Intel, C3dProcessor::Dec, C3dProcessor::Mips}) {
    Spec s = standardSpec(p, true, 2);
    s.raw[1][3] = std::numeric_limits<double>::quiet_NaN();  // frame 2, its second sample
    expectRefused(write(s, standardParams(s)), "analog sample 4 of channel 2 (Fz1, frame 2) is not a finite number");
  }
}

TEST(C3dRefuses, ADataStartBeyondTheFileOrBeforeTheParameters) {
  // POINT:DATA_START is rewritten in the file: its value follows the name, the offset word, type and 0 dims.
  std::string b = standard();
  const std::size_t at = b.find("DATA_START") + 10 + 2 + 2;
  b[at] = static_cast<char>(100);
  expectRefused(b, "POINT:DATA_START is block 100 (byte 50689), beyond the end of the file");
  b[at] = 2;
  expectRefused(b, "POINT:DATA_START is block 2, not after the parameter section (block 2)");
}

TEST(C3dRefuses, ParametersGivenTwiceOrMalformed) {
  expectRefused(withParams([](auto& ps) { ps.push_back({"ANALOG", "SCALE", 4, {2}, {1, 1}, {}}); }), "ANALOG:SCALE is given twice");
  expectRefused(withParams([](auto& ps) {
                  findParam(ps, "ANALOG", "SCALE")->numbers = {1};
                  findParam(ps, "ANALOG", "SCALE")->dims = {1};
                }),
                "ANALOG:SCALE has 1 values for the 2 channels of ANALOG:USED");
  expectRefused(withParams([](auto& ps) {
                  findParam(ps, "ANALOG", "OFFSET")->numbers = {};
                  findParam(ps, "ANALOG", "OFFSET")->dims = {0};
                }),
                "ANALOG:OFFSET has 0 values for the 2 channels of ANALOG:USED");
  expectRefused(withParams([](auto& ps) {
                  ps.push_back({"ANALOG", "FORMAT", -1, {4}, {}, {"BCD"}});
                }),
                "ANALOG:FORMAT is \"BCD\": must be SIGNED or UNSIGNED");
  expectRefused(withParams([](auto& ps) {
                  ps.push_back({"ANALOG", "EMPTY", -1, {0, 255, 2}, {}, {}});
                }),
                "the character array EMPTY has 510 strings of 0 characters (at most 255)");
  expectRefused(withParams([](auto& ps) { findParam(ps, "POINT", "RATE")->type = 3; }),
                "the parameter RATE has element type 3: must be -1, 1, 2 or 4");
  expectRefused(withParams([](auto& ps) { findParam(ps, "ANALOG", "GEN_SCALE")->numbers = {std::numeric_limits<double>::infinity()}; }, true),
                "ANALOG:GEN_SCALE is inf, not a number");
}

}  // namespace
}  // namespace lemmm::formats
