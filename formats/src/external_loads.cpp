// readExternalLoads (external_loads.hpp): OpenSim's ExternalLoads document, element by element.
#include "lemmm/formats/external_loads.hpp"

#include <optional>

#include "lemmm/formats/format_error.hpp"
#include "text.hpp"
#include "xml.hpp"

namespace lemmm::formats {
namespace {

using tinyxml2::XMLElement;

class ExternalLoadsReader {
 public:
  explicit ExternalLoadsReader(const std::string& part) : part_(part) {}

  ExternalLoadsSpec read(std::string_view xml) {
    tinyxml2::XMLDocument doc;
    detail::parseXml(doc, xml, part_);
    const XMLElement* root = doc.FirstChildElement("OpenSimDocument");
    const XMLElement* loads = root ? root->FirstChildElement("ExternalLoads") : doc.FirstChildElement("ExternalLoads");
    const XMLElement* objects = loads ? detail::onlyChild(loads, "objects", part_) : nullptr;
    if (!objects) fail(root ? root : doc.RootElement(), "not an OpenSim ExternalLoads document: expected OpenSimDocument > ExternalLoads > objects");
    ExternalLoadsSpec out;
    out.name = attribute(loads, "name");
    out.datafile = detail::textOf(detail::onlyChild(loads, "datafile", part_));
    for (const XMLElement* e = objects->FirstChildElement("ExternalForce"); e; e = e->NextSiblingElement("ExternalForce"))
      out.forces.push_back(force(e));
    if (out.forces.empty()) fail(objects, "<objects> holds no ExternalForce");
    return out;
  }

 private:
  [[noreturn]] void fail(const tinyxml2::XMLNode* at, const std::string& message) const { throw FormatError(part_, detail::lineOf(at), 0, message); }

  static std::string attribute(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? v : "";
  }

  static std::string label(const ExternalForceSpec& f) {
    return f.name.empty() ? std::string("an ExternalForce") : "ExternalForce " + detail::quoted(f.name);
  }

  // A name or a column prefix: one word (a Storage column name holds no blank). Empty when absent.
  std::string word(const XMLElement* force, const char* element, const ExternalForceSpec& f) const {
    const XMLElement* e = detail::onlyChild(force, element, part_);
    std::string text = detail::textOf(e);
    for (char c : text)
      if (detail::isBlank(c) || c == '\n')
        fail(e, "<" + std::string(element) + "> of " + label(f) + " is " + detail::quoted(text) + ": it must be one word, without blanks");
    return text;
  }

  // <isDisabled> (OpenSim 3.x) or <appliesForce> (4.x): true or false.
  std::optional<bool> flag(const XMLElement* force, const char* element, const ExternalForceSpec& f) const {
    const XMLElement* e = detail::onlyChild(force, element, part_);
    if (!e) return std::nullopt;
    const std::string text = detail::textOf(e);
    if (text != "true" && text != "false")
      fail(e, "<" + std::string(element) + "> of " + label(f) + " is " + detail::quoted(text) + ": it must be true or false");
    return text == "true";
  }

  ExternalForceSpec force(const XMLElement* e) const {
    ExternalForceSpec f;
    f.name = attribute(e, "name");
    f.line = detail::lineOf(e);
    f.applied_to_body = word(e, "applied_to_body", f);
    if (f.applied_to_body.empty()) fail(e, label(f) + " has no <applied_to_body> (the body the force acts on, e.g. calcn_r)");
    f.force_expressed_in_body = word(e, "force_expressed_in_body", f);
    if (f.force_expressed_in_body.empty()) f.force_expressed_in_body = "ground";
    f.point_expressed_in_body = word(e, "point_expressed_in_body", f);
    if (f.point_expressed_in_body.empty()) f.point_expressed_in_body = "ground";
    f.force_identifier = word(e, "force_identifier", f);
    f.point_identifier = word(e, "point_identifier", f);
    f.torque_identifier = word(e, "torque_identifier", f);
    if (f.force_identifier.empty() && f.torque_identifier.empty())
      fail(e, label(f) + " has neither a <force_identifier> nor a <torque_identifier>: it names no column of the data");
    f.data_source_name = detail::textOf(detail::onlyChild(e, "data_source_name", part_));
    const std::optional<bool> disabled = flag(e, "isDisabled", f);
    const std::optional<bool> applies = flag(e, "appliesForce", f);
    f.applies = !disabled.value_or(false) && applies.value_or(true);
    return f;
  }

  const std::string& part_;
};

}  // namespace

ExternalLoadsSpec readExternalLoads(std::string_view xml, const std::string& part) { return ExternalLoadsReader(part).read(xml); }

}  // namespace lemmm::formats
