// lemmm-server's flags (server_flags.cpp): `--flag value` and `--flag=value`, the LEMMM_* variables under
// them, --help listing every flag, and the refusals.
#include "server_flags.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace lemmm::server {
namespace {

struct Parsed {
  ServerConfig cfg;
  ParsedFlags flags;
};

Parsed parse(std::vector<std::string> args, std::map<std::string, std::string> env = {}) {
  args.insert(args.begin(), "lemmm-server");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  Parsed r;
  r.flags = parseServerFlags(static_cast<int>(argv.size()), argv.data(), r.cfg, [&env](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
  return r;
}

TEST(ServerFlags, BothSyntaxesSetTheSameFields) {
  const Parsed spaced = parse({"--port", "9001", "--threads", "3", "--shutdown-delay-s", "1.5", "--admin-port", "9002", "--solvers", "dual_newton",
                               "--cors-origins", "https://a.example,https://b.example", "--ready-queue-threshold", "10"});
  const Parsed joined = parse({"--port=9001", "--threads=3", "--shutdown-delay-s=1.5", "--admin-port=9002", "--solvers=dual_newton",
                               "--cors-origins=https://a.example,https://b.example", "--ready-queue-threshold=10"});
  for (const Parsed* r : {&spaced, &joined}) {
    EXPECT_EQ(r->flags.action, ParsedFlags::Action::Serve) << r->flags.error;
    EXPECT_EQ(r->cfg.port, 9001);
    EXPECT_EQ(r->cfg.threads, 3u);
    EXPECT_DOUBLE_EQ(r->cfg.shutdown_delay_s, 1.5);
    EXPECT_EQ(r->cfg.admin_port, 9002);
    EXPECT_FALSE(r->cfg.allow_ipopt);
    EXPECT_EQ(r->cfg.cors_origins, (std::vector<std::string>{"https://a.example", "https://b.example"}));
    EXPECT_EQ(r->cfg.ready_queue_threshold, 10u);
  }
  // A value holding '=' is taken whole after the first one.
  EXPECT_EQ(parse({"--model=/data/a=b.json"}).cfg.model_path, "/data/a=b.json");
}

TEST(ServerFlags, DefaultsAndEnvironmentUnderFlags) {
  const Parsed d = parse({});
  EXPECT_EQ(d.cfg.port, 8080);
  EXPECT_DOUBLE_EQ(d.cfg.shutdown_delay_s, 5.0);
  EXPECT_DOUBLE_EQ(d.cfg.drain_timeout_s, 30.0);
  EXPECT_EQ(d.cfg.admin_port, 0);
  EXPECT_TRUE(d.cfg.allow_ipopt);
  const Parsed e =
      parse({"--port=9100"},
            {{"LEMMM_PORT", "9000"}, {"LEMMM_SHUTDOWN_DELAY_S", "0"}, {"LEMMM_SOLVERS", "dual_newton,ipopt"}, {"LEMMM_AUTH_TOKEN", "s3cret"}});
  EXPECT_EQ(e.cfg.port, 9100);  // the flag wins
  EXPECT_DOUBLE_EQ(e.cfg.shutdown_delay_s, 0.0);
  EXPECT_TRUE(e.cfg.allow_ipopt);
  EXPECT_EQ(e.cfg.auth_token, "s3cret");
  EXPECT_EQ(parse({}, {{"LEMMM_PORT", "x"}}).flags.action, ParsedFlags::Action::Error);
}

TEST(ServerFlags, ProbeVersionHelpAndRefusals) {
  EXPECT_EQ(parse({"--probe"}).flags.probe_path, "/livez");
  const Parsed p = parse({"--probe=/readyz", "--port=9000"});
  EXPECT_EQ(p.flags.action, ParsedFlags::Action::Probe);
  EXPECT_EQ(p.flags.probe_path, "/readyz");
  EXPECT_EQ(p.cfg.port, 9000);
  EXPECT_EQ(parse({"--version"}).flags.action, ParsedFlags::Action::Version);
  EXPECT_EQ(parse({"--help"}).flags.action, ParsedFlags::Action::Help);
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{{"--port"},
                                                                                   {"--port="},
                                                                                   {"--port=0"},
                                                                                   {"--port", "x"},
                                                                                   {"--nope=1"},
                                                                                   {"port=1"},
                                                                                   {"--threads=-1"},
                                                                                   {"--solvers=ipopt"},
                                                                                   {"--solvers=dual_newton,cplex"},
                                                                                   {"--shutdown-delay-s=-1"},
                                                                                   {"--probe=readyz"},
                                                                                   {"--log-requests=maybe"}}) {
    const Parsed r = parse(bad);
    EXPECT_EQ(r.flags.action, ParsedFlags::Action::Error) << bad[0];
    EXPECT_FALSE(r.flags.error.empty());
  }
}

TEST(ServerFlags, HelpListsEveryFlagAndItsVariable) {
  const std::string help = usageText();
  for (const char* flag : {"port",
                           "host",
                           "admin-port",
                           "model",
                           "emg-timing",
                           "threads",
                           "solvers",
                           "queue-capacity",
                           "ready-queue-threshold",
                           "connection-threads",
                           "max-body-bytes",
                           "max-inflight-body-bytes",
                           "max-frames",
                           "request-timeout-s",
                           "read-timeout-s",
                           "keep-alive-requests",
                           "keep-alive-timeout-s",
                           "shutdown-delay-s",
                           "drain-timeout-s",
                           "auth-token-file",
                           "cors-origins",
                           "log-requests",
                           "probe[=PATH]",
                           "version",
                           "help"})
    EXPECT_NE(help.find(std::string("--") + flag + " "), std::string::npos) << flag;
  // Every flag line names its variable, and every variable is one the parser reads.
  // (Lines are split by hand: GCC 12's <regex> trips -Wmaybe-uninitialized under the sanitizers.)
  int flags = 0;
  std::istringstream lines(help);
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind("  --", 0) != 0) continue;
    const std::size_t env = l.find("[env LEMMM_");
    if (env == std::string::npos) continue;
    std::string expected = "LEMMM_" + l.substr(4, l.find(' ', 4) - 4);
    for (char& c : expected) c = c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(l.substr(env + 5, l.find(']', env) - env - 5), expected) << l;
    ++flags;
  }
  EXPECT_EQ(flags, 22);
}

}  // namespace
}  // namespace lemmm::server
