// cli/src/messages.cpp: a failed trial's lines carry the server's problem items whole; the summary table.
#include "messages.hpp"

#include <gtest/gtest.h>

namespace lemmm::cli {
namespace {

TEST(Messages, AFileProblemNamesTheFileThePartTheLineTheColumnAndThePointer) {
  TrialSource t;
  t.name = "walk";
  t.kinematics = "in/walk_ik.mot";
  t.kinetics = "in/walk_id.sto";
  service::Problem p =
      service::makeProblem(service::ProblemKind::InvalidTrial, "The trial is not valid",
                           {{service::ItemCode::FileFormat, "/kinetics", "line 9, column 4: \"abc\" is not a number", "kinetics", 9, 4},
                            {service::ItemCode::OutOfRange, "/kinematics/knee_angle_r", "row 3: outside the model's range"}});
  EXPECT_EQ(problemLines(p, t),
            (std::vector<std::string>{
                "walk: error: in/walk_id.sto: line 9, column 4: \"abc\" is not a number (part kinetics, line 9, column 4, pointer /kinetics)",
                "walk: error: in/walk_ik.mot: /kinematics/knee_angle_r: row 3: outside the model's range"}));
  TrialSource j;
  j.name = "trial";
  j.json = "trial.json";
  p = service::makeProblem(service::ProblemKind::InvalidTrial, "",
                           {{service::ItemCode::NotANumber, "/coordinates/knee_angle/17", "must be a number"}});
  EXPECT_EQ(problemLines(p, j).front(), "trial: error: trial.json: /coordinates/knee_angle/17: must be a number");
  TrialSource k;
  k.name = "walk";
  k.kinematics = "in/walk_ik.mot";  // no kinetics: the problem is the trial's
  p = service::makeProblem(service::ProblemKind::InvalidTrial, "",
                           {{service::ItemCode::Missing, "/kinetics", "missing: /forces needs kinetics"},
                            {service::ItemCode::InvalidValue, "/options/solver", "must be"}});
  EXPECT_EQ(problemLines(p, k), (std::vector<std::string>{"walk: error: in/walk_ik.mot: /kinetics: missing: /forces needs kinetics",
                                                          "walk: error: options: /options/solver: must be"}));
  p = service::makeProblem(service::ProblemKind::TooManyFrames, "too many frames");
  EXPECT_EQ(problemLines(p, j).front().rfind("trial: error: ", 0), 0u);
}

TEST(Messages, WarningsListTheirMuscleSideAndFirstFrames) {
  service::Warning w{"tendon_strain_high", "tendon strain at or above 10 %", "soleus_l", {}, true, "l"};
  for (std::size_t f = 0; f < 20; ++f) w.frames.push_back(f);
  EXPECT_EQ(warningLines({w}, "walk").front(),
            "walk: warning: tendon_strain_high: tendon strain at or above 10 % (muscle soleus_l, side l, frames 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, "
            "11, ... (20 in all))");
  EXPECT_EQ(warningLines({{"speeds_derived", "derived", {}, {}, false, {}}}, "walk").front(), "walk: warning: speeds_derived: derived");
}

TEST(Messages, TheSummaryListsEveryTrialInColumns) {
  std::vector<TrialOutcome> o(2);
  o[0] = {"walk1", true, "r+l", 69, 10, 1.234};
  o[1] = {"bad", false, "", 0, std::nullopt, 0.004};
  EXPECT_EQ(summaryTable(o, 2.5, 2, 4),
            "trial  status  legs  frames  infeasible  time_s\n"
            "walk1  ok      r+l       69          10    1.23\n"
            "bad    failed  -          -           -    0.00\n"
            "2 trials: 1 ok, 1 failed; 2.50 s (--jobs 2, --threads 4)\n");
  EXPECT_EQ(outcomeLine(o[0]), "walk1: 69 frames (r+l), 10 infeasible, 1.23 s");
  EXPECT_EQ(outcomeLine(o[1]), "bad: failed, 0.00 s");
}

}  // namespace
}  // namespace lemmm::cli
