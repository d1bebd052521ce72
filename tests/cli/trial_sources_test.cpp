// cli/src/trial_sources.cpp: which trials a command line names, paired by name, on a scratch folder.
#include "trial_sources.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace lemmm::cli {
namespace {

namespace fs = std::filesystem;

class TrialSources : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lemmm-trial-sources-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string touch(const std::string& name) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
    return p.string();
  }
  CliConfig batch(std::vector<std::string> inputs, service::Endpoint e = service::Endpoint::Forces) {
    CliConfig c;
    c.endpoint = e;
    c.inputs = std::move(inputs);
    c.out_dir = (dir_ / "out").string();
    return c;
  }
  std::string refusal(const CliConfig& c) {
    try {
      findTrials(c);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  fs::path dir_;
};

TEST_F(TrialSources, AFolderPairsIkWithIdByNameAndTakesJsonTrials) {
  const std::string ik = touch("b_ik.mot"), id = touch("b_id.sto");
  const std::string json = touch("a.json");
  touch("notes.txt");
  touch("sub/c_ik.mot");  // subfolders are not searched
  const std::vector<TrialSource> t = findTrials(batch({dir_.string()}));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "a");
  EXPECT_EQ(t[0].json, json);
  EXPECT_EQ(t[1].name, "b");
  EXPECT_EQ(t[1].kinematics, ik);
  EXPECT_EQ(t[1].kinetics, id);
  EXPECT_TRUE(t[0].problem.empty() && t[1].problem.empty());
}

TEST_F(TrialSources, AnUnpairedFileIsATrialThatFailsNotACommandLineError) {
  touch("walk_ik.mot");
  touch("run_id.sto");
  std::vector<TrialSource> t = findTrials(batch({dir_.string()}));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].problem, "no kinematics file run_ik.mot beside " + (dir_ / "run_id.sto").string());
  EXPECT_EQ(t[1].problem, "no kinetics file walk_id.sto beside " + (dir_ / "walk_ik.mot").string() + " (forces needs the joint torques)");
  t = findTrials(batch({(dir_ / "walk_ik.mot").string()}, service::Endpoint::Geometry));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_TRUE(t[0].problem.empty()) << "geometry needs no kinetics";
}

TEST_F(TrialSources, GlobPatternsNameFilesAndTheSameFileTwiceIsOneTrial) {
  touch("x_ik.mot");
  touch("x_id.sto");
  touch("y_ik.mot");
  touch("y_id.sto");
  touch("folder_ik.mot/inner_ik.mot");  // a folder the pattern matches is passed over
  const std::vector<TrialSource> t = findTrials(batch({(dir_ / "*_ik.mot").string(), (dir_ / "*.sto").string()}));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "x");
  EXPECT_FALSE(t[0].kinetics.empty());
  EXPECT_EQ(t[1].name, "y");
  EXPECT_EQ(refusal(batch({(dir_ / "*.json").string()})), (dir_ / "*.json").string() + ": no file matches this pattern");
}

TEST_F(TrialSources, RefusesWhatCannotBeRunOrWouldOverwrite) {
  touch("w_ik.mot");
  touch("w_id.sto");
  touch("w.json");
  touch("other/w.json");
  touch("h.txt");
  fs::create_directories(dir_ / "empty");
  EXPECT_EQ(refusal(batch({(dir_ / "missing").string()})), (dir_ / "missing").string() + ": no such file or folder");
  EXPECT_NE(refusal(batch({(dir_ / "h.txt").string()})).find("not a trial file"), std::string::npos);
  EXPECT_NE(refusal(batch({(dir_ / "empty").string()})).find("no trial in this folder"), std::string::npos);
  EXPECT_NE(refusal(batch({dir_.string()})).find("two trials are named w"), std::string::npos);  // w.json and the w pair
  EXPECT_NE(refusal(batch({(dir_ / "w.json").string(), (dir_ / "other/w.json").string()})).find("two trials are named w"), std::string::npos);
  CliConfig c = batch({(dir_ / "w.json").string()});
  c.out_dir = dir_.string();  // w.json's result would be w.json itself
  EXPECT_NE(refusal(c).find("would overwrite the trial's own file"), std::string::npos);
  c = batch({(dir_ / "w.json").string(), touch("v.json")});
  c.out_dir.clear();
  EXPECT_NE(refusal(c).find("give --out DIR"), std::string::npos);
}

TEST_F(TrialSources, OneTrialByItsFlagsIsNamedAfterItsFile) {
  CliConfig c;
  c.kinematics = touch("walk_ik.mot");
  EXPECT_EQ(findTrials(c).front().name, "walk");
  c = CliConfig{};
  c.thesis_input = touch("appendix_h.txt");
  EXPECT_EQ(findTrials(c).front().name, "appendix_h");
  c = CliConfig{};
  c.trial_json = (dir_ / "nope.json").string();
  EXPECT_EQ(refusal(c), c.trial_json + ": no such file");
}

}  // namespace
}  // namespace lemmm::cli
