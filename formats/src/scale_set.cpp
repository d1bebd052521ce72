#include "lemmm/formats/scale_set.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "lemmm/formats/format_error.hpp"

namespace lemmm::formats {
namespace {

std::string trimmed(const char* text) {
  std::string s = text ? text : "";
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t first = 0;
  while (first < s.size() && std::isspace(static_cast<unsigned char>(s[first]))) ++first;
  return s.substr(first);
}

std::size_t lineOf(int line) { return static_cast<std::size_t>(std::max(line, 0)); }

}  // namespace

std::vector<ScaleEntry> readScaleSet(std::string_view xml, const std::string& part) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw FormatError(part, lineOf(doc.ErrorLineNum()), 0, std::string("not a well-formed XML document: ") + doc.ErrorName());
  const tinyxml2::XMLElement* root = doc.FirstChildElement("OpenSimDocument");
  const tinyxml2::XMLElement* set = root ? root->FirstChildElement("ScaleSet") : doc.FirstChildElement("ScaleSet");
  const tinyxml2::XMLElement* objects = set ? set->FirstChildElement("objects") : nullptr;
  if (!objects)
    throw FormatError(part, root ? lineOf(root->GetLineNum()) : 1, 0, "not an OpenSim ScaleSet: expected OpenSimDocument > ScaleSet > objects");
  std::vector<ScaleEntry> out;
  for (const tinyxml2::XMLElement* e = objects->FirstChildElement("Scale"); e; e = e->NextSiblingElement("Scale")) {
    const tinyxml2::XMLElement* scales = e->FirstChildElement("scales");
    const tinyxml2::XMLElement* segment = e->FirstChildElement("segment");
    const tinyxml2::XMLElement* apply = e->FirstChildElement("apply");
    if (!scales || !segment || !segment->GetText() || !scales->GetText())
      throw FormatError(part, lineOf(e->GetLineNum()), 0, "a Scale needs <scales>sx sy sz</scales> and <segment>name</segment>");
    ScaleEntry s;
    s.segment = trimmed(segment->GetText());
    s.line = lineOf(scales->GetLineNum());
    std::istringstream in(scales->GetText());
    std::string extra;
    if (!(in >> s.factors[0] >> s.factors[1] >> s.factors[2]) || (in >> extra))
      throw FormatError(part, s.line, 0, "<scales> of " + s.segment + " must hold three numbers");
    const std::string applyText = apply ? trimmed(apply->GetText()) : "true";
    if (applyText != "true" && applyText != "false")
      throw FormatError(part, lineOf(apply->GetLineNum()), 0, "<apply> of " + s.segment + " must be true or false");
    s.apply = applyText == "true";
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace lemmm::formats
