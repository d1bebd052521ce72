#pragma once
#include <cstddef>
#include <string>

#include "lemmm/model.hpp"

namespace lemmm::server {

struct ServerConfig {
  std::string host = "0.0.0.0";
  int port = 8080;
  std::size_t threads = 1;              // worker pool size
  std::size_t queue_capacity = 4096;    // pending frame chunks
  std::size_t connection_threads = 32;  // HTTP connections served at once
  std::size_t max_body_bytes = 16u << 20;
  std::string model_path;
};

// Serves until the process is stopped. Returns non-zero if the port cannot be bound.
int runServer(const ServerConfig& cfg, const Model& model, const std::string& openapi_yaml);

}  // namespace lemmm::server
