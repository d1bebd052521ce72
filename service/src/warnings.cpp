#include "lemmm/service/warnings.hpp"

#include <cmath>

#include "lemmm/service/json_writer.hpp"

namespace lemmm::service {
namespace {

// A frame's reserve torque above this (N m) counts as used in the reserves warning: smaller is the
// solver's tolerance, not torque the muscles could not give.
constexpr double kReserveWarning_Nm = 1e-3;

void speedWarnings(const ComputeResult& res, std::vector<Warning>& out) {
  std::size_t count = 0;
  for (const SideResult& side : res.sides)
    for (bool d : side.prepared.speed_derived) count += d ? 1 : 0;
  if (count == 0) return;
  out.push_back({"speeds_derived",
                 "speeds of " + std::to_string(count) + " coordinate(s) were not given and were derived from the coordinates (see speeds_derived)",
                 {},
                 {},
                 false,
                 {}});
}

std::string muscleId(const Model& model, std::size_t m, const Request& req, Side side) { return sideKeyed(model.muscles[m].id, side, req.suffixed); }

// Per muscle, the frames of each muscle-state flag (MuscleFlag).
void muscleWarnings(const Model& model, const Request& req, const ComputeResult& res, const SideResult& side, std::vector<Warning>& out) {
  const MusculotendonConstants& mt = model.mt;
  const std::string strain =
      "tendon strain at or above " + std::to_string(static_cast<int>(std::lround(100 * mt.tendon_strain_warning))) + " % (StatMusc's limit)";
  const std::string velocity =
      "fiber shortening velocity at or above V^max = " + formatNumber(mt.max_shortening_velocity_per_s) + " L_o^M/s: dynamic force set to 0";
  const std::string unconverged =
      "fiber-tendon equilibrium residual above " + formatNumber(kEquilibriumTolerance) + " F_o^M: values are the solver's last iterate";
  const std::string stretched = "musculotendon longer than L_s^T + " + formatNumber(mt.overstretch_fiber_length_norm) +
                                " L_o^M cos(alpha_0): passive force only (the thesis would report zero)";
  struct Flag {
    MuscleFlag bit;
    const char* code;
    const std::string* message;
  };
  const Flag flags[] = {{kFlagStrain, "tendon_strain_high", &strain},
                        {kFlagVelocity, "fiber_velocity_above_max", &velocity},
                        {kFlagUnconverged, "equilibrium_not_converged", &unconverged},
                        {kFlagOverstretched, "overstretched", &stretched}};
  const std::size_t n = res.frames;
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const std::uint8_t* fl = side.flags.data() + m * n;
    for (const Flag& f : flags) {
      Warning w{f.code, *f.message, muscleId(model, m, req, side.side), {}, true, {}};
      for (std::size_t i = 0; i < n; ++i)
        if (fl[i] & f.bit) w.frames.push_back(i);
      if (!w.frames.empty()) out.push_back(std::move(w));
    }
  }
}

void frameWarnings(const Request& req, const ComputeResult& res, const SideResult& side, std::vector<Warning>& out) {
  const std::string sideName = req.suffixed ? std::string(sideKey(side.side)) : std::string();
  std::vector<std::size_t> infeasible, other, reserved;
  for (std::size_t i = 0; i < res.frames; ++i) {
    const FrameSummary& fs = side.summary[i];
    if (fs.status == FrameStatus::Infeasible)
      infeasible.push_back(i);
    else if (fs.status != FrameStatus::Optimal)
      other.push_back(i);
    if (req.options.reserves.enabled)
      for (int r = 0; r < side.rows; ++r)
        if (std::abs(fs.reserve_torque_Nm[r]) > kReserveWarning_Nm) {
          reserved.push_back(i);
          break;
        }
  }
  if (!infeasible.empty())
    out.push_back({"infeasible_frames",
                   std::to_string(infeasible.size()) + " frame(s) cannot meet their torques with muscle forces within 0 <= F <= F^dyn: "
                                                       "forces achieve the nearest achievable torque, residuals give the shortfall",
                   {},
                   infeasible,
                   true,
                   sideName});
  if (!other.empty())
    out.push_back(
        {"unsolved_frames", std::to_string(other.size()) + " frame(s) did not reach optimality (see frames.status)", {}, other, true, sideName});
  if (!reserved.empty())
    out.push_back({"reserves_used",
                   std::to_string(reserved.size()) + " frame(s) use more than 1e-3 N m of reserve torque (see frames.reserve_torques)",
                   {},
                   reserved,
                   true,
                   sideName});
}

}  // namespace

std::vector<Warning> collectWarnings(const Model& model, const Request& req, const ComputeResult& res) {
  std::vector<Warning> out;
  speedWarnings(res, out);
  if (!req.ignored_columns.empty()) {
    std::string list;
    for (const std::string& c : req.ignored_columns) list += (list.empty() ? "" : ", ") + c;
    out.push_back({"columns_ignored",
                   std::to_string(req.ignored_columns.size()) + " column(s) of the files are beyond the model and were ignored: " + list,
                   {},
                   {},
                   false,
                   {}});
  }
  if (req.subject && !req.subject->ignored_segments.empty()) {
    std::string list;
    for (const std::string& c : req.subject->ignored_segments) list += (list.empty() ? "" : ", ") + c;
    out.push_back({"subject_segments_ignored", "segments of the subject that the model does not have were ignored: " + list, {}, {}, false, {}});
  }
  for (const SideResult& side : res.sides)
    if (req.endpoint != Endpoint::Geometry && !side.flags.empty()) muscleWarnings(model, req, res, side, out);
  for (const SideResult& side : res.sides)
    if (req.endpoint == Endpoint::Forces && res.frames > 0) frameWarnings(req, res, side, out);
  if (req.endpoint != Endpoint::Forces && req.options_given) out.push_back({"options_ignored", "options only affect /forces", {}, {}, false, {}});
  return out;
}

}  // namespace lemmm::service
