#include "lemmm/service/subject.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lemmm/formats/format_error.hpp"
#include "lemmm/formats/scale_set.hpp"

namespace lemmm::service {
namespace {

struct SegmentName {
  std::string_view name;
  Body body;
};
constexpr std::array<SegmentName, 6> kSegments = {{{"femur", Body::Femur},
                                                   {"tibia", Body::Tibia},
                                                   {"patella", Body::Patella},
                                                   {"talus", Body::Talus},
                                                   {"calcn", Body::Calcaneus},
                                                   {"toes", Body::Toes}}};

}  // namespace

void setSegmentFactors(Subject& s, std::string_view segment, const Vec3& f, const std::string& pointer, ProblemList& problems) {
  std::vector<std::pair<Side, Body>> targets;
  if (segment == "pelvis") {
    targets = {{Side::Right, Body::Pelvis}, {Side::Left, Body::Pelvis}};
  } else {
    for (const SegmentName& n : kSegments)
      for (Side side : kSides) {
        if (segment == sideKeyed(n.name, side, true)) targets.push_back({side, n.body});
      }
  }
  if (targets.empty()) {
    s.ignored_segments.emplace_back(segment);
    return;
  }
  bool ok = true;
  for (int k = 0; k < 3; ++k)
    if (!(std::isfinite(f[k]) && f[k] >= kMinScaleFactor && f[k] <= kMaxScaleFactor)) {
      std::ostringstream m;
      m << "scale factor " << f[k] << " is " << (std::isfinite(f[k]) && f[k] > 0 ? "absurd" : "not a positive finite number")
        << ": factors must lie in [" << kMinScaleFactor << ", " << kMaxScaleFactor << "]";
      problems.add(ItemCode::OutOfRange, pointer + "/" + std::to_string(k), m.str());
      ok = false;
    }
  if (!ok) return;
  for (const auto& [side, body] : targets) {
    s.scales[index(side)][body] = f;
    s.given[index(side)][static_cast<std::size_t>(body)] = true;
  }
}

void readScaleSet(std::string_view xml, const std::string& pointer, const std::string& part, Subject& s, ProblemList& problems) {
  const auto fail = [&](std::size_t line, const std::string& message, ItemCode code = ItemCode::FileFormat) {
    problems.add(ProblemItem{code, pointer, (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + message, part, line, 0});
  };
  std::vector<formats::ScaleEntry> entries;
  try {
    entries = formats::readScaleSet(xml, part);
  } catch (const formats::FormatError& e) {
    fail(e.line(), e.message());
    return;
  }
  s.form = "scale_set";
  for (const formats::ScaleEntry& e : entries) {
    const Vec3 f = e.apply ? Vec3(e.factors[0], e.factors[1], e.factors[2]) : Vec3::Ones();
    ProblemList local;
    setSegmentFactors(s, e.segment, f, pointer, local);
    if (local.any())
      fail(e.line,
           "a scale factor of " + e.segment + " is not a positive finite number in [" + boundText(kMinScaleFactor) + ", " +
               boundText(kMaxScaleFactor) + "]",
           ItemCode::OutOfRange);
  }
}

void finishSubject(Subject& s) {
  for (Side side : kSides) {
    SegmentScales& sc = s.scales[index(side)];
    if (!s.given[index(side)][static_cast<std::size_t>(Body::Patella)]) sc[Body::Patella] = sc[Body::Tibia];
    sc.max_isometric_force_factor = s.strength == "mass" && s.mass_kg ? std::pow(*s.mass_kg / kNominalMass_kg, 2.0 / 3.0) : 1.0;
  }
  std::string key;
  char buf[32];
  for (const SegmentScales& sc : s.scales) {
    for (const Vec3& f : sc.factors)
      for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, "%a,", f[k]);
        key += buf;
      }
    std::snprintf(buf, sizeof buf, "%a;", sc.max_isometric_force_factor);
    key += buf;
  }
  s.key = std::move(key);
}

}  // namespace lemmm::service
