#pragma once
// Native types of a request and its result (DESIGN section 6). Requests become these as early as possible:
// only the decoder's files (request_json.hpp and the three that include it) speak nlohmann-json, and only
// the server's http_*.cpp files speak HTTP.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "lemmm/emg_timing.hpp"
#include "lemmm/gait_cycle.hpp"
#include "lemmm/pipeline.hpp"
#include "lemmm/trial.hpp"
#include "lemmm/service/problems.hpp"
#include "lemmm/service/request_limits.hpp"
#include "lemmm/service/subject.hpp"

namespace lemmm::service {

enum class Endpoint { Geometry, MuscleState, Forces };
// The path of each endpoint (the server's route table and every message that names one read it).
inline constexpr std::array<std::string_view, 3> kEndpointPaths = {"/geometry", "/muscle-state", "/forces"};
constexpr std::string_view endpointPath(Endpoint e) noexcept { return kEndpointPaths[static_cast<std::size_t>(e)]; }
// The last pipeline stage an endpoint computes.
Stage endpointStage(Endpoint e) noexcept;

// Per-muscle quantities a response can carry (`outputs`).
enum class Quantity {
  MtLength,
  MtShorteningVelocity,
  MomentArms,
  MomentVectors,  // geometry
  FiberLength,
  TendonLength,
  TendonStrain,
  PennationAngle,
  FiberShorteningVelocity,  // muscle state
  StaticForce,
  TendonForce,
  DynamicForce,
  State,
  Force,
  Activation,  // forces
};
inline constexpr int kNumQuantities = 15;
std::string_view quantityName(Quantity q) noexcept;
std::string_view quantityUnit(Quantity q) noexcept;
Stage quantityStage(Quantity q) noexcept;
std::optional<Quantity> quantityFromName(std::string_view name) noexcept;

// One leg of a request.
struct SideRequest {
  Side side = Side::Right;
  Trial trial;                         // radians inside; every side of a request has the same time
  std::optional<GaitEvents> events;    // heel strikes and toe-offs (s): gait-cycle percent, stance, EMG timing
  std::shared_ptr<const Model> model;  // the side's model (a scaled subject); null: the server's model
};

struct Request {
  Endpoint endpoint = Endpoint::Geometry;
  // The names carried _r/_l suffixes (OpenSim's): the response suffixes muscle ids and coordinate keys and
  // keys per-frame results by side. Unsuffixed requests (the right leg) answer as they always have.
  bool suffixed = false;
  std::vector<SideRequest> sides;  // one or two, right first
  std::vector<Quantity> outputs;   // in canonical order, unique
  ForceOptions options;
  bool options_given = false;
  std::optional<Subject> subject;                                           // scale factors of each side: each side's model is derived (ModelCache)
  std::vector<std::string> ignored_columns;                                 // of OpenSim files: columns beyond the model (one warning lists them)
  [[nodiscard]] const Trial& trial() const { return sides.front().trial; }  // the first (or only) side's
  [[nodiscard]] Trial& trial() { return sides.front().trial; }
};

// Limits a request is held to (ServerConfig sets them; docs/api.md lists the defaults).
struct RequestLimits {
  std::size_t max_frames = kDefaultMaxFrames;
  bool allow_ipopt = true;  // false: options.solver "ipopt" is refused (lemmm-server --solvers dual_newton)
};

// One per-muscle series of a response: `quantity` of `muscle`, and for moment arms the coordinate
// (component = coordinate index) or for moment vectors the component (index into kMomentComponents).
struct SeriesSlot {
  std::size_t muscle = 0;
  Quantity quantity = Quantity::MtLength;
  int component = 0;
};

// Per-frame, per-muscle warning flags of the muscle-state stage.
enum MuscleFlag : std::uint8_t {
  kFlagStrain = 1,
  kFlagVelocity = 2,
  kFlagUnconverged = 4,
  kFlagOverstretched = 8,
};

// The /forces summary of one frame.
struct FrameSummary {
  FrameStatus status = FrameStatus::Optimal;
  double objective = 0.0;
  int iterations = 0;
  double max_activation = 0.0;
  std::array<double, kNumTorqueCoords> residual_Nm{};
  std::array<double, kNumTorqueCoords> reserve_torque_Nm{};
};

// One side's computed frames, kept compactly: only the series the response carries, so that memory grows
// with frames x requested series (8 bytes each), not with everything a frame computes.
struct SideResult {
  Side side = Side::Right;
  const Model* model = nullptr;
  PreparedTrial prepared;
  std::vector<double> patella_rad, patella_rad_s;
  std::vector<double> values;         // slot-major: values[s * frames + i]
  std::vector<std::uint8_t> flags;    // muscle-major MuscleFlag bits (not for /geometry)
  std::vector<FrameSummary> summary;  // /forces only
  int rows = 0;                       // constrained coordinates of /forces (the same for every frame)
  std::array<int, kNumTorqueCoords> row_coord{};
  std::vector<double> gait_percent;   // with events: percent of gait cycle per frame
  std::vector<bool> stance;           // with toe-offs: stance (true) or swing per frame
  std::optional<EmgConcordance> emg;  // /forces with events and EMG data: predicted timing against EMG
};

struct ComputeResult {
  Stage last = Stage::Geometry;                 // the last stage computed
  std::size_t frames = 0;                       // per side
  std::vector<SeriesSlot> slots;                // in response order (the same for every side)
  std::vector<SideResult> sides;                // as the request's
  std::shared_ptr<const EmgTiming> emg_timing;  // the EMG data the sides' `emg` compare with, if any
  [[nodiscard]] const double* series(const SideResult& side, std::size_t slot) const noexcept { return side.values.data() + slot * frames; }
};

}  // namespace lemmm::service
