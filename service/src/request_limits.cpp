#include "lemmm/service/request_limits.hpp"

#include <array>
#include <charconv>

namespace lemmm::service {
namespace {
constexpr std::array<RequestBound, 5> kBounds = {bounds::kCriterionExponent, bounds::kReserveOptimalTorque_Nm, bounds::kScaleFactor,
                                                 bounds::kSubjectHeight_m, bounds::kSubjectMass_kg};
}  // namespace

std::span<const RequestBound> requestBounds() noexcept { return kBounds; }

std::string boundText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, r.ptr);
}

}  // namespace lemmm::service
