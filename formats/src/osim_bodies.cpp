// readOsimBodies (osim_bodies.hpp): the mass, mass centre and inertia of each <Body>, OpenSim 4.0 or 3.x.
#include "lemmm/formats/osim_bodies.hpp"

#include <map>

#include "lemmm/formats/format_error.hpp"
#include "text.hpp"
#include "xml.hpp"

namespace lemmm::formats {
namespace {

using tinyxml2::XMLElement;

// OpenSim 3.x's six inertia elements, in the order of 4.0's <inertia>.
constexpr const char* kInertia3x[6] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};

class OsimBodiesReader {
 public:
  explicit OsimBodiesReader(const std::string& part) : part_(part) {}

  std::vector<OsimBody> read(std::string_view xml) {
    tinyxml2::XMLDocument doc;
    detail::parseXml(doc, xml, part_);
    const XMLElement* root = doc.FirstChildElement("OpenSimDocument");
    const XMLElement* model = root ? root->FirstChildElement("Model") : doc.FirstChildElement("Model");
    const XMLElement* set = model ? detail::onlyChild(model, "BodySet", part_) : nullptr;
    const XMLElement* objects = set ? detail::onlyChild(set, "objects", part_) : nullptr;
    if (!objects) fail(root ? root : doc.RootElement(), "not an OpenSim model with bodies: expected OpenSimDocument > Model > BodySet > objects");
    std::vector<OsimBody> out;
    std::map<std::string, std::size_t> lines;
    for (const XMLElement* e = objects->FirstChildElement("Body"); e; e = e->NextSiblingElement("Body")) {
      OsimBody b = body(e);
      if (const auto [it, fresh] = lines.emplace(b.name, b.line); !fresh)
        fail(e, "a second Body named " + detail::quoted(b.name) + " (also line " + std::to_string(it->second) + ")");
      out.push_back(std::move(b));
    }
    if (out.empty()) fail(objects, "the BodySet holds no Body");
    return out;
  }

 private:
  [[noreturn]] void fail(const tinyxml2::XMLNode* at, const std::string& message) const { throw FormatError(part_, detail::lineOf(at), 0, message); }

  // The numbers of a required element of the body.
  std::vector<double> numbers(const XMLElement* body, const char* element, std::size_t count, const std::string& name, const char* meaning) const {
    const XMLElement* e = detail::onlyChild(body, element, part_);
    if (!e) fail(body, "Body " + detail::quoted(name) + " has no <" + element + "> (" + meaning + ")");
    return detail::numbersOf(e, count, "<" + std::string(element) + "> of Body " + detail::quoted(name), part_);
  }

  OsimBody body(const XMLElement* e) const {
    OsimBody b;
    b.line = detail::lineOf(e);
    const char* name = e->Attribute("name");
    b.name = name ? detail::trim(name) : "";
    if (b.name.empty()) fail(e, "a Body without a name");
    b.mass_kg = numbers(e, "mass", 1, b.name, "its mass, kg")[0];
    if (b.mass_kg < 0.0)
      fail(e->FirstChildElement("mass"),
           "<mass> of Body " + detail::quoted(b.name) + " is " + detail::shortest(b.mass_kg) + " kg: a mass cannot be negative");
    const std::vector<double> c = numbers(e, "mass_center", 3, b.name, "its centre of mass in its frame, m");
    for (std::size_t i = 0; i < 3; ++i) b.mass_center_m[i] = c[i];
    const XMLElement* inertia = detail::onlyChild(e, "inertia", part_);
    const XMLElement* first3x = nullptr;
    for (const char* k : kInertia3x)
      if (!first3x) first3x = e->FirstChildElement(k);
    if (inertia && first3x)
      fail(first3x, "Body " + detail::quoted(b.name) + " gives its inertia twice: as <inertia> (line " + std::to_string(detail::lineOf(inertia)) +
                        ", OpenSim 4.0) and as <" + first3x->Name() + "> (OpenSim 3.x)");
    if (inertia) {
      const std::vector<double> v = numbers(e, "inertia", 6, b.name, "");
      for (std::size_t i = 0; i < 6; ++i) b.inertia_kg_m2[i] = v[i];
    } else if (first3x) {
      for (std::size_t i = 0; i < 6; ++i)
        b.inertia_kg_m2[i] = numbers(e, kInertia3x[i], 1, b.name, "OpenSim 3.x gives the inertia as six elements")[0];
    } else {
      fail(e, "Body " + detail::quoted(b.name) +
                  " has no inertia: <inertia>Ixx Iyy Izz Ixy Ixz Iyz</inertia> (OpenSim 4.0) or <inertia_xx> ... <inertia_yz> (OpenSim 3.x)");
    }
    return b;
  }

  const std::string& part_;
};

}  // namespace

std::vector<OsimBody> readOsimBodies(std::string_view xml, const std::string& part) { return OsimBodiesReader(part).read(xml); }

}  // namespace lemmm::formats
