// The route table (server/src/routes.hpp): its compute paths are the service's endpoint paths, versioned
// aliases resolve to the same route, and labels never echo an unknown path.
#include "routes.hpp"

#include <gtest/gtest.h>

namespace lemmm::server {
namespace {

TEST(Routes, ComputeRoutesAreTheServicesEndpoints) {
  for (Endpoint e : {Endpoint::Geometry, Endpoint::MuscleState, Endpoint::Forces}) {
    const Route& r = computeRoute(e);
    EXPECT_EQ(r.path, endpointPath(e));
    EXPECT_TRUE(r.isCompute());
    EXPECT_EQ(r.allow(), "POST, OPTIONS");
    EXPECT_EQ(findRoute("/v1" + std::string(endpointPath(e))), &r);
    EXPECT_EQ(routePaths(r), (std::vector<std::string>{std::string(endpointPath(e)), "/v1" + std::string(endpointPath(e))}));
  }
  EXPECT_EQ(endpointPath(Endpoint::MuscleState), "/muscle-state");
}

TEST(Routes, ProbesAreUnversionedAndNeedNoToken) {
  for (const char* p : {"/livez", "/readyz", "/healthz"}) {
    const Route* r = findRoute(p);
    ASSERT_NE(r, nullptr) << p;
    EXPECT_FALSE(r->needs_auth);
    EXPECT_TRUE(r->admin);
    EXPECT_EQ(findRoute(std::string("/v1") + p), nullptr);
  }
  EXPECT_EQ(findRoute("/model")->allow(), "GET, HEAD, POST, OPTIONS");
  EXPECT_EQ(routeLabel("/v1/forces"), "/forces");
  EXPECT_EQ(routeLabel("/../etc/passwd"), "other");
  EXPECT_EQ(findRoute("/forces/"), nullptr);
}

}  // namespace
}  // namespace lemmm::server
