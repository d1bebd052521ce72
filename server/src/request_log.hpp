#pragma once
// Request ids and the structured (one JSON object per line) request log.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lemmm/service/json_writer.hpp"  // jsonString: log field values are raw JSON

namespace lemmm::server {

using namespace lemmm::service;  // the server speaks HTTP for the service's types

// A client's X-Request-Id is kept if it is 1-128 characters of [A-Za-z0-9._:-]; anything else (or none)
// gets a fresh random id (UUID version 4 text), so that ids stay safe to log and to echo.
bool acceptableRequestId(std::string_view id) noexcept;
std::string newRequestId();

// One log line: {"ts": ISO 8601 UTC with ms, "level": ..., "msg": ..., fields...}. `fields` values are
// raw JSON (use jsonString of json_writer.hpp for text). Written whole to stderr under a lock, so lines
// never interleave.
void logJson(std::string_view level, std::string_view msg, const std::vector<std::pair<std::string, std::string>>& fields);

}  // namespace lemmm::server
