#pragma once
// (private to formats/src) What the tinyxml2 readers of lemmm::formats share: parsing a document with a
// FormatError for bad XML, trimmed element texts, lines, and numbers parsed as the Storage reader parses them.
#include <tinyxml2.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lemmm::formats::detail {

// Parses `xml` into `doc`; throws FormatError(part, line, 0, "not a well-formed XML document: ...").
void parseXml(tinyxml2::XMLDocument& doc, std::string_view xml, const std::string& part);

// tinyxml2's line of a node (0 when it has none).
std::size_t lineOf(const tinyxml2::XMLNode* node) noexcept;

// The element's text, blanks and line ends trimmed ("" for an empty element).
std::string textOf(const tinyxml2::XMLElement* e);

// The one child element named `name`, or nullptr; throws FormatError at the second one's line when there
// are two ("<name> is given twice in <parent> (also line N)").
const tinyxml2::XMLElement* onlyChild(const tinyxml2::XMLElement* parent, const char* name, const std::string& part);

// The element's text as exactly `count` finite numbers separated by blanks (std::from_chars, as readStorage
// reads numbers); throws FormatError at the element's line, naming `what`, otherwise.
std::vector<double> numbersOf(const tinyxml2::XMLElement* e, std::size_t count, const std::string& what, const std::string& part);

}  // namespace lemmm::formats::detail
