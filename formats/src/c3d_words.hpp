#pragma once
// Private to c3d.cpp: the words of a C3D file in its processor's byte order and float format.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "lemmm/formats/c3d.hpp"

namespace lemmm::formats::c3d_detail {

// Decodes words in the file's byte order and float format ("DEC, Intel, and SGI/MIPS").
class Words {
 public:
  Words(std::string_view bytes, C3dProcessor processor) : b_(reinterpret_cast<const unsigned char*>(bytes.data())), p_(processor) {}

  [[nodiscard]] std::uint16_t u16(std::size_t at) const {
    const unsigned lo = b_[at];
    const unsigned hi = b_[at + 1];
    return static_cast<std::uint16_t>(p_ == C3dProcessor::Mips ? (lo << 8) | hi : (hi << 8) | lo);
  }
  [[nodiscard]] std::int16_t i16(std::size_t at) const { return static_cast<std::int16_t>(u16(at)); }

  // A 32-bit float as a double, exactly. Returns NaN for a DEC reserved operand (sign set, exponent 0).
  [[nodiscard]] double f32(std::size_t at) const {
    if (p_ == C3dProcessor::Dec) return decF(at);
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const std::size_t k = p_ == C3dProcessor::Mips ? i : 3 - i;  // most significant byte first
      bits = (bits << 8) | b_[at + k];
    }
    return static_cast<double>(std::bit_cast<float>(bits));
  }

 private:
  // VAX F-floating, as DEC machines stored it: two little-endian 16-bit words, the first holding the sign
  // (bit 15), an excess-128 exponent (bits 14-7) and the fraction's 7 high bits, the second its 16 low bits.
  // The value is 0.1fff...f (binary, hidden leading 1) * 2^(exponent - 128): sign-magnitude, like IEEE, with
  // an exponent bias 2 higher (the user guide's "Floating-point" says negative DEC values are a 2's
  // complement; the hardware format is sign-magnitude, and that is what is decoded here). An exponent of
  // 0 is zero whatever the fraction if the sign is clear, and a reserved operand if it is set.
  [[nodiscard]] double decF(std::size_t at) const {
    const std::uint32_t high = static_cast<std::uint32_t>(b_[at]) | (static_cast<std::uint32_t>(b_[at + 1]) << 8);
    const std::uint32_t low = static_cast<std::uint32_t>(b_[at + 2]) | (static_cast<std::uint32_t>(b_[at + 3]) << 8);
    const std::uint32_t bits = (high << 16) | low;
    const bool negative = (bits >> 31) != 0;
    const int exponent = static_cast<int>((bits >> 23) & 0xffu);
    const std::uint32_t fraction = bits & 0x7fffffu;
    if (exponent == 0) return negative ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    // 24-bit significand 1fff...f times 2^(exponent - 128 - 24): exact in a double.
    const double magnitude = std::ldexp(static_cast<double>(fraction | 0x800000u), exponent - 152);
    return negative ? -magnitude : magnitude;
  }

  const unsigned char* b_;
  C3dProcessor p_;
};

}  // namespace lemmm::formats::c3d_detail
