// libFuzzer target: the request parser and validator (decodeRequest) on arbitrary bytes, for each endpoint.
// Invariants beyond "no crash, no sanitizer report": a refusal is a RequestError whose status is one the
// API documents and whose problem document is valid JSON; an accepted request is internally consistent
// (every series as long as time, outputs unique and computable by the endpoint).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "fuzz_support.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "lemmm/service/response_writer.hpp"

namespace {
using lemmm::fuzz::check;
const lemmm::Model& model() { return lemmm::fuzz::bundledModel(); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lemmm::service;
  if (size == 0) return 0;
  const Endpoint ep = static_cast<Endpoint>(data[0] % 3);  // first byte picks the endpoint
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  const RequestLimits limits{1000};
  try {
    const Request r = decodeRequest(model(), ep, body, limits);
    check(!r.sides.empty() && r.sides.size() <= 2);
    for (const auto& side : r.sides) check(side.trial.time_s == r.trial().time_s);
    const std::size_t n = r.trial().time_s.size();
    check(n >= 1 && n <= limits.max_frames);
    for (std::size_t i = 1; i < n; ++i) check(r.trial().time_s[i] > r.trial().time_s[i - 1]);
    for (const auto& s : r.trial().coordinates_rad) check(s.empty() || s.size() == n);
    for (const auto& s : r.trial().speeds_rad_s) check(s.empty() || s.size() == n);
    for (const auto& s : r.trial().torques_Nm) check(s.empty() || s.size() == n);
    for (std::size_t k = 1; k < r.outputs.size(); ++k) check(r.outputs[k - 1] < r.outputs[k]);
  } catch (const RequestError& e) {
    const Problem& p = e.problem();
    check(p.status == 400 || p.status == 413 || p.status == 422);
    const std::string doc = encodeProblem(p);
    const auto j = nlohmann::json::parse(doc);  // throws (and so fails the run) if not valid JSON
    check(j.at("status").get<int>() == p.status);
    for (const auto& item : p.errors) check(item.pointer.empty() || item.pointer[0] == '/');
  }
  return 0;
}
