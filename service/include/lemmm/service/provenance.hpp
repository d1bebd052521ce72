#pragma once
// Where a response comes from (issue 15): the build (server and API versions, git commit: one place,
// cmake/BuildInfo.cmake), the model file and the effective options of the request. Compute responses
// carry it as `meta` (JSON), as header lines of a Storage table and as the X-Lemmm-Meta header of both
// tables (docs/api.md "Provenance").
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/service/api.hpp"
#include "lemmm/service/json_writer.hpp"

namespace lemmm::service {

struct BuildInfo {
  std::string_view server_version;  // project(lemmm VERSION ...)
  std::string_view api_version;     // LEMMM_API_VERSION: the "1" of /v1/
  std::string_view git_commit;      // "" when unknown
};
[[nodiscard]] const BuildInfo& buildInfo() noexcept;
// "lemmm-server 0.1.0 (API v1, commit 0123abc...)": `lemmm-server --version` (and `lemmm --version` with
// its own program name).
[[nodiscard]] std::string versionText(std::string_view program = "lemmm-server");

// Lower-case hex SHA-256 of bytes (OpenSSL's libcrypto).
[[nodiscard]] std::string sha256Hex(std::string_view bytes);

// The served model: its name and the SHA-256 of its file's bytes, so that two model files are told apart.
struct Provenance {
  std::string model_name;
  std::string model_sha256;
};

// The `meta` member of a compute response (key and value).
void writeMeta(JsonWriter& w, const Provenance& p, const Request& request);
// The same, as one line of JSON with only ASCII characters (the X-Lemmm-Meta header of tables).
[[nodiscard]] std::string metaHeader(const Provenance& p, const Request& request);
// The same as key=value lines of a Storage header (lemmm_server_version=0.1.0, ...), in order.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> metaHeaderLines(const Provenance& p, const Request& request);

}  // namespace lemmm::service
