#pragma once
// The mass properties of an OpenSim model's bodies (docs/formats.md, "OpenSim model bodies"): every
// OpenSimDocument > Model > BodySet > objects > Body name=... with
//
//   <mass>11.777</mass>                               kg
//   <mass_center>-0.0707 0 0</mass_center>            m, in the body's frame
//   <inertia>0.1028 0.0871 0.0579 0 0 0</inertia>     kg m^2: Ixx Iyy Izz Ixy Ixz Iyz about the mass centre,
//                                                     in the body's frame (OpenSim 4.0)
//   or <inertia_xx>..</inertia_xx> ... <inertia_yz>   the same six, one element each (OpenSim 3.x)
//
// Nothing else of the model is read (no joints, no geometry, no muscles). OpenSim 4.0's <Ground> is not a
// Body and is not listed; OpenSim 3.x's ground is a Body (of mass 0) and is. The element names are those
// of OpenSim's Body class (OpenSim API documentation, class Body: "inertia ... [Ixx Iyy Izz Ixy Ixz Iyz]
// measured about the mass_center and not the body origin", the comment OpenSim writes above <inertia>).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lemmm::formats {

struct OsimBody {
  std::string name;
  double mass_kg = 0.0;
  std::array<double, 3> mass_center_m{};
  std::array<double, 6> inertia_kg_m2{};  // Ixx Iyy Izz Ixy Ixz Iyz, about the mass centre, in the body frame
  std::size_t line = 0;                   // of <Body>, for messages about it
};

// The model's bodies in file order; `part` names the document in errors (e.g. "segments"). Numbers are read
// as readStorage reads them (std::from_chars: the nearest double). Throws FormatError(part, line, 0, ...)
// for a document that is not well-formed XML, that has no OpenSimDocument > Model > BodySet > objects
// (Model > BodySet > objects also reads) or no Body in it, and for a Body without a name or with the name of
// an earlier one, without <mass>, <mass_center> or an inertia, with both inertia forms, with one of these
// elements twice, or whose numbers are malformed: not a number, not finite, not as many as the element
// holds, or a negative mass. The line is that of the element at fault (of <Body> for one that is missing).
std::vector<OsimBody> readOsimBodies(std::string_view xml, const std::string& part);

}  // namespace lemmm::formats
