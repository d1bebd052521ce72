#pragma once
// OpenSim ScaleSet files (the Scale tool's <ScaleSet>, docs/formats.md): OpenSimDocument > ScaleSet >
// objects > Scale, each with <scales>sx sy sz</scales>, <segment>name</segment> and optional
// <apply>true|false</apply>. Only the file's syntax is read here; which segments the model has and which
// factors are plausible is the caller's to decide.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lemmm::formats {

struct ScaleEntry {
  std::string segment;              // as the file names it, trimmed
  std::array<double, 3> factors{};  // as written, even when `apply` is false
  bool apply = true;                // false: the Scale tool leaves the segment unscaled (factors 1)
  std::size_t line = 0;             // of <scales>, for messages about the factors
};

// The document's Scales, in file order. Throws FormatError(part, line, 0, ...) for a document that is not
// well-formed XML, is not a ScaleSet, or has a Scale without <scales> and <segment>, <scales> that are not
// three numbers, or <apply> that is neither true nor false.
std::vector<ScaleEntry> readScaleSet(std::string_view xml, const std::string& part);

}  // namespace lemmm::formats
