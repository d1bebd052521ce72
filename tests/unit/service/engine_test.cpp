// The service: a request's frames on the worker pool, with deadlines and progress.
#include "lemmm/service/engine.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "lemmm/service/request_decoder.hpp"
#include "requests.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

using requests::smallTrial;

using nlohmann::json;

TEST(Engine, DeadlineInThePastComputesNothing) {
  const Model& m = test::bundledModel();
  Request r = decodeRequest(m, Endpoint::Forces, smallTrial().dump());
  Engine engine(m, {}, {2, 64});
  try {
    (void)engine.run(r, std::chrono::steady_clock::now() - std::chrono::seconds(1));
    FAIL() << "no DeadlineExceeded";
  } catch (const DeadlineExceeded& e) {
    EXPECT_EQ(e.frames_done, 0u);
    EXPECT_EQ(e.frames_total, 3u);
  }
  // The same request without a deadline: three frames, a summary per frame.
  std::atomic<std::uint64_t> progress{0};
  const ComputeResult c = engine.run(r, std::chrono::steady_clock::time_point::max(), &progress);
  EXPECT_EQ(progress.load(), 3u);  // one count per finished frame
  EXPECT_EQ(c.frames, 3u);
  ASSERT_EQ(c.sides.size(), 1u);
  EXPECT_EQ(c.sides[0].summary.size(), 3u);
  EXPECT_EQ(c.sides[0].rows, 2);  // hip_flexion and knee_angle torques
}

TEST(Engine, IpoptRequestsRunOnTheirLaneAndNothingElseDoes) {
  const Model& m = test::bundledModel();
  json trial = smallTrial();
  Request dual = decodeRequest(m, Endpoint::Forces, trial.dump());
  trial["options"] = {{"solver", "ipopt"}};
  Request ipopt = decodeRequest(m, Endpoint::Forces, trial.dump());
  Engine engine(m, {}, {2, 64, true});
  const WorkerPool& pool = engine.pool();
  ASSERT_NE(engine.ipoptLane(), nullptr);
  const WorkerPool& lane = *engine.ipoptLane();
  EXPECT_EQ(&engine.poolFor(ipopt), &lane);
  EXPECT_EQ(&engine.poolFor(dual), &pool);
  const ComputeResult a = engine.run(ipopt);
  EXPECT_GT(lane.busySeconds(), 0.0);
  EXPECT_EQ(pool.busySeconds(), 0.0);  // the pool's workers never ran an Ipopt frame
  const ComputeResult b = engine.run(dual);
  EXPECT_GT(pool.busySeconds(), 0.0);
  ASSERT_EQ(a.sides[0].summary.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a.sides[0].summary[i].status, b.sides[0].summary[i].status);
  // Without a lane (the command line's Engine), Ipopt frames run on the pool.
  Engine plain(m, {}, {1, 16});
  EXPECT_EQ(&plain.poolFor(ipopt), &plain.pool());
}

}  // namespace
}  // namespace lemmm::service
