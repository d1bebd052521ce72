// cli/src/command_line.cpp: flags into a CliConfig, values checked, contradictions refused (UsageError).
#include "command_line.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace lemmm::cli {
namespace {

Parsed parse(std::initializer_list<const char*> args) {
  std::vector<const char*> argv = {"lemmm"};
  argv.insert(argv.end(), args.begin(), args.end());
  return parseCommandLine(static_cast<int>(argv.size()), argv.data());
}

std::string refusal(std::initializer_list<const char*> args) {
  try {
    parse(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CommandLine, OneTrialByItsFilesWithOptionFlags) {
  const CliConfig c = parse({"forces", "--kinematics", "walk_ik.mot", "--kinetics=walk_id.sto", "--criterion", "stress", "--exponent", "3",
                             "--reserve-torque", "2.5", "--heel-strike-l", "0.1,1.2", "--outputs", "force,activation", "-j", "3"})
                          .config;
  EXPECT_EQ(c.endpoint, service::Endpoint::Forces);
  EXPECT_EQ(c.kinematics, "walk_ik.mot");
  EXPECT_EQ(c.kinetics, "walk_id.sto");
  EXPECT_EQ(c.jobs, 3u);
  ASSERT_EQ(c.settings.size(), 5u);
  EXPECT_EQ(c.settings[0].pointer, "/options/criterion/type");
  EXPECT_EQ(c.settings[0].text, "stress");
  EXPECT_EQ(c.settings[1].pointer, "/options/criterion/exponent");
  EXPECT_EQ(c.settings[1].numbers, std::vector<double>{3.0});
  EXPECT_EQ(c.settings[2].pointer, "/options/reserves/optimal_torque_Nm");
  EXPECT_EQ(c.settings[3].pointer, "/events/heel_strike_l");
  EXPECT_EQ(c.settings[3].numbers, (std::vector<double>{0.1, 1.2}));
  EXPECT_EQ(c.settings[3].origin, "--heel-strike-l");
  EXPECT_EQ(c.settings[4].strings, (std::vector<std::string>{"force", "activation"}));
}

TEST(CommandLine, TablesAreNegotiatedAsTheServerDoes) {
  CliConfig c = parse({"geometry", "--trial", "t.json", "--format", "csv", "--quantity", "moment_arms", "--coordinate", "knee_angle"}).config;
  EXPECT_EQ(c.format, OutputFormat::Csv);
  EXPECT_EQ(c.table.quantity, service::Quantity::MomentArms);
  EXPECT_EQ(c.table.component, 3);  // knee_angle
  c = parse({"muscle-state", "--trial", "t.json", "--format", "sto"}).config;
  EXPECT_EQ(c.table.quantity, service::Quantity::StaticForce);  // the endpoint's default
  EXPECT_EQ(refusal({"geometry", "--trial", "t.json", "--format", "csv", "--quantity", "force"}),
            "--quantity: \"force\" is not computed by /geometry");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--format", "csv", "--quantity", "moment_vectors"}),
            "--component: moment_vectors needs --component hip_x, hip_y, hip_z, knee_z, ankle_z or subtalar_x");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--quantity", "force"}), "--quantity applies to --format csv and sto only");
}

TEST(CommandLine, BatchInputsAndDefaults) {
  const Parsed p = parse({"muscle-state", "trials/", "more/*_ik.mot", "--out", "results", "--threads", "2", "--emg-timing", "none", "-q"});
  EXPECT_EQ(p.config.inputs, (std::vector<std::string>{"trials/", "more/*_ik.mot"}));
  EXPECT_EQ(p.config.out_dir, "results");
  EXPECT_EQ(p.config.threads, 2u);
  EXPECT_EQ(p.config.jobs, 1u);
  EXPECT_TRUE(p.config.emg_timing_path.empty());
  EXPECT_TRUE(p.config.quiet);
  EXPECT_FALSE(p.config.model_path.empty());  // the bundled model
}

TEST(CommandLine, HelpAndVersionNeedNoCommand) {
  EXPECT_EQ(parse({"--help"}).action, Parsed::Action::Help);
  EXPECT_EQ(parse({"forces", "-h"}).action, Parsed::Action::Help);
  EXPECT_EQ(parse({"--version"}).action, Parsed::Action::Version);
  EXPECT_NE(helpText().find("--reserve-torque NM"), std::string::npos);
  EXPECT_EQ(versionText().rfind("lemmm ", 0), 0u);
}

TEST(CommandLine, BadCommandLinesAreRefusedWithTheirReason) {
  EXPECT_EQ(refusal({}), "no command: lemmm forces|geometry|muscle-state ...");
  EXPECT_EQ(refusal({"force", "--trial", "t.json"}), "unknown command \"force\": lemmm runs forces, geometry or muscle-state");
  EXPECT_EQ(refusal({"forces", "--trail", "t.json"}), "unknown flag --trail");
  EXPECT_EQ(refusal({"forces", "--trial"}), "--trial needs a value (FILE)");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--jobs", "0"}), "--jobs: bad value \"0\": must be a whole number from 1 to 256");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--exponent", "2x"}), "--exponent: bad value \"2x\": not a finite number");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--heel-strike", "0.1,,2"}),
            "--heel-strike: bad value \"0.1,,2\": an empty item in a comma-separated list");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--reserves=yes"}), "--reserves takes no value");
  EXPECT_EQ(refusal({"forces", "--format", "thesis", "--trial", "t.json"}), "--format thesis writes a folder per trial: give --out DIR");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--format", "csv", "--outputs", "force"}),
            "--outputs applies to --format json (csv and sto carry --quantity, thesis its 16 files)");
  EXPECT_EQ(refusal({"forces"}), "no trial: give --kinematics FILE (--kinetics FILE), --trial FILE, --thesis-input FILE or TRIAL...");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "dir/"}),
            "give one trial by --kinematics/--kinetics, --trial or --thesis-input, or TRIAL... for a batch, not both");
  EXPECT_EQ(refusal({"forces", "--trial", "t.json", "--thesis-input", "h.txt"}),
            "--kinematics/--kinetics, --trial and --thesis-input name one trial each: give one of them");
  EXPECT_EQ(refusal({"forces", "--kinetics", "walk_id.sto"}), "--kinetics needs --kinematics");
}

}  // namespace
}  // namespace lemmm::cli
