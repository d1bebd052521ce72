// Request ids, the structured log's string encoding, and the Prometheus metrics text.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <cstring>
#include <set>
#include <sstream>
#include <thread>

#include "metrics.hpp"
#include "request_log.hpp"

namespace lemmm::server {
namespace {

TEST(RequestId, ClientIdsAreKeptOnlyWhenSafe) {
  EXPECT_TRUE(acceptableRequestId("abc-123_X.y:z"));
  EXPECT_TRUE(acceptableRequestId(std::string(128, 'a')));
  EXPECT_FALSE(acceptableRequestId(""));
  EXPECT_FALSE(acceptableRequestId(std::string(129, 'a')));
  EXPECT_FALSE(acceptableRequestId("a b"));
  EXPECT_FALSE(acceptableRequestId("a\r\nSet-Cookie: x"));
  EXPECT_FALSE(acceptableRequestId("\"quoted\""));
}

// xxxxxxxx-xxxx-4xxx-Nxxx-xxxxxxxxxxxx, lower-case hex, N one of 8, 9, a, b (RFC 9562 version 4).
bool isUuid4(const std::string& s) {
  if (s.size() != 36) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (i == 8 || i == 13 || i == 18 || i == 23) {
      if (c != '-') return false;
    } else if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) {
      return false;
    }
  }
  return s[14] == '4' && std::string_view("89ab").find(s[19]) != std::string_view::npos;
}

TEST(RequestId, GeneratedIdsAreDistinctUuid4Text) {
  EXPECT_FALSE(isUuid4("5fb360e3-150d-3fb2-b303-b8554c539877"));  // version 3
  EXPECT_TRUE(isUuid4("5fb360e3-150d-4fb2-b303-b8554c539877"));
  std::set<std::string> seen;
  for (int i = 0; i < 1000; ++i) {
    const std::string id = newRequestId();
    EXPECT_TRUE(isUuid4(id)) << id;
    EXPECT_TRUE(acceptableRequestId(id));
    seen.insert(id);
  }
  EXPECT_EQ(seen.size(), 1000u);
}

TEST(Log, JsonStringsEscapeControlsAndReplaceInvalidUtf8) {
  EXPECT_EQ(jsonString("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\n\\u0001\"");
  EXPECT_EQ(jsonString("gr\xc3\xbc\xc3\x9f"), "\"gr\xc3\xbc\xc3\x9f\"");                                    // valid UTF-8 kept
  EXPECT_EQ(jsonString("\xff/\xc0\xaf/\xed\xa0\x80"), "\"\\ufffd/\\ufffd\\ufffd/\\ufffd\\ufffd\\ufffd\"");  // invalid, overlong, surrogate
  EXPECT_EQ(jsonString("\xe2\x82"), "\"\\ufffd\\ufffd\"");                                                  // truncated sequence
  for (const char* s : {"\xff\xfe", "x\xf4\x90\x80\x80", "\xe2\x82\xac ok"}) EXPECT_TRUE(nlohmann::json::accept(jsonString(s))) << s;
}

// The value of a sample line `name{labels} value` in Prometheus text, or -1.
double sample(const std::string& text, const std::string& series) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(series + " ", 0) == 0) return std::stod(line.substr(series.size() + 1));
  return -1;
}

TEST(Metrics, CountsRequestsFramesStatusesAndHistogramsCumulatively) {
  WorkerPool pool(2, 16);
  Metrics m(pool);
  m.recordRequest("/forces", 200, 0.002);
  m.recordRequest("/forces", 200, 0.2);
  m.recordRequest("/forces", 422, 0.0001);
  m.recordRequest("other", 404, 0.0003);
  m.recordFrames("/forces", 69);
  m.recordFrames("/forces", 69);
  m.recordSolverStatuses({64, 5, 0, 0});
  m.requestStarted();
  const std::string t = m.render();
  EXPECT_EQ(sample(t, "lemmm_http_requests_total{route=\"/forces\",status=\"200\"}"), 2);
  EXPECT_EQ(sample(t, "lemmm_http_requests_total{route=\"/forces\",status=\"422\"}"), 1);
  EXPECT_EQ(sample(t, "lemmm_http_requests_total{route=\"other\",status=\"404\"}"), 1);
  EXPECT_EQ(sample(t, "lemmm_http_request_duration_seconds_bucket{route=\"/forces\",le=\"0.0005\"}"), 1);
  EXPECT_EQ(sample(t, "lemmm_http_request_duration_seconds_bucket{route=\"/forces\",le=\"0.0025\"}"), 2);
  EXPECT_EQ(sample(t, "lemmm_http_request_duration_seconds_bucket{route=\"/forces\",le=\"0.25\"}"), 3);
  EXPECT_EQ(sample(t, "lemmm_http_request_duration_seconds_bucket{route=\"/forces\",le=\"+Inf\"}"), 3);
  EXPECT_EQ(sample(t, "lemmm_http_request_duration_seconds_count{route=\"/forces\"}"), 3);
  EXPECT_NEAR(sample(t, "lemmm_http_request_duration_seconds_sum{route=\"/forces\"}"), 0.2021, 1e-12);
  EXPECT_EQ(sample(t, "lemmm_frames_computed_total{route=\"/forces\"}"), 138);
  EXPECT_EQ(sample(t, "lemmm_solver_frames_total{status=\"optimal\"}"), 64);
  EXPECT_EQ(sample(t, "lemmm_solver_frames_total{status=\"infeasible\"}"), 5);
  EXPECT_EQ(sample(t, "lemmm_http_requests_in_flight"), 1);
  EXPECT_EQ(sample(t, "lemmm_worker_threads"), 2);
  EXPECT_EQ(sample(t, "lemmm_worker_queue_capacity"), 16);
  EXPECT_EQ(sample(t, "lemmm_worker_queue_depth"), 0);
  EXPECT_EQ(sample(t, "lemmm_draining"), 0);
  EXPECT_GT(sample(t, "process_resident_memory_bytes"), 1e6);
  // Every sample line belongs to a family declared with HELP and TYPE.
  std::istringstream in(t);
  std::string line;
  std::set<std::string> typed;
  while (std::getline(in, line)) {
    if (line.rfind("# TYPE ", 0) == 0) typed.insert(line.substr(7, line.find(' ', 7) - 7));
    if (line.empty() || line[0] == '#') continue;
    std::string name = line.substr(0, line.find_first_of("{ "));
    for (const char* suffix : {"_bucket", "_sum", "_count"})
      if (!typed.count(name) && name.size() > std::strlen(suffix) &&
          name.compare(name.size() - std::strlen(suffix), std::strlen(suffix), suffix) == 0)
        name = name.substr(0, name.size() - std::strlen(suffix));
    EXPECT_TRUE(typed.count(name)) << line;
  }
}

TEST(Metrics, WorkerBusyTimeAccumulates) {
  WorkerPool pool(2, 16);
  pool.parallelFor(2, [](std::size_t, std::size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(20)); });
  EXPECT_GE(pool.busySeconds(), 0.03);  // two chunks of >= 20 ms each
  EXPECT_EQ(pool.busyWorkers(), 0u);
  EXPECT_EQ(pool.queueDepth(), 0u);
}

}  // namespace
}  // namespace lemmm::server
