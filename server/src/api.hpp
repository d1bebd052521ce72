#pragma once
// Native types of the HTTP API (DESIGN section 6). Requests become these as early as possible; only
// json_codec.cpp speaks JSON and only http_server.cpp speaks HTTP.
#include <stdexcept>
#include <string>
#include <vector>

#include "lemmm/pipeline.hpp"
#include "lemmm/trial.hpp"

namespace lemmm::server {

enum class Endpoint { Geometry, MuscleState, Forces };
std::string_view endpointPath(Endpoint e) noexcept;

// Per-muscle quantities a response can carry (`outputs`).
enum class Quantity {
  MtLength, MtShorteningVelocity, MomentArms, MomentVectors,                     // geometry
  FiberLength, TendonLength, TendonStrain, PennationAngle, FiberShorteningVelocity,  // muscle state
  StaticForce, TendonForce, DynamicForce, State,
  Force, Activation,                                                           // forces
};
inline constexpr int kNumQuantities = 15;
std::string_view quantityName(Quantity q) noexcept;
std::string_view quantityUnit(Quantity q) noexcept;
Stage quantityStage(Quantity q) noexcept;

// RFC 9457 problem details with a machine-readable list of offending fields.
struct ProblemItem {
  std::string pointer;  // JSON pointer into the request body
  std::string message;
};
struct Problem {
  int status = 422;
  std::string title;
  std::string detail;
  std::vector<ProblemItem> errors;
};

class RequestError : public std::runtime_error {
 public:
  explicit RequestError(Problem p) : std::runtime_error(p.title), problem_(std::move(p)) {}
  [[nodiscard]] const Problem& problem() const noexcept { return problem_; }

 private:
  Problem problem_;
};

struct Request {
  Endpoint endpoint = Endpoint::Geometry;
  Trial trial;                       // radians inside
  bool degrees = false;              // units.angle of the request (responses are always SI: rad)
  std::vector<Quantity> outputs;     // in canonical order, unique
  ForceOptions options;
  bool options_given = false;
};

// The computed frames of a request.
struct ComputeResult {
  PreparedTrial prepared;
  std::vector<FrameOutput> frames;
};

}  // namespace lemmm::server
