// readOsimBodies (formats/src/osim_bodies.cpp): the bodies of opensim-models' subject01.osim and of
// OpenSim's gait2392 (tests/data/opensim/, trimmed copies: tests/data/README.md), OpenSim 3.x's inertia
// elements, then every refusal with its part and line.
#include "lemmm/formats/osim_bodies.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "formats_fixtures.hpp"

namespace lemmm::formats {
namespace {

using test::expectFormatError;
using test::readFixture;

std::map<std::string, OsimBody> byName(const std::vector<OsimBody>& bodies) {
  std::map<std::string, OsimBody> m;
  for (const OsimBody& b : bodies) m.emplace(b.name, b);
  return m;
}

// A model whose BodySet holds `bodies`, one element per line from line 5.
std::string model(const std::string& bodies) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"30000\">\n<Model name=\"m\">\n<BodySet>\n<objects>\n" + bodies +
         "</objects>\n</BodySet>\n</Model>\n</OpenSimDocument>\n";
}

const std::vector<std::string> kNames = {"pelvis",  "femur_r", "tibia_r", "talus_r", "calcn_r", "toes_r",
                                         "femur_l", "tibia_l", "talus_l", "calcn_l", "toes_l",  "torso"};

TEST(OsimBodies, ReadsTheScaledSubject01Model) {
  const std::vector<OsimBody> bodies = readOsimBodies(readFixture("opensim/subject01_bodies.osim"), "segments");
  ASSERT_EQ(bodies.size(), 12u);  // OpenSim 4.0's <Ground> is not a Body
  for (std::size_t i = 0; i < bodies.size(); ++i) EXPECT_EQ(bodies[i].name, kNames[i]);
  const auto b = byName(bodies);
  // The texts of the file, as the nearest doubles.
  EXPECT_EQ(b.at("pelvis").mass_kg, 11.3751712907406);
  EXPECT_EQ(b.at("femur_r").mass_kg, 8.9840382307628808);
  EXPECT_EQ(b.at("tibia_r").mass_kg, 3.5810008966987099);
  EXPECT_EQ(b.at("talus_r").mass_kg, 0.096588021488839201);
  EXPECT_EQ(b.at("calcn_r").mass_kg, 1.20735026861049);
  EXPECT_EQ(b.at("toes_r").mass_kg, 0.20920965454482601);
  EXPECT_EQ(b.at("pelvis").line, 34u);
  EXPECT_EQ(b.at("toes_r").line, 269u);
  EXPECT_EQ(b.at("pelvis").mass_center_m, (std::array<double, 3>{-0.072437799999999997, 0, 0}));
  EXPECT_EQ(b.at("femur_r").mass_center_m, (std::array<double, 3>{0, -0.19503100000000001, 0}));
  EXPECT_EQ(b.at("toes_r").mass_center_m, (std::array<double, 3>{0.035536999999999999, 0.0061624799999999997, -0.017973900000000001}));
  EXPECT_EQ(b.at("toes_l").mass_center_m[2], 0.017973900000000001);  // the left mirrors the right in z
  EXPECT_EQ(b.at("pelvis").inertia_kg_m2, (std::array<double, 6>{0.10423399999999999, 0.088314699999999996, 0.058707500000000003, 0, 0, 0}));
  EXPECT_EQ(b.at("calcn_r").inertia_kg_m2, (std::array<double, 6>{0.0014264600000000001, 0.0039737100000000001, 0.0041774899999999998, 0, 0, 0}));
  double total_kg = 0.0;
  for (const OsimBody& body : bodies) total_kg += body.mass_kg;
  EXPECT_NEAR(total_kg, 72.6, 0.005);  // the subject's 72.6 kg (../shared/data/trials/README.md)
}

TEST(OsimBodies, ReadsGait2392sNominalBodies) {
  const std::vector<OsimBody> bodies = readOsimBodies(readFixture("opensim/gait2392_bodies.osim"), "segments");
  ASSERT_EQ(bodies.size(), 12u);
  for (std::size_t i = 0; i < bodies.size(); ++i) EXPECT_EQ(bodies[i].name, kNames[i]);
  const auto b = byName(bodies);
  EXPECT_EQ(b.at("pelvis").mass_kg, 11.776999999999999);
  EXPECT_EQ(b.at("femur_r").mass_kg, 9.3013999999999992);
  EXPECT_EQ(b.at("tibia_r").mass_kg, 3.7075);
  EXPECT_EQ(b.at("talus_r").mass_kg, 0.10000000000000001);
  EXPECT_EQ(b.at("calcn_r").mass_kg, 1.25);
  EXPECT_EQ(b.at("toes_r").mass_kg, 0.21659999999999999);
  EXPECT_EQ(b.at("pelvis").mass_kg, 11.777);  // the same doubles as the short texts
  EXPECT_EQ(b.at("femur_r").mass_kg, 9.3014);
  EXPECT_EQ(b.at("torso").mass_kg, 34.2366);
  EXPECT_EQ(b.at("pelvis").line, 52u);
  EXPECT_EQ(b.at("tibia_r").mass_center_m, (std::array<double, 3>{0, -0.1867, 0}));
  EXPECT_EQ(b.at("femur_r").inertia_kg_m2, (std::array<double, 6>{0.1339, 0.0351, 0.1412, 0, 0, 0}));
  EXPECT_EQ(b.at("toes_r").inertia_kg_m2, (std::array<double, 6>{0.0001, 0.0002, 0.0001, 0, 0, 0}));
  // Both legs are the same apart from the mirrored z of the toes' centre of mass.
  for (const char* seg : {"femur", "tibia", "talus", "calcn", "toes"}) {
    const OsimBody& r = b.at(std::string(seg) + "_r");
    const OsimBody& l = b.at(std::string(seg) + "_l");
    EXPECT_EQ(r.mass_kg, l.mass_kg) << seg;
    EXPECT_EQ(r.inertia_kg_m2, l.inertia_kg_m2) << seg;
    EXPECT_EQ(r.mass_center_m[0], l.mass_center_m[0]) << seg;
    EXPECT_EQ(r.mass_center_m[1], l.mass_center_m[1]) << seg;
    EXPECT_EQ(r.mass_center_m[2], -l.mass_center_m[2]) << seg;
  }
}

TEST(OsimBodies, TheTrimmedCopyHoldsTheFullModelsBodies) {
  // ../shared/reference/gait2392_thelen2003muscle.osim itself, when it is beside the repository.
  std::ifstream in(std::string(LEMMM_DATA_DIR) + "/../../shared/reference/gait2392_thelen2003muscle.osim", std::ios::binary);
  if (!in) GTEST_SKIP() << "../shared/reference is not beside the repository";
  const std::string full((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<OsimBody> a = readOsimBodies(full, "segments");
  const std::vector<OsimBody> b = readOsimBodies(readFixture("opensim/gait2392_bodies.osim"), "segments");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].mass_kg, b[i].mass_kg);
    EXPECT_EQ(a[i].mass_center_m, b[i].mass_center_m);
    EXPECT_EQ(a[i].inertia_kg_m2, b[i].inertia_kg_m2);
    EXPECT_EQ(a[i].line, b[i].line);
  }
}

TEST(OsimBodies, OpenSim3xInertiaElementsAndItsGroundBody) {
  const std::vector<OsimBody> bodies = readOsimBodies(
      model("<Body name=\"ground\">\n<mass>0</mass>\n<mass_center>0 0 0</mass_center>\n<inertia_xx>0</inertia_xx><inertia_yy>0</inertia_yy>"
            "<inertia_zz>0</inertia_zz><inertia_xy>0</inertia_xy><inertia_xz>0</inertia_xz><inertia_yz>0</inertia_yz>\n</Body>\n"
            "<Body name=\" tibia_r \">\n<mass> 3.7075 </mass>\n<mass_center>\n 0 -0.1867\t0 \n</mass_center>\n"
            "<inertia_yz>6e-3</inertia_yz><inertia_xz>-5</inertia_xz><inertia_xy>4</inertia_xy><inertia_zz>0.0511</inertia_zz>"
            "<inertia_yy>+0.0051</inertia_yy><inertia_xx>0.0504</inertia_xx>\n</Body>\n"),
      "segments");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].name, "ground");
  EXPECT_EQ(bodies[0].mass_kg, 0.0);
  EXPECT_EQ(bodies[0].line, 6u);
  EXPECT_EQ(bodies[1].name, "tibia_r");
  EXPECT_EQ(bodies[1].line, 11u);
  EXPECT_EQ(bodies[1].mass_kg, 3.7075);
  EXPECT_EQ(bodies[1].mass_center_m, (std::array<double, 3>{0, -0.1867, 0}));
  // Each element to its place, whatever their order in the file.
  EXPECT_EQ(bodies[1].inertia_kg_m2, (std::array<double, 6>{0.0504, 0.0051, 0.0511, 4, -5, 6e-3}));
}

// ---- refusals -------------------------------------------------------------------------------------------

const std::string kCenterAndInertia = "<mass_center>0 0 0</mass_center>\n<inertia>1 1 1 0 0 0</inertia>\n";

TEST(OsimBodiesErrors, NotWellFormedOrNotAModel) {
  expectFormatError([] { readOsimBodies("<OpenSimDocument>\n<Model>\n<BodySet>\n</Model>", "segments"); }, "segments", 3, 0,
                    "not a well-formed XML document");
  expectFormatError([] { readOsimBodies("<?xml version=\"1.0\"?>\n<OpenSimDocument>\n<ExternalLoads/>\n</OpenSimDocument>\n", "segments"); },
                    "segments", 2, 0, "not an OpenSim model with bodies: expected OpenSimDocument > Model > BodySet > objects");
  expectFormatError([] { readOsimBodies("<Model>\n<BodySet/>\n</Model>\n", "segments"); }, "segments", 1, 0, "not an OpenSim model with bodies");
  expectFormatError([] { readOsimBodies(model(""), "segments"); }, "segments", 5, 0, "the BodySet holds no Body");
}

TEST(OsimBodiesErrors, ABodyWithoutMass) {
  const std::string what = expectFormatError([] { readOsimBodies(model("<Body name=\"femur_r\">\n" + kCenterAndInertia + "</Body>\n"), "segments"); },
                                             "segments", 6, 0, "");
  EXPECT_EQ(what, "segments: line 6: Body \"femur_r\" has no <mass> (its mass, kg)");
  expectFormatError([] { readOsimBodies(model("<Body name=\"femur_r\">\n<mass> </mass>\n" + kCenterAndInertia + "</Body>\n"), "segments"); },
                    "segments", 7, 0, "<mass> of Body \"femur_r\" must hold 1 numbers, not 0");
}

TEST(OsimBodiesErrors, MalformedNumbers) {
  expectFormatError([] { readOsimBodies(model("<Body name=\"a\">\n<mass>1,5</mass>\n" + kCenterAndInertia + "</Body>\n"), "segments"); }, "segments",
                    7, 0, "<mass> of Body \"a\": \"1,5\" is not a number");
  expectFormatError([] { readOsimBodies(model("<Body name=\"a\">\n<mass>nan</mass>\n" + kCenterAndInertia + "</Body>\n"), "segments"); }, "segments",
                    7, 0, "is not a finite number");
  expectFormatError([] { readOsimBodies(model("<Body name=\"a\">\n<mass>-1</mass>\n" + kCenterAndInertia + "</Body>\n"), "segments"); }, "segments",
                    7, 0, "<mass> of Body \"a\" is -1 kg: a mass cannot be negative");
  expectFormatError(
      [] {
        readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass_center>0 0</mass_center>\n<inertia>1 1 1 0 0 0</inertia>\n</Body>\n"),
                       "segments");
      },
      "segments", 8, 0, "<mass_center> of Body \"a\" must hold 3 numbers, not 2");
  expectFormatError(
      [] {
        readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass_center>0 0 0</mass_center>\n<inertia>1 1 1 0 0 0 0</inertia>\n</Body>\n"),
                       "segments");
      },
      "segments", 9, 0, "<inertia> of Body \"a\" must hold 6 numbers, not 7");
  expectFormatError(
      [] {
        readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass_center>0 0 1e999</mass_center>\n<inertia>1 1 1 0 0 0</inertia>\n</Body>\n"),
                       "segments");
      },
      "segments", 8, 0, "\"1e999\" is out of the range");
}

TEST(OsimBodiesErrors, MissingOrDoubledInertia) {
  expectFormatError([] { readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass_center>0 0 0</mass_center>\n</Body>\n"), "segments"); },
                    "segments", 6, 0, "Body \"a\" has no inertia");
  expectFormatError(
      [] {
        readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass_center>0 0 0</mass_center>\n<inertia_xx>1</inertia_xx>\n</Body>\n"),
                       "segments");
      },
      "segments", 6, 0, "Body \"a\" has no <inertia_yy>");
  expectFormatError(
      [] {
        readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass_center>0 0 0</mass_center>\n<inertia>1 1 1 0 0 "
                             "0</inertia>\n<inertia_zz>1</inertia_zz>\n</Body>\n"),
                       "segments");
      },
      "segments", 10, 0, "Body \"a\" gives its inertia twice: as <inertia> (line 9, OpenSim 4.0) and as <inertia_zz> (OpenSim 3.x)");
  expectFormatError(
      [] { readOsimBodies(model("<Body name=\"a\">\n<mass>1</mass>\n<mass>2</mass>\n" + kCenterAndInertia + "</Body>\n"), "segments"); }, "segments",
      8, 0, "<mass> is given twice in <Body> (also line 7)");
}

TEST(OsimBodiesErrors, NamesMissingOrRepeated) {
  const std::string body = "<mass>1</mass>\n" + kCenterAndInertia + "</Body>\n";
  expectFormatError([&] { readOsimBodies(model("<Body>\n" + body), "segments"); }, "segments", 6, 0, "a Body without a name");
  expectFormatError([&] { readOsimBodies(model("<Body name=\" \">\n" + body), "segments"); }, "segments", 6, 0, "a Body without a name");
  expectFormatError([&] { readOsimBodies(model("<Body name=\"a\">\n" + body + "<Body name=\"a\">\n" + body), "segments"); }, "segments", 11, 0,
                    "a second Body named \"a\" (also line 6)");
}

}  // namespace
}  // namespace lemmm::formats
