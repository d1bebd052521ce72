// EMG channel names to muscles (core/src/emg_channels.cpp, data/emg/channel_names.json): the names of the
// two real recordings in ../shared/data/trials (walk45's gait2392 ids, task.c3d's lab labels) and the rules.
#include "lemmm/emg_channels.hpp"

#include <gtest/gtest.h>

#include "lemmm/errors.hpp"
#include "test_support.hpp"

namespace lemmm {
namespace {

const EmgChannelTable& table() {
  static const std::shared_ptr<const EmgChannelTable> t = loadEmgChannelTable(defaultEmgChannelTablePath(), test::bundledModel());
  return *t;
}

// "id@side" of every muscle the channel maps to, with weights summed.
std::string describe(std::string_view channel) {
  const Model& m = test::bundledModel();
  const auto match = matchChannel(table(), m, channel);
  if (!match) return "none";
  std::string s;
  double sum = 0.0;
  for (const ChannelTarget& t : match->muscles) {
    s += (s.empty() ? "" : "+") + m.muscles[t.muscle].id;
    sum += t.weight;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12) << channel;
  return s + (match->side ? (*match->side == Side::Right ? "@r" : "@l") : "@?");
}

TEST(EmgChannels, Walk45sGait2392Ids) {
  EXPECT_EQ(describe("soleus_r"), "soleus@r");
  EXPECT_EQ(describe("med_gas_r"), "med_gas@r");
  EXPECT_EQ(describe("lat_gas_r"), "lat_gas@r");
  EXPECT_EQ(describe("tib_ant_r"), "tib_ant@r");
  EXPECT_EQ(describe("semimem_r"), "semimem@r");
  EXPECT_EQ(describe("bifemlh_r"), "bifemlh@r");
  EXPECT_EQ(describe("vas_lat_r"), "vas_lat@r");
  EXPECT_EQ(describe("rect_fem_r"), "rect_fem@r");
  EXPECT_EQ(describe("vas_med_r"), "vas_med@r");
}

TEST(EmgChannels, TaskC3dsLabLabels) {
  EXPECT_EQ(describe("R_RF"), "rect_fem@r");
  EXPECT_EQ(describe("R_ST"), "semiten@r");
  EXPECT_EQ(describe("R_TA"), "tib_ant@r");
  EXPECT_EQ(describe("R_GL"), "lat_gas@r");
  EXPECT_EQ(describe("R_PE"), "per_long@r");
  EXPECT_EQ(describe("L_RF"), "rect_fem@l");
  EXPECT_EQ(describe("L_PE"), "per_long@l");
  for (const char* notEmg : {"Fx1", "Mz2", "Pin 1", "Pin 16"}) EXPECT_EQ(describe(notEmg), "none") << notEmg;
}

TEST(EmgChannels, NamesAbbreviationsAndSides) {
  EXPECT_EQ(describe("LGM"), "med_gas@l");
  EXPECT_EQ(describe("RVL"), "vas_lat@r");
  EXPECT_EQ(describe("SOL_r"), "soleus@r");
  EXPECT_EQ(describe("Right Soleus"), "soleus@r");
  EXPECT_EQ(describe("left_tibialis_anterior"), "tib_ant@l");
  EXPECT_EQ(describe("Tibialis Anterior"), "tib_ant@?");
  EXPECT_EQ(describe("gastrocnemius"), "med_gas+lat_gas@?");
  EXPECT_EQ(describe("medial_hamstrings-L"), "semimem+semiten@l");
  EXPECT_EQ(describe("GMAX"), "glut_max1+glut_max2+glut_max3@?");
  EXPECT_EQ(describe("gluteus_medius"), "glut_med1+glut_med2+glut_med3@?");
  // A name that starts with r or l keeps its letter when it is a name itself.
  EXPECT_EQ(describe("RF"), "rect_fem@?");
  EXPECT_EQ(describe("lat_gas"), "lat_gas@?");
  EXPECT_EQ(describe("LH"), "bifemlh@?");
  EXPECT_EQ(describe("tfl"), "tfl@?");
  EXPECT_EQ(describe("xyz"), "none");
}

TEST(EmgChannels, TheTableIsValidated) {
  const Model& m = test::bundledModel();
  EXPECT_THROW((void)parseEmgChannelTable(R"({"names": {"x": {"no_such_muscle": 1}}})", m), ModelError);
  EXPECT_THROW((void)parseEmgChannelTable(R"({"names": {"x": {"soleus": 0.5}}})", m), ModelError);
  EXPECT_THROW((void)parseEmgChannelTable(R"({"names": {"Sol": {"soleus": 1}}})", m), ModelError);
  EXPECT_EQ(parseEmgChannelTable(R"({"names": {"sol": {"soleus": 1}}})", m)->names.size(), 1u);
}

}  // namespace
}  // namespace lemmm
