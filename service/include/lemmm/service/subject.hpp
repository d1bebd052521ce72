#pragma once
// The subject of a request (issue 13; DESIGN section 6a): OpenSim Scale tool factors per segment, as an
// OpenSim ScaleSet file, as JSON factors, or as a height; and optional strength scaling by mass. Both legs
// use the factors of their own side.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/model_transforms.hpp"
#include "lemmm/trial.hpp"
#include "lemmm/service/problems.hpp"
#include "lemmm/service/request_limits.hpp"

namespace lemmm::service {

struct Subject {
  std::array<SegmentScales, 2> scales;  // by Side (index(Side))
  std::string form;                     // "scale_set", "scale_factors" or "height_m"
  std::optional<double> height_m, mass_kg;
  std::string strength = "none";                        // "none": F_o^M unchanged; "mass": times (mass / nominal)^(2/3)
  std::vector<std::string> ignored_segments;            // segments beyond the model (torso, ground, ...), for a warning
  std::array<std::array<bool, kNumBodies>, 2> given{};  // [side][body]: the subject gave its factors
  std::string key;                                      // the factors as text: the model cache's key (finishSubject)
};

// Factors outside this range are refused as absurd (a 422 at their pointer).
inline constexpr double kMinScaleFactor = bounds::kScaleFactor.min, kMaxScaleFactor = bounds::kScaleFactor.max;
// The nominal subject's mass: 75.16 kg, the sum of the body masses of OpenSim's gait2392 model built on the
// same data as the thesis (../shared/reference). Its height: kNominalHeight_m.
inline constexpr double kNominalMass_kg = 75.16;

// Sets the factors of a gait2392 segment (pelvis, femur_r|l, tibia_r|l, patella_r|l, talus_r|l, calcn_r|l,
// toes_r|l); another name is listed in ignored_segments. `pointer` names the factors in problems.
void setSegmentFactors(Subject& s, std::string_view segment, const Vec3& factors, const std::string& pointer, ProblemList& problems);
// Reads an OpenSim ScaleSet document (OpenSimDocument > ScaleSet > objects > Scale with scales, segment,
// apply; apply=false means factor 1). A malformed document or factor is a problem at `pointer` (with the
// part "subject" and the line when `part` is given).
void readScaleSet(std::string_view xml, const std::string& pointer, const std::string& part, Subject& s, ProblemList& problems);
// After the factors: the patella takes the tibia's factors where the subject gives none, strength scaling,
// and the cache key.
void finishSubject(Subject& s);

}  // namespace lemmm::service
