// The documents the server writes: problem details and streamed responses.
#include "lemmm/service/response_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "lemmm/service/request_decoder.hpp"
#include "lemmm/service/engine.hpp"
#include "requests.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

using requests::rejection;

using nlohmann::json;

TEST(Encoder, ProblemDocumentsCarryPointers) {
  const Problem p = rejection("[]");
  const json j = json::parse(encodeProblem(p));
  EXPECT_EQ(j["status"], 422);
  EXPECT_EQ(j["errors"][0]["pointer"], "");
  EXPECT_TRUE(j.contains("title"));
}

TEST(Encoder, ProblemsQuotingInvalidUtf8StayValidJson) {
  Problem p;
  p.status = 404;
  p.title = "Not found";
  p.detail = std::string("no resource at /\xff\xfe");
  const json j = json::parse(encodeProblem(p));  // would throw on invalid UTF-8
  EXPECT_EQ(j["status"], 404);
}

TEST(Encoder, StreamedResponseEqualsTheWholeOneInBoundedPieces) {
  const Model& m = test::bundledModel();
  std::ifstream in(test::bundledTrialPath());
  std::stringstream ss;
  ss << in.rdbuf();
  Request r = decodeRequest(m, Endpoint::MuscleState, ss.str());
  Engine engine(m, {}, {2, 64});
  const ComputeResult c = engine.run(r);
  const std::string whole = encodeResponse(m, r, c);
  std::string joined;
  std::size_t pieces = 0, largest = 0;
  writeResponse(m, r, c, [&](std::string_view piece) {
    joined += piece;
    ++pieces;
    largest = std::max(largest, piece.size());
    return true;
  });
  EXPECT_EQ(joined, whole);
  EXPECT_GT(pieces, 10u);                   // ~1 MB in ~64 KiB pieces
  EXPECT_LE(largest, 64u * 1024u + 4096u);  // a piece is flushed as soon as it reaches 64 KiB
  EXPECT_TRUE(json::accept(whole));
  // A sink that refuses (the client went away) stops the writer.
  std::size_t calls = 0;
  EXPECT_THROW(writeResponse(m, r, c, [&](std::string_view) { return ++calls < 3; }), ResponseAborted);
  EXPECT_EQ(calls, 3u);
}

}  // namespace
}  // namespace lemmm::service
