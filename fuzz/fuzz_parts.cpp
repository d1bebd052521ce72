// libFuzzer target: the decoder of multipart requests (decodeParts) on arbitrary parts: OpenSim files,
// the thesis' input file, an options JSON part and an OpenSim ScaleSet (XML) subject. The input is split
// at NUL bytes into at most kMaxRequestParts + 1 parts; the first byte of each part chooses its name, so
// that unknown, repeated and missing parts are reached too. The first byte of the input picks the
// endpoint. A refusal must be a RequestError with a documented status, a valid problem document and
// items that name a part when a file caused them; an accepted request must be internally consistent.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "lemmm/service/response_writer.hpp"

namespace {
using lemmm::fuzz::check;
const lemmm::Model& model() { return lemmm::fuzz::bundledModel(); }
constexpr const char* kNames[] = {"kinematics", "kinetics", "options", "thesis", "subject", "kinematics", "kinetics", "other"};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lemmm::service;
  if (size < 2) return 0;
  const Endpoint ep = static_cast<Endpoint>(data[0] % 3);
  std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<RequestPart> parts;
  while (!rest.empty() && parts.size() <= kMaxRequestParts) {
    const std::size_t nul = rest.find('\0');
    const std::string_view piece = rest.substr(0, nul);
    rest = nul == std::string_view::npos ? std::string_view{} : rest.substr(nul + 1);
    if (piece.empty()) continue;
    parts.push_back({kNames[static_cast<unsigned char>(piece[0]) % 8], "fuzz", std::string(piece.substr(1))});
  }
  const RequestLimits limits{1000};
  try {
    const Request r = decodeParts(model(), ep, parts, limits);
    check(!r.sides.empty() && r.sides.size() <= 2);
    const std::size_t n = r.trial().time_s.size();
    check(n >= 1 && n <= limits.max_frames);
    for (const auto& side : r.sides) {
      check(side.trial.time_s == r.trial().time_s);
      for (const auto& s : side.trial.coordinates_rad) check(s.empty() || s.size() == n);
      for (const auto& s : side.trial.torques_Nm) check(s.empty() || s.size() == n);
    }
    for (std::size_t i = 1; i < n; ++i) check(r.trial().time_s[i] > r.trial().time_s[i - 1]);
    for (std::size_t k = 1; k < r.outputs.size(); ++k) check(r.outputs[k - 1] < r.outputs[k]);
  } catch (const RequestError& e) {
    const Problem& p = e.problem();
    check(p.status == 400 || p.status == 413 || p.status == 422);
    const auto j = nlohmann::json::parse(encodeProblem(p));  // throws (fails the run) if not valid JSON
    check(j.at("status").get<int>() == p.status);
    for (const auto& item : p.errors) {
      check(item.pointer.empty() || item.pointer[0] == '/');
      if (item.line > 0) check(!item.part.empty());
    }
  }
  return 0;
}
