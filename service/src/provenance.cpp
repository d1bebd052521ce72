#include "lemmm/service/provenance.hpp"

#include <openssl/evp.h>

#include <array>
#include <cstdio>
#include <stdexcept>

#include "lemmm_build_config.hpp"

namespace lemmm::service {
namespace {

constexpr BuildInfo kBuild{LEMMM_SERVER_VERSION, LEMMM_API_VERSION, LEMMM_GIT_COMMIT};

std::string_view criterionName(CriterionType t) {
  switch (t) {
    case CriterionType::Activation: return "activation";
    case CriterionType::Stress: return "stress";
    case CriterionType::MinMax: return "minmax";
  }
  return "activation";
}
std::string_view solverName(SolverKind s) { return s == SolverKind::Ipopt ? "ipopt" : "dual_newton"; }

// A value of a Storage header line: one line, no blanks at its ends.
std::string headerValue(std::string_view v) {
  std::string out;
  for (char c : v) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
  const auto b = out.find_first_not_of(' '), e = out.find_last_not_of(' ');
  return b == std::string::npos ? std::string("-") : out.substr(b, e - b + 1);
}

}  // namespace

const BuildInfo& buildInfo() noexcept { return kBuild; }

std::string versionText(std::string_view program) {
  std::string s(program);
  s.append(" ").append(kBuild.server_version).append(" (API v").append(kBuild.api_version);
  s.append(", commit ").append(kBuild.git_commit.empty() ? std::string_view("unknown") : kBuild.git_commit).append(")");
  return s;
}

std::string sha256Hex(std::string_view bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md.data(), &n, EVP_sha256(), nullptr) != 1 || n != 32)
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  std::string hex(2 * n, '0');
  static constexpr char kDigits[] = "0123456789abcdef";
  for (unsigned int i = 0; i < n; ++i) {
    hex[2 * i] = kDigits[md[i] >> 4];
    hex[2 * i + 1] = kDigits[md[i] & 15];
  }
  return hex;
}

void writeMeta(JsonWriter& w, const Provenance& p, const Request& r) {
  w.key("meta");
  w.object([&] {
    w.member("api_version", kBuild.api_version);
    w.member("server_version", kBuild.server_version);
    if (!kBuild.git_commit.empty()) w.member("git_commit", kBuild.git_commit);
    w.key("model");
    w.object([&] {
      w.member("name", p.model_name);
      w.member("sha256", p.model_sha256);
    });
    if (r.subject) {
      w.key("subject");
      w.object([&] {
        w.member("form", r.subject->form);
        w.member("sha256", sha256Hex(r.subject->key));
      });
    }
    w.key("sides");
    w.arrayOf(r.sides, [&](const SideRequest& s) { w.value(sideKey(s.side)); });
    if (r.endpoint == Endpoint::Forces) {
      const ForceOptions& o = r.options;
      w.key("options");
      w.object([&] {
        w.member("criterion", criterionName(o.criterion.type));
        if (o.criterion.type != CriterionType::MinMax) w.member("exponent", o.criterion.exponent);
        w.member("solver", solverName(o.solver));
        w.key("reserves");
        w.object([&] {
          w.member("enabled", o.reserves.enabled);
          w.member("optimal_torque_Nm", o.reserves.optimal_torque_Nm);
        });
      });
    }
  });
}

std::string metaHeader(const Provenance& p, const Request& r) {
  const std::string json = writeToString([&](JsonWriter& w) {
    w.beginObject();
    writeMeta(w, p, r);
    w.endObject();
  });
  // {"meta":{...}} -> {...}
  return asciiJson(std::string_view(json).substr(8, json.size() - 9));
}

std::vector<std::pair<std::string, std::string>> metaHeaderLines(const Provenance& p, const Request& r) {
  std::vector<std::pair<std::string, std::string>> lines = {
      {"lemmm_api_version", std::string(kBuild.api_version)},
      {"lemmm_server_version", std::string(kBuild.server_version)},
  };
  if (!kBuild.git_commit.empty()) lines.emplace_back("lemmm_git_commit", kBuild.git_commit);
  lines.emplace_back("lemmm_model", headerValue(p.model_name));
  lines.emplace_back("lemmm_model_sha256", p.model_sha256);
  if (r.subject) lines.emplace_back("lemmm_subject_sha256", sha256Hex(r.subject->key));
  std::string sides;
  for (const SideRequest& s : r.sides) sides.append(sides.empty() ? "" : ",").append(sideKey(s.side));
  lines.emplace_back("lemmm_sides", sides);
  if (r.endpoint == Endpoint::Forces) {
    const ForceOptions& o = r.options;
    lines.emplace_back("lemmm_criterion", criterionName(o.criterion.type));
    if (o.criterion.type != CriterionType::MinMax) lines.emplace_back("lemmm_exponent", formatNumber(o.criterion.exponent));
    lines.emplace_back("lemmm_solver", solverName(o.solver));
    lines.emplace_back("lemmm_reserves", o.reserves.enabled ? formatNumber(o.reserves.optimal_torque_Nm) : std::string("off"));
  }
  return lines;
}

}  // namespace lemmm::service
