// data/models/gait2392_segments.json (written by data/models/make_gait2392_segments.py): the nominal mass
// properties of gait2392's leg bodies must be what readOsimBodies reads from the model file, bit for bit.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "formats_fixtures.hpp"
#include "lemmm/formats/osim_bodies.hpp"

namespace lemmm::formats {
namespace {

nlohmann::json segmentsJson() {
  std::ifstream in(std::string(LEMMM_DATA_DIR) + "/models/gait2392_segments.json");
  if (!in) throw std::runtime_error("cannot open data/models/gait2392_segments.json");
  return nlohmann::json::parse(in);
}

// The trimmed copy of the model in tests/data (always there), and the full file when ../shared is beside
// the repository.
std::vector<std::vector<OsimBody>> models() {
  std::vector<std::vector<OsimBody>> out{readOsimBodies(test::readFixture("opensim/gait2392_bodies.osim"), "segments")};
  std::ifstream in(std::string(LEMMM_DATA_DIR) + "/../../shared/reference/gait2392_thelen2003muscle.osim", std::ios::binary);
  if (in) out.push_back(readOsimBodies(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), "segments"));
  return out;
}

TEST(Gait2392Segments, TheJsonHoldsTheModelsBodiesExactly) {
  const nlohmann::json j = segmentsJson();
  EXPECT_NE(j.at("source").get<std::string>().find("gait2392_thelen2003muscle.osim"), std::string::npos);
  EXPECT_EQ(j.at("units").at("mass_kg"), "kg");
  EXPECT_EQ(j.at("units").at("mass_center_m"), "m");
  EXPECT_EQ(j.at("units").at("inertia_kg_m2"), "kg m^2");
  const nlohmann::json& segs = j.at("segments");
  const std::map<std::string, std::string> expected = {{"pelvis", "pelvis"}, {"femur", "femur_r"}, {"tibia", "tibia_r"},
                                                       {"talus", "talus_r"}, {"calcn", "calcn_r"}, {"toes", "toes_r"}};
  ASSERT_EQ(segs.size(), expected.size());
  for (const std::vector<OsimBody>& bodies : models()) {
    std::map<std::string, const OsimBody*> by_name;
    double total_kg = 0.0;
    for (const OsimBody& b : bodies) {
      by_name[b.name] = &b;
      total_kg += b.mass_kg;  // file order, as the script sums
    }
    EXPECT_EQ(j.at("model_mass_kg").get<double>(), total_kg);
    for (const auto& [segment, body] : expected) {
      const nlohmann::json& s = segs.at(segment);
      ASSERT_EQ(s.at("body"), body);
      const OsimBody& b = *by_name.at(body);
      EXPECT_EQ(s.at("mass_kg").get<double>(), b.mass_kg) << segment;
      EXPECT_EQ(s.at("mass_center_m").get<std::vector<double>>(), std::vector<double>(b.mass_center_m.begin(), b.mass_center_m.end())) << segment;
      EXPECT_EQ(s.at("inertia_kg_m2").get<std::vector<double>>(), std::vector<double>(b.inertia_kg_m2.begin(), b.inertia_kg_m2.end())) << segment;
      if (body.ends_with("_r")) {  // the left body mirrors it in z, as the JSON says
        const OsimBody& l = *by_name.at(body.substr(0, body.size() - 2) + "_l");
        EXPECT_EQ(l.mass_kg, b.mass_kg) << segment;
        EXPECT_EQ(l.mass_center_m, (std::array<double, 3>{b.mass_center_m[0], b.mass_center_m[1], -b.mass_center_m[2]})) << segment;
        EXPECT_EQ(l.inertia_kg_m2, (std::array<double, 6>{b.inertia_kg_m2[0], b.inertia_kg_m2[1], b.inertia_kg_m2[2], b.inertia_kg_m2[3],
                                                          -b.inertia_kg_m2[4], -b.inertia_kg_m2[5]}))
            << segment;
      }
    }
  }
}

TEST(Gait2392Segments, TheNominalNumbers) {
  // As gait2392 prints them (11.776999999999999 is the double of 11.777).
  const nlohmann::json s = segmentsJson().at("segments");
  EXPECT_EQ(s.at("pelvis").at("mass_kg").get<double>(), 11.777);
  EXPECT_EQ(s.at("femur").at("mass_kg").get<double>(), 9.3014);
  EXPECT_EQ(s.at("tibia").at("mass_kg").get<double>(), 3.7075);
  EXPECT_EQ(s.at("talus").at("mass_kg").get<double>(), 0.1);
  EXPECT_EQ(s.at("calcn").at("mass_kg").get<double>(), 1.25);
  EXPECT_EQ(s.at("toes").at("mass_kg").get<double>(), 0.2166);
  EXPECT_EQ(s.at("femur").at("mass_center_m").get<std::vector<double>>(), (std::vector<double>{0, -0.17, 0}));
  EXPECT_EQ(s.at("calcn").at("inertia_kg_m2").get<std::vector<double>>(), (std::vector<double>{0.0014, 0.0039, 0.0041, 0, 0, 0}));
  EXPECT_EQ(s.at("toes").at("mass_center_m").get<std::vector<double>>(), (std::vector<double>{0.0346, 0.006, -0.0175}));
  EXPECT_EQ(segmentsJson().at("model_mass_kg").get<double>(), 75.16460000000001);
}

}  // namespace
}  // namespace lemmm::formats
