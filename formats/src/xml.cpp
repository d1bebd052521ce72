// The tinyxml2 helpers of lemmm::formats (xml.hpp).
#include "xml.hpp"

#include <algorithm>

#include "lemmm/formats/format_error.hpp"
#include "text.hpp"

namespace lemmm::formats::detail {

void parseXml(tinyxml2::XMLDocument& doc, std::string_view xml, const std::string& part) {
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw FormatError(part, static_cast<std::size_t>(std::max(doc.ErrorLineNum(), 0)), 0,
                      std::string("not a well-formed XML document: ") + doc.ErrorName());
}

std::size_t lineOf(const tinyxml2::XMLNode* node) noexcept { return node ? static_cast<std::size_t>(std::max(node->GetLineNum(), 0)) : 0; }

std::string textOf(const tinyxml2::XMLElement* e) {
  const char* text = e ? e->GetText() : nullptr;
  // isBlank covers spaces, tabs and CR; XML texts may also hold line feeds.
  std::string_view s = text ? std::string_view(text) : std::string_view();
  while (!s.empty() && (isBlank(s.front()) || s.front() == '\n')) s.remove_prefix(1);
  while (!s.empty() && (isBlank(s.back()) || s.back() == '\n')) s.remove_suffix(1);
  return std::string(s);
}

const tinyxml2::XMLElement* onlyChild(const tinyxml2::XMLElement* parent, const char* name, const std::string& part) {
  const tinyxml2::XMLElement* first = parent->FirstChildElement(name);
  if (first)
    if (const tinyxml2::XMLElement* second = first->NextSiblingElement(name))
      throw FormatError(part, lineOf(second), 0,
                        "<" + std::string(name) + "> is given twice in <" + parent->Name() + "> (also line " + std::to_string(lineOf(first)) + ")");
  return first;
}

std::vector<double> numbersOf(const tinyxml2::XMLElement* e, std::size_t count, const std::string& what, const std::string& part) {
  const std::string text = textOf(e);
  std::vector<double> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (isBlank(text[i]) || text[i] == '\n')) ++i;
    if (i == text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !isBlank(text[j]) && text[j] != '\n') ++j;
    const std::string_view field(text.data() + i, j - i);
    double v = 0.0;
    const NumberStatus status = parseDouble(field, v);
    if (status != NumberStatus::Ok) throw FormatError(part, lineOf(e), 0, what + ": " + numberProblem(field, status));
    out.push_back(v);
    i = j;
  }
  if (out.size() != count)
    throw FormatError(part, lineOf(e), 0, what + " must hold " + std::to_string(count) + " numbers, not " + std::to_string(out.size()));
  return out;
}

}  // namespace lemmm::formats::detail
