#pragma once
// The bounds a request's numbers are held to, in one table: the decoder checks them and quotes them in its
// messages, and api/openapi.yaml states them as minimum/maximum (tests/unit/service/request_limits_test.cpp
// checks the spec against this table).
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace lemmm::service {

struct RequestBound {
  std::string_view pointer;   // where the request gives the value (JSON pointer; <name> for a key)
  std::string_view schema;    // api/openapi.yaml: components/schemas/<schema>
  std::string_view property;  // the property of that schema that states it ("items" for an array's)
  double min, max;
  bool min_exclusive;  // min itself is refused (exclusiveMinimum)
  [[nodiscard]] constexpr bool contains(double v) const noexcept { return (min_exclusive ? v > min : v >= min) && v <= max; }
};

// The nominal subject's height: 1.8 m (the thesis, seed line 279; Delp 1990). A height is a uniform scale
// factor height / 1.8 m.
inline constexpr double kNominalHeight_m = 1.8;

namespace bounds {
// The criterion's exponent p (Eq. 4.39): 1 (linear, the simplex) to 10 (near min-max).
inline constexpr RequestBound kCriterionExponent{"/options/criterion/exponent", "Criterion", "exponent", 1.0, 10.0, false};
// The reserve actuators' optimal torque, N m.
inline constexpr RequestBound kReserveOptimalTorque_Nm{"/options/reserves/optimal_torque_Nm", "Reserves", "optimal_torque_Nm", 1e-3, 1e4, false};
// A segment's scale factor: outside it a subject is absurd.
inline constexpr RequestBound kScaleFactor{"/subject/scale_factors/<segment>/<k>", "ScaleFactors", "items", 0.5, 2.0, false};
// A height, m: the scale factors' range times the nominal height.
inline constexpr RequestBound kSubjectHeight_m{
    "/subject/height_m", "Subject", "height_m", kScaleFactor.min* kNominalHeight_m, kScaleFactor.max* kNominalHeight_m, false};
// A body mass, kg.
inline constexpr RequestBound kSubjectMass_kg{"/subject/mass_kg", "Subject", "mass_kg", 0.0, 500.0, true};
}  // namespace bounds

// Frames per request by default (lemmm-server --max-frames; 413 above it).
inline constexpr std::size_t kDefaultMaxFrames = 100000;

// Every bound of the table (the spec test walks it).
[[nodiscard]] std::span<const RequestBound> requestBounds() noexcept;

// A bound as messages and the spec write it: the shortest decimal that reads back the same, never in
// exponent form (0.001, 10000, 3.6).
[[nodiscard]] std::string boundText(double v);

}  // namespace lemmm::service
