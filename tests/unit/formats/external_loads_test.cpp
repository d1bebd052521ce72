// readExternalLoads (formats/src/external_loads.cpp): opensim-models' subject01_walk_grf.xml, OpenSim 4's
// appliesForce and the defaults, then every refusal with its part and line.
#include "lemmm/formats/external_loads.hpp"

#include <gtest/gtest.h>

#include "formats_fixtures.hpp"
#include "lemmm/formats/storage.hpp"

namespace lemmm::formats {
namespace {

using test::expectFormatError;
using test::readFixture;

// An ExternalLoads document holding `forces` (the inside of <objects>), one element per line from line 4.
std::string loads(const std::string& forces, const std::string& after = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n<ExternalLoads name=\"grf\">\n<objects>\n" + forces +
         "</objects>\n" + after + "</ExternalLoads>\n</OpenSimDocument>\n";
}

TEST(ExternalLoads, ReadsOpenSimsSubject01WalkGrf) {
  const ExternalLoadsSpec s = readExternalLoads(readFixture("opensim/subject01_walk_grf.xml"), "external_loads");
  EXPECT_EQ(s.name, "WalkingGRF");
  EXPECT_EQ(s.datafile, "subject01_walk_grf.mot");
  ASSERT_EQ(s.forces.size(), 2u);
  const ExternalForceSpec& r = s.forces[0];
  EXPECT_EQ(r.name, "right");
  EXPECT_EQ(r.line, 5u);
  EXPECT_EQ(r.applied_to_body, "calcn_r");
  EXPECT_EQ(r.force_expressed_in_body, "ground");
  EXPECT_EQ(r.point_expressed_in_body, "ground");
  EXPECT_EQ(r.force_identifier, "ground_force_v");
  EXPECT_EQ(r.point_identifier, "ground_force_p");
  EXPECT_EQ(r.torque_identifier, "ground_torque_");
  EXPECT_EQ(r.data_source_name, "Unassigned");
  EXPECT_TRUE(r.applies);
  const ExternalForceSpec& l = s.forces[1];
  EXPECT_EQ(l.name, "left");
  EXPECT_EQ(l.line, 23u);
  EXPECT_EQ(l.applied_to_body, "calcn_l");
  EXPECT_EQ(l.force_identifier, "1_ground_force_v");
  EXPECT_EQ(l.point_identifier, "1_ground_force_p");
  EXPECT_EQ(l.torque_identifier, "1_ground_torque_");
  EXPECT_TRUE(l.applies);
}

TEST(ExternalLoads, TheIdentifiersArePrefixesOfTheGrfFilesColumns) {
  // The .xml and the .mot of the same trial (tests/data/README.md): each identifier starts exactly three
  // columns, x, y, z, as OpenSim's Storage::getColumnIndicesForIdentifier finds them.
  const ExternalLoadsSpec s = readExternalLoads(readFixture("opensim/subject01_walk_grf.xml"), "external_loads");
  const StorageTable grf = readStorage(readFixture("opensim/subject01_walk_grf_30rows.mot"), "ground_reactions");
  for (const ExternalForceSpec& f : s.forces)
    for (const std::string& id : {f.force_identifier, f.point_identifier, f.torque_identifier}) {
      std::vector<std::string> found;
      for (const std::string& c : grf.columns)
        if (c.starts_with(id)) found.push_back(c);
      EXPECT_EQ(found, (std::vector<std::string>{id + "x", id + "y", id + "z"})) << id;
    }
}

TEST(ExternalLoads, DefaultsOpenSim4FlagsAndTrimmedTexts) {
  const ExternalLoadsSpec s =
      readExternalLoads(loads("<ExternalForce name=\"r\">\n<applied_to_body>\n  calcn_r\t</applied_to_body>\n"
                              "<force_identifier> ground_force_v </force_identifier>\n<appliesForce>false</appliesForce>\n"
                              "</ExternalForce>\n"
                              "<ExternalForce>\n<applied_to_body>toes_l</applied_to_body>\n<force_expressed_in_body>calcn_l"
                              "</force_expressed_in_body>\n<point_expressed_in_body/>\n<torque_identifier>m_</torque_identifier>\n"
                              "<isDisabled>true</isDisabled>\n<appliesForce>true</appliesForce>\n</ExternalForce>\n"
                              "<ExternalForce name=\"on\">\n<applied_to_body>pelvis</applied_to_body>\n"
                              "<torque_identifier>t</torque_identifier>\n<isDisabled>false</isDisabled>\n</ExternalForce>\n"),
                        "p");
  EXPECT_EQ(s.name, "grf");
  EXPECT_EQ(s.datafile, "");
  ASSERT_EQ(s.forces.size(), 3u);
  const ExternalForceSpec& a = s.forces[0];
  EXPECT_EQ(a.line, 5u);
  EXPECT_EQ(a.applied_to_body, "calcn_r");
  EXPECT_EQ(a.force_identifier, "ground_force_v");
  EXPECT_EQ(a.force_expressed_in_body, "ground");  // OpenSim's default
  EXPECT_EQ(a.point_expressed_in_body, "ground");
  EXPECT_EQ(a.point_identifier, "");  // OpenSim then applies the force at the body's origin
  EXPECT_EQ(a.torque_identifier, "");
  EXPECT_EQ(a.data_source_name, "");
  EXPECT_FALSE(a.applies);  // appliesForce=false (OpenSim 4)
  const ExternalForceSpec& b = s.forces[1];
  EXPECT_EQ(b.name, "");
  EXPECT_EQ(b.line, 11u);  // the first force's applied_to_body spans lines 6 and 7
  EXPECT_EQ(b.force_expressed_in_body, "calcn_l");
  EXPECT_EQ(b.point_expressed_in_body, "ground");  // an empty element: the default
  EXPECT_EQ(b.force_identifier, "");
  EXPECT_EQ(b.torque_identifier, "m_");
  EXPECT_FALSE(b.applies);  // isDisabled=true wins over appliesForce=true
  EXPECT_TRUE(s.forces[2].applies);
}

TEST(ExternalLoads, WithoutOpenSimDocument) {
  const ExternalLoadsSpec s = readExternalLoads(
      "<ExternalLoads>\n<objects>\n<ExternalForce name=\"x\"><applied_to_body>b</applied_to_body><force_identifier>f</force_identifier>"
      "</ExternalForce>\n</objects>\n<datafile> a b.mot </datafile>\n</ExternalLoads>\n",
      "p");
  EXPECT_EQ(s.name, "");
  EXPECT_EQ(s.datafile, "a b.mot");  // a file name may hold blanks
  ASSERT_EQ(s.forces.size(), 1u);
  EXPECT_EQ(s.forces[0].line, 3u);
}

// ---- refusals -------------------------------------------------------------------------------------------

TEST(ExternalLoadsErrors, NotWellFormedXml) {
  const std::string what =
      expectFormatError([] { readExternalLoads("<OpenSimDocument>\n<ExternalLoads>\n<objects>\n</ExternalLoads>\n", "external_loads"); },
                        "external_loads", 3, 0, "not a well-formed XML document");
  // tinyxml2 gives the line of the element left open (<objects>), not of the closing tag that ends it.
  EXPECT_EQ(what, "external_loads: line 3: not a well-formed XML document: XML_ERROR_MISMATCHED_ELEMENT");
  expectFormatError([] { readExternalLoads("", "external_loads"); }, "external_loads", 0, 0,
                    "not a well-formed XML document: XML_ERROR_EMPTY_DOCUMENT");
}

TEST(ExternalLoadsErrors, NotAnExternalLoadsDocument) {
  expectFormatError(
      [] { readExternalLoads("<?xml version=\"1.0\"?>\n<OpenSimDocument>\n<ScaleSet><objects/></ScaleSet>\n</OpenSimDocument>\n", "p"); }, "p", 2, 0,
      "not an OpenSim ExternalLoads document: expected OpenSimDocument > ExternalLoads > objects");
  expectFormatError([] { readExternalLoads("<Model/>", "p"); }, "p", 1, 0, "not an OpenSim ExternalLoads document");
  expectFormatError([] { readExternalLoads("<OpenSimDocument>\n<ExternalLoads>\n</ExternalLoads>\n</OpenSimDocument>\n", "p"); }, "p", 1, 0,
                    "not an OpenSim ExternalLoads document");
}

TEST(ExternalLoadsErrors, NoExternalForce) {
  expectFormatError([] { readExternalLoads(loads("<ExternalForcee name=\"r\"/>\n"), "p"); }, "p", 4, 0, "<objects> holds no ExternalForce");
}

TEST(ExternalLoadsErrors, NoAppliedToBody) {
  const std::string what = expectFormatError(
      [] { readExternalLoads(loads("<ExternalForce name=\"right\">\n<force_identifier>f</force_identifier>\n</ExternalForce>\n"), "p"); }, "p", 5, 0,
      "");
  EXPECT_EQ(what, "p: line 5: ExternalForce \"right\" has no <applied_to_body> (the body the force acts on, e.g. calcn_r)");
  expectFormatError(
      [] {
        readExternalLoads(loads("<ExternalForce>\n<applied_to_body>  </applied_to_body><force_identifier>f</force_identifier>\n</ExternalForce>\n"),
                          "p");
      },
      "p", 5, 0, "an ExternalForce has no <applied_to_body>");
}

TEST(ExternalLoadsErrors, NoForceAndNoTorque) {
  expectFormatError(
      [] {
        readExternalLoads(loads("<ExternalForce name=\"r\">\n<applied_to_body>calcn_r</applied_to_body>\n<point_identifier>p</point_identifier>\n"
                                "</ExternalForce>\n"),
                          "p");
      },
      "p", 5, 0, "ExternalForce \"r\" has neither a <force_identifier> nor a <torque_identifier>: it names no column of the data");
}

TEST(ExternalLoadsErrors, AnElementGivenTwice) {
  expectFormatError(
      [] {
        readExternalLoads(loads("<ExternalForce name=\"r\">\n<applied_to_body>calcn_r</applied_to_body>\n<force_identifier>f</force_identifier>\n"
                                "<applied_to_body>calcn_l</applied_to_body>\n</ExternalForce>\n"),
                          "p");
      },
      "p", 8, 0, "<applied_to_body> is given twice in <ExternalForce> (also line 6)");
  expectFormatError(
      [] {
        readExternalLoads(
            loads("<ExternalForce name=\"r\"><applied_to_body>b</applied_to_body><force_identifier>f</force_identifier></ExternalForce>\n",
                  "<datafile>a.mot</datafile>\n<datafile>b.mot</datafile>\n"),
            "p");
      },
      "p", 8, 0, "<datafile> is given twice in <ExternalLoads> (also line 7)");
}

TEST(ExternalLoadsErrors, ANameOrIdentifierWithABlank) {
  expectFormatError(
      [] {
        readExternalLoads(
            loads("<ExternalForce name=\"r\">\n<applied_to_body>calcn_r</applied_to_body>\n<force_identifier>ground force_v</force_identifier>\n"
                  "</ExternalForce>\n"),
            "p");
      },
      "p", 7, 0, "<force_identifier> of ExternalForce \"r\" is \"ground force_v\": it must be one word, without blanks");
  expectFormatError(
      [] {
        readExternalLoads(loads("<ExternalForce name=\"r\">\n<applied_to_body>calcn r</applied_to_body>\n<force_identifier>f</force_identifier>\n"
                                "</ExternalForce>\n"),
                          "p");
      },
      "p", 6, 0, "<applied_to_body> of ExternalForce \"r\" is \"calcn r\"");
}

TEST(ExternalLoadsErrors, FlagsMustBeTrueOrFalse) {
  for (const char* flag : {"isDisabled", "appliesForce"})
    expectFormatError(
        [&] {
          readExternalLoads(
              loads("<ExternalForce name=\"r\">\n<applied_to_body>calcn_r</applied_to_body>\n<force_identifier>f</force_identifier>\n<" +
                    std::string(flag) + ">yes</" + flag + ">\n</ExternalForce>\n"),
              "p");
        },
        "p", 8, 0, "<" + std::string(flag) + "> of ExternalForce \"r\" is \"yes\": it must be true or false");
}

}  // namespace
}  // namespace lemmm::formats
