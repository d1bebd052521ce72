// The API's names and units of endpoints and quantities (DESIGN section 6).
#include "lemmm/service/api.hpp"

namespace lemmm::service {
namespace {

struct QuantityInfo {
  std::string_view name;
  std::string_view unit;
};
constexpr std::array<QuantityInfo, kNumQuantities> kQuantities = {{
    {"mt_length", "m"},
    {"mt_shortening_velocity", "m/s"},
    {"moment_arms", "m"},
    {"moment_vectors", "m"},
    {"fiber_length", "m"},
    {"tendon_length", "m"},
    {"tendon_strain", "1"},
    {"pennation_angle", "rad"},
    {"fiber_shortening_velocity", "m/s"},
    {"static_force", "N"},
    {"tendon_force", "N"},
    {"dynamic_force", "N"},
    {"state", "1"},
    {"force", "N"},
    {"activation", "1"},
}};

}  // namespace

Stage endpointStage(Endpoint e) noexcept {
  switch (e) {
    case Endpoint::Geometry: return Stage::Geometry;
    case Endpoint::MuscleState: return Stage::MuscleState;
    case Endpoint::Forces: return Stage::Forces;
  }
  return Stage::Forces;
}

std::string_view quantityName(Quantity q) noexcept { return kQuantities[static_cast<std::size_t>(q)].name; }
std::string_view quantityUnit(Quantity q) noexcept { return kQuantities[static_cast<std::size_t>(q)].unit; }

Stage quantityStage(Quantity q) noexcept {
  if (q <= Quantity::MomentVectors) return Stage::Geometry;
  if (q <= Quantity::State) return Stage::MuscleState;
  return Stage::Forces;
}

std::optional<Quantity> quantityFromName(std::string_view name) noexcept {
  for (std::size_t q = 0; q < kQuantities.size(); ++q)
    if (kQuantities[q].name == name) return static_cast<Quantity>(q);
  return std::nullopt;
}

}  // namespace lemmm::service
