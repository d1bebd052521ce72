// Concurrent requests through the worker pool give results identical to a serial run, whatever the
// number of threads (run under ThreadSanitizer in CI: the tsan preset selects the "concurrency" label).
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "lemmm/service/request_decoder.hpp"
#include "lemmm/service/response_writer.hpp"
#include "lemmm/service/engine.hpp"
#include "test_support.hpp"

namespace lemmm::service {
namespace {

std::string bundledBody() {
  std::ifstream in(test::bundledTrialPath());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string responseFor(Engine& engine, Endpoint e, const std::string& body) {
  const Model& m = test::bundledModel();
  Request r = decodeRequest(m, e, body);
  return encodeResponse(m, r, engine.run(r));
}

TEST(Concurrency, ResultsAreIdenticalForAnyThreadCountAndUnderConcurrentRequests) {
  const std::string body = bundledBody();
  nlohmann::json withReserves = nlohmann::json::parse(body);
  withReserves["options"] = {{"reserves", true}};
  const std::string body2 = withReserves.dump();
  Engine serial(test::bundledModel(), {}, {1, 4096});
  const std::string refForces = responseFor(serial, Endpoint::Forces, body);
  const std::string refReserves = responseFor(serial, Endpoint::Forces, body2);
  const std::string refState = responseFor(serial, Endpoint::MuscleState, body);
  for (std::size_t threads : {2u, 3u, 8u}) {
    Engine pool(test::bundledModel(), {}, {threads, 4096});
    std::vector<std::thread> clients;
    std::vector<std::string> got(12);
    for (std::size_t c = 0; c < got.size(); ++c)
      clients.emplace_back([&, c] {
        const Endpoint e = c % 3 == 2 ? Endpoint::MuscleState : Endpoint::Forces;
        got[c] = responseFor(pool, e, c % 3 == 1 ? body2 : body);
      });
    for (auto& t : clients) t.join();
    for (std::size_t c = 0; c < got.size(); ++c) {
      const std::string& ref = c % 3 == 0 ? refForces : (c % 3 == 1 ? refReserves : refState);
      EXPECT_EQ(got[c], ref) << "threads " << threads << " client " << c;  // byte-identical JSON
    }
  }
}

TEST(Concurrency, IpoptRequestsAreSerializedSafely) {
  nlohmann::json j = nlohmann::json::parse(bundledBody());
  j["options"] = {{"solver", "ipopt"}};
  // A shorter trial keeps this quick: frames 50-59.
  for (const char* block : {"coordinates", "speeds", "torques"})
    for (auto& s : j[block]) s = std::vector<double>(s.begin() + 50, s.begin() + 60);
  j["time"] = std::vector<double>(j["time"].begin() + 50, j["time"].begin() + 60);
  const std::string body = j.dump();
  Engine serial(test::bundledModel(), {}, {1, 1024});
  const std::string ref = responseFor(serial, Endpoint::Forces, body);
  Engine pool(test::bundledModel(), {}, {4, 1024});
  std::vector<std::thread> clients;
  std::vector<std::string> got(4);
  for (std::size_t c = 0; c < got.size(); ++c) clients.emplace_back([&, c] { got[c] = responseFor(pool, Endpoint::Forces, body); });
  for (auto& t : clients) t.join();
  for (const auto& g : got) EXPECT_EQ(g, ref);
}

}  // namespace
}  // namespace lemmm::service
