#pragma once
// The one route table of the server: its paths, what each serves, the methods it allows and whether it
// needs the bearer token. Registration (http_routes.cpp), the metrics' route label and the 404/405/OPTIONS
// answers all read it.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "lemmm/service/api.hpp"

namespace lemmm::server {

using namespace lemmm::service;  // the server speaks HTTP for the service's types

// What a route serves.
enum class Resource : std::uint8_t { Compute, Health, Live, Ready, Model, OpenApi, Metrics, BundledTrial, WebApp };

struct Route {
  std::string_view path;  // the unversioned path; with `versioned`, also served under kApiPrefix
  Resource resource;
  Endpoint endpoint;  // for Resource::Compute
  bool needs_auth;    // with --auth-token-file / LEMMM_AUTH_TOKEN
  bool versioned;     // an API route: also at /v1<path> (the unversioned path is its alias)
  bool admin;         // also on the admin listener (--admin-port): the probes and /metrics
  [[nodiscard]] bool isCompute() const noexcept { return resource == Resource::Compute; }
  // The Allow header of the route (405 answers and OPTIONS). POST /model derives a subject's model.
  [[nodiscard]] std::string_view allow() const noexcept {
    return isCompute() ? "POST, OPTIONS" : (resource == Resource::Model ? "GET, HEAD, POST, OPTIONS" : "GET, HEAD, OPTIONS");
  }
};

// The prefix of the versioned API paths (the API version of provenance.hpp's BuildInfo).
inline constexpr std::string_view kApiPrefix = "/v1";

inline constexpr std::array<Route, 13> kRoutes = {{
    {endpointPath(Endpoint::Geometry), Resource::Compute, Endpoint::Geometry, true, true, false},
    {endpointPath(Endpoint::MuscleState), Resource::Compute, Endpoint::MuscleState, true, true, false},
    {endpointPath(Endpoint::Forces), Resource::Compute, Endpoint::Forces, true, true, false},
    {"/model", Resource::Model, Endpoint::Geometry, true, true, false},
    {"/openapi.yaml", Resource::OpenApi, Endpoint::Geometry, true, true, false},
    {"/trials/winter_gait.json", Resource::BundledTrial, Endpoint::Geometry, true, true, false},
    // The operations' routes: one path each, never versioned, no token for the probes.
    {"/livez", Resource::Live, Endpoint::Geometry, false, false, true},
    {"/readyz", Resource::Ready, Endpoint::Geometry, false, false, true},
    {"/healthz", Resource::Health, Endpoint::Geometry, false, false, true},
    {"/metrics", Resource::Metrics, Endpoint::Geometry, true, false, true},
    // The web app (web/dist, web_assets.hpp: the names web/build.mjs gives its files). No token: a browser
    // cannot send one when it loads a page; the app sends it on its API calls.
    {"/", Resource::WebApp, Endpoint::Geometry, false, false, false},
    {"/app.js", Resource::WebApp, Endpoint::Geometry, false, false, false},
    {"/app.css", Resource::WebApp, Endpoint::Geometry, false, false, false},
}};

// The route of a request path (/forces, or /v1/forces for a versioned route), or nullptr.
[[nodiscard]] const Route* findRoute(std::string_view path) noexcept;
// The paths a route is served at: its path, and kApiPrefix + path when versioned.
[[nodiscard]] std::vector<std::string> routePaths(const Route& route);
// The route of a compute endpoint.
[[nodiscard]] const Route& computeRoute(Endpoint e) noexcept;
// The metrics label of a request path: the route's (unversioned) path, or "other" (never the raw path,
// which would make the label set unbounded).
[[nodiscard]] std::string_view routeLabel(std::string_view path) noexcept;

}  // namespace lemmm::server
