// The HTTP layer on loopback (server/src/http_*.cpp): runServer in a thread of this process, requests
// through cpp-httplib's client, and the SIGTERM drain that ends it. (The contract suite holds the live
// server to api/openapi.yaml; this is the unit test of the layer itself.)
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "http_server.hpp"
#include "lemmm/service/engine.hpp"
#include "lemmm/service/request_decoder.hpp"
#include "test_support.hpp"
// After Eigen (test_support.hpp): httplib.h brings <resolv.h>, whose `_res` macro breaks Eigen's headers.
#include <httplib.h>

namespace lemmm::server {
namespace {

int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// runServer in a thread, stopped by SIGTERM. The stop signals are blocked in this thread before the
// server's threads exist, so that SIGTERM sent to the process reaches runServer's sigwait, not a default
// handler.
class LoopbackServer : public ::testing::Test {
 protected:
  void SetUp() override {
    sigset_t s;
    sigemptyset(&s);
    for (int sig : {SIGTERM, SIGINT, SIGUSR1}) sigaddset(&s, sig);
    pthread_sigmask(SIG_BLOCK, &s, nullptr);
    cfg_.host = "127.0.0.1";
    cfg_.port = freePort();
    cfg_.threads = 2;
    cfg_.log_requests = false;
    cfg_.shutdown_delay_s = 0;  // SIGTERM drains at once (the delay has its own contract test)
    server_ = std::thread([this] { rc_ = runServer(cfg_, loaded(), "openapi: 3.1.0\n"); });
    httplib::Client c = client();
    for (int i = 0; i < 200; ++i) {
      if (const auto r = c.Get("/healthz"); r && r->status == 200) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    FAIL() << "the server did not answer /healthz";
  }
  void TearDown() override {
    if (server_.joinable()) stop();
  }
  void stop() {
    ::kill(::getpid(), SIGTERM);
    server_.join();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", cfg_.port);
    c.set_read_timeout(30, 0);
    return c;
  }
  // The model file as both mains load it (read and hashed once).
  static const LoadedModel& loaded() {
    static const LoadedModel model = loadModelFile(defaultModelPath());
    return model;
  }
  static std::string bundledBody() {
    std::ifstream in(test::bundledTrialPath());
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  ServerConfig cfg_;
  std::thread server_;
  int rc_ = -1;
};

// The Engine is the server minus HTTP: the same request through either gives the same bytes (JSON and a
// table), provenance included.
TEST_F(LoopbackServer, AnswersWhatTheEngineWritesByteForByte) {
  Engine engine(*loaded().model, loaded().provenance, {1, 64});
  httplib::Client c = client();
  const Model& m = *loaded().model;
  for (Endpoint e : {Endpoint::Geometry, Endpoint::MuscleState, Endpoint::Forces}) {
    const auto http = c.Post(std::string(endpointPath(e)), bundledBody(), "application/json");
    ASSERT_TRUE(http);
    ASSERT_EQ(http->status, 200);
    const Computed computed = engine.compute(decodeRequest(m, e, bundledBody()), {});
    EXPECT_EQ(http->body, engine.document(computed)) << endpointPath(e);
  }
  const auto csv = c.Post("/forces?format=csv&quantity=activation", bundledBody(), "application/json");
  ASSERT_TRUE(csv);
  const DocumentChoice table{ResponseFormat::Csv, TableChoice{Quantity::Activation, 0}};
  EXPECT_EQ(csv->body, engine.document(engine.compute(decodeRequest(m, Endpoint::Forces, bundledBody()), table)));
}

TEST_F(LoopbackServer, ServesTheRouteTable) {
  httplib::Client c = client();
  const auto health = c.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(nlohmann::json::parse(health->body)["status"], "ok");
  EXPECT_FALSE(health->get_header_value("X-Request-Id").empty());

  const auto forces = c.Post("/forces", {{"X-Request-Id", "abc-123"}}, bundledBody(), "application/json");
  ASSERT_TRUE(forces);
  EXPECT_EQ(forces->status, 200);
  EXPECT_EQ(forces->get_header_value("X-Request-Id"), "abc-123");
  const auto j = nlohmann::json::parse(forces->body);
  EXPECT_EQ(j["muscles"].size(), 43u);
  EXPECT_EQ(j["frames"]["status"].size(), 69u);

  // Every answer says the server's version; the /v1/ paths are the same routes.
  EXPECT_FALSE(forces->get_header_value("X-Lemmm-Version").empty());
  const auto versioned = c.Post("/v1/forces", bundledBody(), "application/json");
  ASSERT_TRUE(versioned);
  EXPECT_EQ(versioned->status, 200);
  EXPECT_EQ(nlohmann::json::parse(versioned->body)["muscles"], j["muscles"]);
  EXPECT_EQ(nlohmann::json::parse(versioned->body)["meta"]["model"]["sha256"], j["meta"]["model"]["sha256"]);
  const auto live = c.Get("/livez"), ready = c.Get("/readyz"), unversionedOnly = c.Get("/v1/healthz");
  ASSERT_TRUE(live && ready && unversionedOnly);
  EXPECT_EQ(live->status, 200);
  EXPECT_EQ(nlohmann::json::parse(ready->body)["status"], "ready");
  EXPECT_EQ(unversionedOnly->status, 404);

  const auto missing = c.Get("/nowhere");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(missing->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_FALSE(missing->get_header_value("X-Lemmm-Version").empty());
  const auto problem = nlohmann::json::parse(missing->body);
  EXPECT_EQ(problem["type"], "tag:lemmm.invalid,2026:problem:not-found");
  EXPECT_EQ(problem["instance"], missing->get_header_value("X-Request-Id"));

  const auto wrongMethod = c.Get("/forces");
  ASSERT_TRUE(wrongMethod);
  EXPECT_EQ(wrongMethod->status, 405);
  EXPECT_EQ(wrongMethod->get_header_value("Allow"), "POST, OPTIONS");

  const auto options = c.Options("/model");
  ASSERT_TRUE(options);
  EXPECT_EQ(options->status, 204);
  EXPECT_EQ(options->get_header_value("Allow"), "GET, HEAD, POST, OPTIONS");

  const auto malformed = c.Post("/geometry", "{\"time\": [0,", "application/json");
  ASSERT_TRUE(malformed);
  EXPECT_EQ(malformed->status, 400);
  EXPECT_EQ(nlohmann::json::parse(malformed->body)["title"], "Malformed JSON");

  const auto text = c.Post("/geometry", bundledBody(), "text/plain");
  ASSERT_TRUE(text);
  EXPECT_EQ(text->status, 415);

  const auto metrics = c.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_NE(metrics->body.find("lemmm_http_requests_total{route=\"/forces\",status=\"200\"} 2"), std::string::npos)
      << metrics->body;  // /forces and /v1/forces: one label
  EXPECT_NE(metrics->body.find("route=\"other\",status=\"404\""), std::string::npos);
}

TEST_F(LoopbackServer, SigtermDrainsTheRequestInFlightAndReturnsZero) {
  // The bundled trial three times over, at p = 10 (about 0.5 ms a frame): a request that lasts.
  const nlohmann::json one = nlohmann::json::parse(bundledBody());
  nlohmann::json big = one;
  const double period = one["time"].back().get<double>() - one["time"].front().get<double>() + 1.0 / 69.9;
  for (int k = 1; k < 3; ++k) {
    for (const auto& t : one["time"]) big["time"].push_back(t.get<double>() + k * period);
    for (const char* block : {"coordinates", "speeds", "torques"})
      for (auto& [id, series] : big[block].items())
        for (const auto& v : one[block][id]) series.push_back(v);
  }
  big["options"] = {{"criterion", {{"type", "activation"}, {"exponent", 10}}}};
  std::thread request([&] {
    httplib::Client c = client();
    const auto r = c.Post("/forces", big.dump(), "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(nlohmann::json::parse(r->body)["frames"]["status"].size(), 207u);
  });
  // Wait until it is in flight (the metrics request itself is the other one).
  httplib::Client c = client();
  for (int i = 0; i < 2000; ++i) {
    const auto m = c.Get("/metrics");
    if (m && m->body.find("lemmm_http_requests_in_flight 2") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  stop();
  request.join();
  EXPECT_EQ(rc_, 0);
  c.set_connection_timeout(1, 0);
  EXPECT_FALSE(c.Get("/healthz"));  // nothing listens any more
}

}  // namespace
}  // namespace lemmm::server
