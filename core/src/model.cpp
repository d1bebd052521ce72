// Topology queries of the model's kinematic tree and the fields derived from a muscle's path.
#include "lemmm/model.hpp"

#include <cstdio>

namespace lemmm {

std::optional<int> coordIndex(std::string_view id) noexcept {
  for (int i = 0; i < kNumCoords; ++i)
    if (kCoordIds[i] == id) return i;
  return std::nullopt;
}

std::optional<Body> bodyFromName(std::string_view name) noexcept {
  for (int i = 0; i < kNumBodies; ++i)
    if (kBodyNames[i] == name) return static_cast<Body>(i);
  return std::nullopt;
}

bool isAncestorOrSelf(Body ancestor, Body b) noexcept {
  for (int x = static_cast<int>(b); x >= 0; x = kBodyParent[x])
    if (x == static_cast<int>(ancestor)) return true;
  return false;
}

std::vector<int> jointCoordinates(Body b) {
  switch (b) {
    case Body::Pelvis: return {};
    case Body::Femur: return {kHipFlexion, kHipAdduction, kHipRotation};
    case Body::Tibia: return {kKneeAngle};
    case Body::Patella: return {kKneeAngle};  // theta5 is driven by knee_angle
    case Body::Talus: return {kAnkleAngle};
    case Body::Calcaneus: return {kSubtalarAngle};
    case Body::Toes: return {kMtpAngle};
  }
  return {};
}

std::optional<int> Model::muscleIndex(std::string_view id) const noexcept {
  for (std::size_t i = 0; i < muscles.size(); ++i)
    if (muscles[i].id == id) return static_cast<int>(i);
  return std::nullopt;
}

namespace {

// Coordinates spanned by a segment between bodies a and b: the joints on the tree path between them.
void markCrossed(Body a, Body b, std::array<bool, kNumCoords>& crosses) {
  auto up = [&](int x, int stopAt) {
    while (x != stopAt) {
      for (int c : jointCoordinates(static_cast<Body>(x))) crosses[c] = true;
      x = kBodyParent[x];
    }
  };
  int lca = static_cast<int>(a);
  while (!isAncestorOrSelf(static_cast<Body>(lca), b)) lca = kBodyParent[lca];
  up(static_cast<int>(a), lca);
  up(static_cast<int>(b), lca);
}

}  // namespace

void deriveMuscleTopology(Muscle& mu) {
  // Crossed coordinates: union over every pair of consecutive points that can be adjacent. Conditional
  // points lie between unconditional ones, so spanning the unconditional neighbours covers them too.
  mu.crosses.fill(false);
  for (std::size_t a = 0; a < mu.path.size(); ++a)
    for (std::size_t b = a + 1; b < mu.path.size(); ++b) {
      bool between_conditional = true;
      for (std::size_t k = a + 1; k < b; ++k) between_conditional = between_conditional && mu.path[k].active.has_value();
      if (between_conditional) markCrossed(mu.path[a].body, mu.path[b].body, mu.crosses);
    }
  for (MomentJoint j : kMomentJoints) mu.has_moment_vector[index(j)] = mu.crosses[kMomentJointCoordinate[index(j)]];
}

}  // namespace lemmm
