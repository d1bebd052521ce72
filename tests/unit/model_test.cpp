// The model file's loader (every rejection names the field) and the bundled model's content against the
// thesis (Table 4.4, Table 4.2, Appendix C/D and a handful of path points read off Appendix F by hand).
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace lemmm {
namespace {

using nlohmann::json;

json bundledJson() {
  std::ifstream in(defaultModelPath());
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

std::string rejectionPointer(const json& doc) {
  try {
    parseModel(doc.dump());
  } catch (const ModelError& e) {
    return e.pointer();
  }
  return "<accepted>";
}

TEST(ModelLoader, AcceptsTheBundledModel) {
  const auto m = loadModel(defaultModelPath());
  EXPECT_EQ(m->muscles.size(), 43u);
  EXPECT_EQ(m->name, "LEMMM");
}

TEST(ModelLoader, RejectsAnUnknownBodyNamingTheField) {
  json d = bundledJson();
  d["muscles"][4]["path"][1]["body"] = "fibula";
  EXPECT_EQ(rejectionPointer(d), "/muscles/4/path/1/body");
}

// Found by fuzz_model: a number beyond double range escaped the loader as nlohmann's out_of_range (a
// crash at start-up) instead of a ModelError.
TEST(ModelLoader, RejectsNumbersBeyondDoubleRangeAsAModelError) {
  EXPECT_THROW(parseModel("111e21212220002200000 0A"), ModelError);
  std::string text = bundledJson().dump();
  text.replace(text.find("550.0"), 5, "5e999");
  EXPECT_THROW(parseModel(text), ModelError);
}

TEST(ModelLoader, RejectsUnsortedSplineKnots) {
  json d = bundledJson();
  auto& k = d["knee_splines"]["tibia_patella_x"]["knee_angle_rad"];
  std::swap(k[2], k[3]);
  EXPECT_EQ(rejectionPointer(d), "/knee_splines/tibia_patella_x/knee_angle_rad/3");
  json c = bundledJson();
  auto& x = c["curves"]["passive_force_length"]["x_norm_fiber_length"];
  x[5] = x[4];
  EXPECT_EQ(rejectionPointer(c), "/curves/passive_force_length/x_norm_fiber_length/5");
}

TEST(ModelLoader, RejectsAMuscleWithFewerThanTwoPoints) {
  json d = bundledJson();
  d["muscles"][0]["path"].erase(1);
  EXPECT_EQ(rejectionPointer(d), "/muscles/0/path");
}

TEST(ModelLoader, RejectsAMissingParameter) {
  json d = bundledJson();
  d["muscles"][21].erase("tendon_slack_length_m");
  EXPECT_EQ(rejectionPointer(d), "/muscles/21/tendon_slack_length_m");
  json e = bundledJson();
  e["muscles"][3]["max_isometric_force_N"] = -5.0;
  EXPECT_EQ(rejectionPointer(e), "/muscles/3/max_isometric_force_N");
  json f = bundledJson();
  f["joints"]["ankle"].erase("axis");
  EXPECT_EQ(rejectionPointer(f), "/joints/ankle/axis");
}

TEST(ModelLoader, RejectsDuplicateIds) {
  json d = bundledJson();
  d["muscles"][7]["id"] = d["muscles"][6]["id"];
  EXPECT_EQ(rejectionPointer(d), "/muscles/7/id");
}

TEST(ModelLoader, RejectsOtherBrokenFiles) {
  EXPECT_EQ(rejectionPointer(json::array()), "");
  json d = bundledJson();
  d["muscles"] = json::array();  // a model has 1 to 43 muscles (the tests' tiny models have 2 or 3)
  EXPECT_EQ(rejectionPointer(d), "/muscles");
  json many = bundledJson();
  many["muscles"].push_back(many["muscles"][0]);
  many["muscles"][43]["number"] = 44;
  many["muscles"][43]["id"] = "glut_med1_copy";
  EXPECT_EQ(rejectionPointer(many), "/muscles");
  json w = bundledJson();
  w["muscles"][20]["path"][1]["active_when"]["coordinate"] = "hip_flexion";
  EXPECT_EQ(rejectionPointer(w), "/muscles/20/path/1/active_when/coordinate");
  json r = bundledJson();
  r["coordinates"][3]["range_rad"] = json::array({0.5, -0.5});
  EXPECT_EQ(rejectionPointer(r), "/coordinates/3/range_rad");
  EXPECT_THROW(parseModel("{ not json"), ModelError);
  EXPECT_THROW(loadModel("/nonexistent/model.json"), ModelError);
}

// Table 4.4 as printed in the thesis (F_o^M N, L_o^M cm, alpha_0 deg, L_s^T cm), typed independently of
// the JSON.
struct T44 {
  const char* id;
  double F, Lo_cm, a_deg, Ls_cm;
};
constexpr T44 kTable44[43] = {
    {"glut_med1", 550, 5.4, 8, 7.8},   {"glut_med2", 380, 8.4, 0, 5.3},  {"glut_med3", 435, 6.5, 19, 5.3},  {"glut_min1", 180, 6.8, 10, 1.6},
    {"glut_min2", 190, 5.6, 0, 2.6},   {"glut_min3", 215, 3.8, 1, 5.1},  {"glut_max1", 380, 14.2, 5, 12.5}, {"glut_max2", 550, 14.7, 0, 12.7},
    {"glut_max3", 370, 14.4, 5, 14.5}, {"add_mag1", 345, 8.7, 5, 6.0},   {"add_mag2", 310, 12.1, 3, 13.0},  {"add_mag3", 445, 13.1, 5, 26.0},
    {"add_long", 420, 13.8, 6, 11.0},  {"add_brev", 285, 13.3, 0, 2.0},  {"pect", 175, 13.3, 0, 0.1},       {"iliacus", 430, 10.0, 7, 9.0},
    {"psoas", 370, 10.4, 8, 13.0},     {"quad_fem", 255, 5.4, 0, 2.4},   {"gem", 110, 2.4, 0, 3.9},         {"peri", 295, 2.6, 10, 11.5},
    {"rect_fem", 780, 8.4, 5, 34.6},   {"semimem", 1030, 8.0, 15, 35.9}, {"semiten", 330, 20.1, 5, 26.2},   {"bifemlh", 720, 10.9, 0, 34.1},
    {"grac", 110, 35.2, 3, 14.0},      {"sar", 105, 57.9, 0, 4.0},       {"tfl", 155, 9.5, 3, 42.5},        {"vas_med", 1295, 8.9, 5, 12.6},
    {"vas_int", 1235, 8.7, 3, 13.6},   {"vas_lat", 1870, 8.4, 5, 15.7},  {"bifemsh", 400, 17.3, 23, 10.0},  {"med_gas", 1115, 4.5, 17, 40.8},
    {"lat_gas", 490, 6.4, 8, 38.5},    {"soleus", 2830, 3.0, 25, 26.8},  {"tib_post", 1270, 3.1, 12, 31.0}, {"tib_ant", 600, 9.8, 5, 22.3},
    {"flex_dig", 310, 3.4, 7, 40.0},   {"flex_hal", 320, 4.3, 10, 38.0}, {"per_brev", 350, 5.0, 5, 16.1},   {"per_long", 755, 4.9, 10, 34.5},
    {"per_tert", 90, 7.9, 13, 10.0},   {"ext_dig", 340, 10.2, 8, 34.5},  {"ext_hal", 110, 11.1, 6, 30.5}};

TEST(BundledModel, ParametersEqualTable44) {
  const Model& m = test::bundledModel();
  ASSERT_EQ(m.muscles.size(), 43u);
  for (int i = 0; i < 43; ++i) {
    const Muscle& mu = m.muscles[static_cast<std::size_t>(i)];
    const T44& t = kTable44[i];
    SCOPED_TRACE(mu.id);
    EXPECT_EQ(mu.number, i + 1);
    EXPECT_EQ(mu.id, t.id);
    EXPECT_DOUBLE_EQ(mu.params.max_isometric_force_N, t.F);
    EXPECT_NEAR(mu.params.optimal_fiber_length_m, t.Lo_cm / 100.0, 1e-15);
    EXPECT_NEAR(mu.params.pennation_angle_rad, t.a_deg * M_PI / 180.0, 1e-15);
    EXPECT_NEAR(mu.params.tendon_slack_length_m, t.Ls_cm / 100.0, 1e-15);
  }
}

TEST(BundledModel, PathPointsCheckedByHandAgainstAppendixF) {
  const Model& m = test::bundledModel();
  auto point = [&](const char* id, std::size_t k) -> const PathPoint& { return m.muscles[static_cast<std::size_t>(*m.muscleIndex(id))].path[k]; };
  // GMed1: Origin /-0.0408, 0.0304, 0.1209/ pelvis, Insertion /-0.0218, -0.0117, 0.0555/ femur.
  EXPECT_EQ(point("glut_med1", 0).body, Body::Pelvis);
  EXPECT_TRUE(point("glut_med1", 0).location_m.isApprox(Vec3(-0.0408, 0.0304, 0.1209)));
  EXPECT_EQ(point("glut_med1", 1).body, Body::Femur);
  EXPECT_TRUE(point("glut_med1", 1).location_m.isApprox(Vec3(-0.0218, -0.0117, 0.0555)));
  // RF: Wrp /0.0334, -0.4030, 0.0019/ femur, only when -3.0 < knee < -1.46 (both ends open).
  const PathPoint& rfWrap = point("rect_fem", 1);
  EXPECT_EQ(rfWrap.body, Body::Femur);
  EXPECT_TRUE(rfWrap.location_m.isApprox(Vec3(0.0334, -0.4030, 0.0019)));
  ASSERT_TRUE(rfWrap.active.has_value());
  EXPECT_DOUBLE_EQ(rfWrap.active->min_rad, -3.0);
  EXPECT_DOUBLE_EQ(rfWrap.active->max_rad, -1.46);
  EXPECT_FALSE(rfWrap.active->min_inclusive);
  EXPECT_FALSE(rfWrap.active->max_inclusive);
  EXPECT_EQ(point("rect_fem", 2).body, Body::Patella);
  // VasMed: Wrp1 in both branches: (-3.0, -1.78) U [-1.78, -1.21] = (-3.0, -1.21]; Wrp2 only (-3.0, -1.78).
  const PathPoint& vm1 = point("vas_med", 2);
  const PathPoint& vm2 = point("vas_med", 3);
  ASSERT_TRUE(vm1.active && vm2.active);
  EXPECT_DOUBLE_EQ(vm1.active->max_rad, -1.21);
  EXPECT_TRUE(vm1.active->max_inclusive);
  EXPECT_DOUBLE_EQ(vm2.active->max_rad, -1.78);
  EXPECT_FALSE(vm2.active->max_inclusive);
  // MedGas: O femur, Wrp femur (-0.77 <= knee <= 0.10), Oe tibia, I /0.0044, 0.0310, -0.0053/ calcaneus.
  const PathPoint& mgWrap = point("med_gas", 1);
  ASSERT_TRUE(mgWrap.active);
  EXPECT_TRUE(mgWrap.active->min_inclusive && mgWrap.active->max_inclusive);
  EXPECT_DOUBLE_EQ(mgWrap.active->min_rad, -0.77);
  EXPECT_DOUBLE_EQ(mgWrap.active->max_rad, 0.10);
  EXPECT_EQ(point("med_gas", 2).body, Body::Tibia);
  EXPECT_TRUE(point("med_gas", 3).location_m.isApprox(Vec3(0.0044, 0.0310, -0.0053)));
  // FlexDig: O, Oe (tibia), three heel points (calcaneus), Ie2, Ie1, I (toes); H2 /0.0708, 0.0176, -0.0263/.
  const Muscle& fd = m.muscles[static_cast<std::size_t>(*m.muscleIndex("flex_dig"))];
  ASSERT_EQ(fd.path.size(), 8u);
  EXPECT_EQ(fd.path[3].body, Body::Calcaneus);
  EXPECT_TRUE(fd.path[3].location_m.isApprox(Vec3(0.0708, 0.0176, -0.0263)));
  EXPECT_EQ(fd.path[7].body, Body::Toes);
  EXPECT_TRUE(fd.path[7].location_m.isApprox(Vec3(0.0441, -0.0060, 0.0242)));
  // TFL: O pelvis, Oe and Ie femur, I tibia /0.0060, -0.0487, 0.0297/.
  EXPECT_EQ(point("tfl", 2).body, Body::Femur);
  EXPECT_TRUE(point("tfl", 3).location_m.isApprox(Vec3(0.0060, -0.0487, 0.0297)));
  // Soleus: O /-0.0024, -0.1533, 0.0071/ tibia.
  EXPECT_TRUE(point("soleus", 0).location_m.isApprox(Vec3(-0.0024, -0.1533, 0.0071)));
}

TEST(BundledModel, JointsTranslationsAndConstants) {
  const Model& m = test::bundledModel();
  // Table 4.2
  EXPECT_TRUE(m.hip_translation_m.isApprox(Vec3(-0.0707, -0.0661, 0.0835)));
  EXPECT_TRUE(m.ankle_translation_m.isApprox(Vec3(0.0, -0.43, 0.0)));
  EXPECT_TRUE(m.subtalar_translation_m.isApprox(Vec3(-0.04877, -0.04195, 0.00792)));
  EXPECT_TRUE(m.mtp_translation_m.isApprox(Vec3(0.1788, -0.0020, 0.00108)));
  EXPECT_DOUBLE_EQ(m.knee.tibia_patella_z_m, 0.0024);
  // Appendix C, as printed; the loader normalises (the printed subtalar axis has norm 0.992).
  EXPECT_TRUE(m.subtalar_axis_printed.isApprox(Vec3(0.781, 0.600, -0.120)));
  EXPECT_NEAR(m.subtalar_axis_printed.norm(), 0.992, 5e-4);
  EXPECT_NEAR(m.subtalar_axis.norm(), 1.0, 1e-15);
  EXPECT_NEAR(m.ankle_axis.norm(), 1.0, 1e-15);
  EXPECT_NEAR(m.mtp_axis.norm(), 1.0, 1e-15);
  EXPECT_TRUE(m.mtp_axis_printed.isApprox(Vec3(-0.581, 0.0, 0.814)));
  // Appendix D
  EXPECT_DOUBLE_EQ(m.film_factor[0], 0.9904);
  EXPECT_DOUBLE_EQ(m.film_factor[1], 1.2517);
  EXPECT_DOUBLE_EQ(m.film_factor[2], 1.2280);
  // Curves: Block Data sizes
  EXPECT_EQ(m.curves.active_force_length.knots().size(), 17u);
  EXPECT_EQ(m.curves.passive_force_length.knots().size(), 13u);
  EXPECT_EQ(m.curves.force_velocity.knots().size(), 18u);
  EXPECT_DOUBLE_EQ(m.mt.tendon_stiffness_numerator, 37.5);
}

TEST(BundledModel, CrossedCoordinatesFollowTheBodies) {
  const Model& m = test::bundledModel();
  auto crosses = [&](const char* id) { return m.muscles[static_cast<std::size_t>(*m.muscleIndex(id))].crosses; };
  const auto gmed = crosses("glut_med1");
  EXPECT_TRUE(gmed[kHipFlexion] && gmed[kHipAdduction] && gmed[kHipRotation]);
  EXPECT_FALSE(gmed[kKneeAngle] || gmed[kAnkleAngle]);
  const auto rf = crosses("rect_fem");
  EXPECT_TRUE(rf[kHipFlexion] && rf[kKneeAngle]);
  EXPECT_FALSE(rf[kAnkleAngle]);
  const auto mg = crosses("med_gas");
  EXPECT_TRUE(mg[kKneeAngle] && mg[kAnkleAngle] && mg[kSubtalarAngle]);
  EXPECT_FALSE(mg[kHipFlexion] || mg[kMtpAngle]);
  const auto ed = crosses("ext_dig");
  EXPECT_TRUE(ed[kAnkleAngle] && ed[kSubtalarAngle] && ed[kMtpAngle]);
  const auto sol = crosses("soleus");
  EXPECT_FALSE(sol[kMtpAngle] || sol[kKneeAngle]);
}

}  // namespace
}  // namespace lemmm
