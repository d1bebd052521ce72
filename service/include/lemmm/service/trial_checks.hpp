#pragma once
// A trial as a request gave it (a JSON body or OpenSim files), before validation, and the checks every
// such trial passes, whatever its form: plausibility limits, derivable speeds, the model's coordinate
// ranges. Problems name the offending series in the request's own terms (a JSON pointer, or a file part and
// column).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lemmm/service/api.hpp"

namespace lemmm::service {

struct TrialDraft {
  std::vector<double> time_s;
  std::size_t frames = 0;
  bool time_ok = false;  // time is usable: series lengths and ranges can be checked against it
  bool degrees = false;  // the request gave angles in degrees (for messages)
  FootAngles foot_angles = FootAngles::Joint;
  bool suffixed = false;                                      // OpenSim's _r/_l names
  std::array<bool, 2> present{};                              // by Side
  std::array<Trial, 2> trials;                                // by Side; series in SI (rad, rad/s, N m)
  using Given = std::array<std::array<bool, kNumCoords>, 2>;  // [side][coordinate]
  Given coordinate_given{}, speed_given{}, torque_given{};
  std::array<std::optional<GaitEvents>, 2> events;
};

enum class SeriesBlock : std::uint8_t { Coordinates, Speeds, Torques };
// The pointer of a series (block, coordinate, side), to which "/<frame>" is appended for a value.
using SeriesNamer = std::function<std::string(SeriesBlock, int coord, Side)>;
// JSON bodies: "/coordinates/knee_angle" (unsuffixed) or "/coordinates/knee_angle_l".
struct JsonSeriesNames {
  bool suffixed = false;
  std::string operator()(SeriesBlock block, int coord, Side side) const;
};
// The key of a coordinate in the request's naming: "knee_angle", or "knee_angle_l" when suffixed.
std::string seriesKey(int coord, Side side, bool suffixed);

// Plausibility limits (docs/api.md), derivable speeds and the model's coordinate ranges, for every side
// present. `time` problems point at "/time/<i>".
void checkTrial(const Model& model, TrialDraft& draft, const SeriesNamer& names, ProblemList& problems);

}  // namespace lemmm::service
