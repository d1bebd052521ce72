#pragma once
// lemmm-server's command line and environment: every flag has a LEMMM_* variable, the flag wins; flags are
// given as `--port 8080` or `--port=8080`. (main.cpp runs what this decides.)
#include <functional>
#include <string>
#include <vector>

#include "http_server.hpp"

namespace lemmm::server {

using namespace lemmm::service;  // the server speaks HTTP for the service's types

struct ParsedFlags {
  enum class Action { Serve, Probe, Help, Version, Error } action = Action::Serve;
  std::string probe_path = "/livez";  // --probe[=PATH]
  std::string error;                  // Action::Error: what was wrong (exit status 2)
};

// Reads the environment (through getenv, so that tests can give their own) and then argv[1..argc) into
// cfg, whose fields hold the defaults on entry.
ParsedFlags parseServerFlags(int argc, const char* const* argv, ServerConfig& cfg, const std::function<const char*(const char*)>& getenv);

// `lemmm-server --help`: every flag with its variable and default.
std::string usageText();

}  // namespace lemmm::server
