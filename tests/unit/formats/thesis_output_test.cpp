// The thesis' output files (formats/src/thesis_output.cpp): the table of the 16 files against Subroutine
// Output and the bundled model, and the CSV writer.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <set>

#include "lemmm/formats/thesis.hpp"
#include "test_support.hpp"

namespace lemmm::formats {
namespace {

const ThesisOutputSeries& series(std::string_view file) {
  for (const auto& s : kThesisOutputSeries)
    if (s.file == file) return s;
  throw std::runtime_error("no thesis output file " + std::string(file));
}

TEST(ThesisOutput, TheSixteenFilesOfSubroutineOutput) {
  // Subroutine Output's Open statements (seed lines 1397-1425), each file once.
  const std::set<std::string_view> expected = {"Lmt",  "Vmt",   "Lm",     "Lt",     "Vm",     "theta",  "Fm",     "Ft",
                                               "Fdyn", "MForc", "MAhipx", "MAhipy", "MAhipz", "MAknee", "MAankz", "MAankx"};
  std::set<std::string_view> files;
  for (const auto& s : kThesisOutputSeries) EXPECT_TRUE(files.insert(s.file).second) << s.file;
  EXPECT_EQ(files, expected);
  EXPECT_EQ(series("Vm").quantity, "fiber_shortening_velocity");
  EXPECT_EQ(series("Vmt").quantity, "mt_shortening_velocity");
  EXPECT_EQ(series("MForc").quantity, "force");
  EXPECT_EQ(series("Fm").quantity, "static_force");
  EXPECT_EQ(series("theta").quantity, "coordinates");   // the generalized coordinates, not the pennation angle
  EXPECT_EQ(series("MAankz").component, "ankle_z");     // MAank(i,j,1), paired with Ankmom(i,1) (seed line 1879)
  EXPECT_EQ(series("MAankx").component, "subtalar_x");  // MAank(i,j,2), paired with Ankmom(i,2) (seed line 1878)
}

TEST(ThesisOutput, QuantitiesAndComponentsAreLemmmsNames) {
  const std::set<std::string_view> quantities = {
      "mt_length",    "mt_shortening_velocity", "fiber_length", "tendon_length", "fiber_shortening_velocity", "coordinates", "static_force",
      "tendon_force", "dynamic_force",          "force",        "moment_vectors"};
  for (const auto& s : kThesisOutputSeries) {
    EXPECT_TRUE(quantities.count(s.quantity)) << s.file << ": " << s.quantity;
    if (s.quantity != "moment_vectors") {
      EXPECT_EQ(s.component, "") << s.file;
      continue;
    }
    bool known = false;
    for (const auto& mc : kMomentComponents) known = known || mc.key == s.component;
    EXPECT_TRUE(known) << s.file << ": " << s.component;
  }
}

TEST(ThesisOutput, TheMomentFilesHoldTheMusclesThatCrossTheirJoint) {
  // MAhip(1000,27,3), MAknee(1000,13), MAank(1000,12,2): muscles 1-27, 21-33, 32-43 (IndForcPred, seed
  // lines 1863-1879). The bundled model gives the same muscles a moment vector at that joint.
  const Model& m = lemmm::test::bundledModel();
  ASSERT_EQ(m.muscles.size(), 43u);
  for (const auto& s : kThesisOutputSeries) {
    if (s.quantity != "moment_vectors") {
      EXPECT_EQ(s.first_muscle, s.file == "theta" ? 0 : 1) << s.file;
      EXPECT_EQ(s.last_muscle, s.file == "theta" ? 0 : 43) << s.file;
      continue;
    }
    const MomentJoint joint = s.component.starts_with("hip") ? MomentJoint::Hip : s.component == "knee_z" ? MomentJoint::Knee : MomentJoint::Ankle;
    for (const Muscle& mu : m.muscles)
      EXPECT_EQ(mu.hasMomentVector(joint), mu.number >= s.first_muscle && mu.number <= s.last_muscle)
          << s.file << ": muscle " << mu.number << " " << mu.id;
  }
}

TEST(ThesisOutput, ThetaHasTheEightGeneralizedCoordinates) {
  EXPECT_EQ(kThesisThetaColumns.size(), 8u);  // theta(1000,8), Format(9(F10.6,',')) with the time
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(kThesisThetaColumns[k], kCoordIds[k]);
  EXPECT_EQ(kThesisThetaColumns[4], "patella_angle");
  for (std::size_t k = 5; k < 8; ++k) EXPECT_EQ(kThesisThetaColumns[k], kCoordIds[k - 1]);
}

TEST(ThesisOutput, CsvWriterHeaderRowsAndShortestNumbers) {
  const std::vector<double> time = {0.0, 0.014};
  const std::vector<std::string> ids = {"glut_med1", "soleus"};
  const std::string csv =
      writeThesisOutputCsv(time, ids, [](std::size_t m, std::size_t f) { return m == 0 ? 0.1 * static_cast<double>(f + 1) : -1.0 / 3.0; });
  EXPECT_EQ(csv, "time,glut_med1,soleus\n0,0.1,-0.3333333333333333\n0.014,0.2,-0.3333333333333333\n");
  // Every number reads back as the same double.
  double v = 0.0;
  const std::string third = "-0.3333333333333333";
  std::from_chars(third.data(), third.data() + third.size(), v);
  EXPECT_EQ(v, -1.0 / 3.0);
  EXPECT_THROW(writeThesisOutputCsv(time, ids, [](std::size_t, std::size_t) { return std::nan(""); }), std::invalid_argument);
  EXPECT_EQ(writeThesisOutputCsv({}, ids, [](std::size_t, std::size_t) { return 0.0; }), "time,glut_med1,soleus\n");
}

}  // namespace
}  // namespace lemmm::formats
