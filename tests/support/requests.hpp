#pragma once
// Request bodies and refusals for the server's unit tests.
#include <nlohmann/json.hpp>
#include <string>

#include "lemmm/service/request_decoder.hpp"
#include "test_support.hpp"

namespace lemmm::service::requests {

// Three frames, two coordinates, two torques.
inline nlohmann::json smallTrial() {
  return nlohmann::json::parse(R"({"time": [0.0, 0.01, 0.02],
    "coordinates": {"hip_flexion": [0.1, 0.2, 0.3], "knee_angle": [-0.5, -0.6, -0.7]},
    "torques": {"hip_flexion": [1.0, 2.0, 3.0], "knee_angle": [0.0, 0.0, 0.0]}})");
}

// The problem a body is refused with, or status 200 "accepted".
inline Problem rejection(const std::string& body, Endpoint e = Endpoint::Geometry) {
  try {
    decodeRequest(lemmm::test::bundledModel(), e, body);
  } catch (const RequestError& err) {
    return err.problem();
  }
  Problem accepted;
  accepted.status = 200;
  accepted.title = "accepted";
  return accepted;
}

// Whether a problem has an item at `ptr`.
inline bool hasPointer(const Problem& p, const std::string& ptr) {
  for (const auto& e : p.errors)
    if (e.pointer == ptr) return true;
  return false;
}

}  // namespace lemmm::service::requests

// A body refused with `status_` and an item at `pointer_` (in a test of namespace lemmm::service).
#define EXPECT_REJECTED(body_, status_, pointer_)                                                                            \
  do {                                                                                                                       \
    const Problem p_ = ::lemmm::service::requests::rejection(body_);                                                         \
    EXPECT_EQ(p_.status, status_);                                                                                           \
    EXPECT_TRUE(::lemmm::service::requests::hasPointer(p_, pointer_))                                                        \
        << "pointer " << (pointer_) << " missing; got " << (p_.errors.empty() ? std::string("none") : p_.errors[0].pointer); \
  } while (0)
