#include "service.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace lemmm::server {

std::vector<SeriesSlot> planSlots(const Model& model, const std::vector<Quantity>& outputs) {
  std::vector<SeriesSlot> slots;
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const Muscle& mu = model.muscles[m];
    for (Quantity q : outputs) {
      if (q == Quantity::MomentArms) {
        for (int c = 0; c < kNumCoords; ++c)
          if (mu.crosses[static_cast<std::size_t>(c)]) slots.push_back({m, q, c});
      } else if (q == Quantity::MomentVectors) {
        if (mu.has_moment_vector[0])
          for (int k = 0; k < 3; ++k) slots.push_back({m, q, k});
        if (mu.has_moment_vector[1]) slots.push_back({m, q, 3});
        if (mu.has_moment_vector[2]) {
          slots.push_back({m, q, 4});
          slots.push_back({m, q, 5});
        }
      } else {
        slots.push_back({m, q, 0});
      }
    }
  }
  return slots;
}

namespace {

double slotValue(const SeriesSlot& s, const FrameOutput& f) {
  const std::size_t m = s.muscle;
  const MuscleGeometry& g = f.geometry.muscles[m];
  switch (s.quantity) {
    case Quantity::MtLength: return g.mt_length_m;
    case Quantity::MtShorteningVelocity: return g.mt_shortening_velocity_m_s;
    case Quantity::MomentArms: return g.moment_arm_m[static_cast<std::size_t>(s.component)];
    case Quantity::MomentVectors:
      switch (s.component) {
        case 0: case 1: case 2: return g.moment_vectors.hip_m[s.component];
        case 3: return g.moment_vectors.knee_m.z();
        case 4: return g.moment_vectors.ankle_m.z();
        default: return g.moment_vectors.ankle_m.x();
      }
    case Quantity::FiberLength: return f.states[m].fiber_length_m;
    case Quantity::TendonLength: return f.states[m].tendon_length_m;
    case Quantity::TendonStrain: return f.states[m].tendon_strain;
    case Quantity::PennationAngle: return f.states[m].pennation_angle_rad;
    case Quantity::FiberShorteningVelocity: return f.states[m].fiber_shortening_velocity_m_s;
    case Quantity::StaticForce: return f.states[m].static_force_N;
    case Quantity::TendonForce: return f.states[m].tendon_force_N;
    case Quantity::DynamicForce: return f.states[m].dynamic_force_N;
    case Quantity::State: return static_cast<double>(f.states[m].state);
    case Quantity::Force: return f.forces.force_N[m];
    case Quantity::Activation: {
      const double d = f.problem.upper_N[m];
      return d > 0.0 ? f.forces.force_N[m] / d : 0.0;
    }
  }
  return 0.0;
}

// Safety net: the input limits keep every result finite; should one not be, fail loudly (500) rather
// than return nulls.
bool allFinite(const Model& model, const FrameCoordinates& in, const FrameOutput& f, Stage last) {
  bool ok = std::isfinite(f.geometry.kin.theta5_rad) && std::isfinite(f.geometry.kin.theta5_dot_rad_s);
  for (double q : in.qdot_rad_s) ok = ok && std::isfinite(q);
  for (std::size_t k = 0; k < model.muscles.size() && ok; ++k) {
    const auto& g = f.geometry.muscles[k];
    ok = std::isfinite(g.mt_length_m) && std::isfinite(g.mt_shortening_velocity_m_s);
    for (double a : g.moment_arm_m) ok = ok && std::isfinite(a);
    for (int c = 0; c < 3; ++c)
      ok = ok && std::isfinite(g.moment_vectors.hip_m[c]) && std::isfinite(g.moment_vectors.knee_m[c]) &&
           std::isfinite(g.moment_vectors.ankle_m[c]);
    if (last >= Stage::MuscleState) {
      const auto& s = f.states[k];
      ok = ok && std::isfinite(s.fiber_length_m) && std::isfinite(s.fiber_shortening_velocity_m_s) &&
           std::isfinite(s.dynamic_force_N) && std::isfinite(s.tendon_strain) && std::isfinite(s.tendon_length_m) &&
           std::isfinite(s.pennation_angle_rad) && std::isfinite(s.static_force_N) && std::isfinite(s.tendon_force_N);
    }
    if (last == Stage::Forces) ok = ok && std::isfinite(f.forces.force_N[k]);
  }
  if (last == Stage::Forces) {
    ok = ok && std::isfinite(f.forces.objective) && std::isfinite(f.forces.max_activation);
    for (int r = 0; r < f.problem.rows; ++r)
      ok = ok && std::isfinite(f.forces.residual_Nm[static_cast<std::size_t>(r)]) &&
           std::isfinite(f.forces.reserve_torque_Nm[static_cast<std::size_t>(r)]);
  }
  return ok;
}

}  // namespace

ComputeResult compute(const Model& model, WorkerPool& pool, const Request& req,
                      std::chrono::steady_clock::time_point deadline, std::atomic<std::uint64_t>* frames_done) {
  ComputeResult res;
  res.prepared = prepareTrial(model, req.trial);
  const std::size_t n = res.prepared.frames.size();
  const std::size_t nm = model.muscles.size();
  res.frames = n;
  Stage last = Stage::Geometry;
  for (Quantity q : req.outputs) last = std::max(last, quantityStage(q));
  if (req.endpoint == Endpoint::Forces) last = Stage::Forces;            // frames carry the optimization
  else if (req.endpoint == Endpoint::MuscleState) last = std::max(last, Stage::MuscleState);  // its warnings
  res.slots = planSlots(model, req.outputs);
  res.values.assign(res.slots.size() * n, 0.0);
  res.patella_rad.assign(n, 0.0);
  res.patella_rad_s.assign(n, 0.0);
  if (last >= Stage::MuscleState) res.flags.assign(nm * n, 0);
  if (last == Stage::Forces) res.summary.assign(n, FrameSummary{});

  // Frames are dealt to the chunks in turn (0, k, 2k, ... then 1, k+1, ...) rather than in blocks: costly
  // frames come in runs (the infeasible push-off frames of gait), and interleaving spreads them.
  const std::size_t stride = std::max<std::size_t>(1, std::min({n, pool.threadCount() * 4, pool.queueCapacity()}));
  std::vector<std::size_t> order;
  order.reserve(n);
  for (std::size_t s0 = 0; s0 < stride; ++s0)
    for (std::size_t i = s0; i < n; i += stride) order.push_back(i);
  std::atomic<bool> expired{false};
  std::atomic<std::size_t> done{0};
  std::atomic<long> badFrame{-1};
  pool.parallelFor(n, [&](std::size_t b, std::size_t e) {
    FrameOutput out(model);  // scratch, reused for every frame of the chunk
    for (std::size_t k = b; k < e; ++k) {
      if (expired.load(std::memory_order_relaxed)) return;
      if (std::chrono::steady_clock::now() > deadline) {
        expired.store(true, std::memory_order_relaxed);
        return;
      }
      const std::size_t i = order[k];
      const FrameCoordinates& in = res.prepared.frames[i];
      computeFrame(model, in, last, frameTorques(req.trial, i), req.options, out);
      if (!allFinite(model, in, out, last)) {
        long expected = -1;
        badFrame.compare_exchange_strong(expected, static_cast<long>(i));
        return;
      }
      res.patella_rad[i] = out.geometry.kin.theta5_rad;
      res.patella_rad_s[i] = out.geometry.kin.theta5_dot_rad_s;
      for (std::size_t s = 0; s < res.slots.size(); ++s) res.values[s * n + i] = slotValue(res.slots[s], out);
      if (last >= Stage::MuscleState)
        for (std::size_t m = 0; m < nm; ++m) {
          const MuscleState& st = out.states[m];
          res.flags[m * n + i] = static_cast<std::uint8_t>((st.strain_warning ? kFlagStrain : 0) |
                                                           (st.velocity_warning ? kFlagVelocity : 0) |
                                                           (!st.converged ? kFlagUnconverged : 0) |
                                                           (st.state == FiberState::Overstretched ? kFlagOverstretched : 0));
        }
      if (last == Stage::Forces) {
        FrameSummary& fs = res.summary[i];
        fs.status = out.forces.status;
        fs.objective = out.forces.objective;
        fs.iterations = out.forces.iterations;
        fs.max_activation = out.forces.max_activation;
        for (int r = 0; r < out.problem.rows; ++r) {
          fs.residual_Nm[static_cast<std::size_t>(r)] = out.forces.residual_Nm[static_cast<std::size_t>(r)];
          fs.reserve_torque_Nm[static_cast<std::size_t>(r)] = out.forces.reserve_torque_Nm[static_cast<std::size_t>(r)];
        }
        if (i == 0) {
          res.rows = out.problem.rows;
          res.row_coord = out.problem.coord;
        }
      }
      done.fetch_add(1, std::memory_order_relaxed);
      if (frames_done) frames_done->fetch_add(1, std::memory_order_relaxed);
    }
  });
  if (badFrame.load() >= 0)
    throw std::runtime_error("non-finite result at frame " + std::to_string(badFrame.load()) + "; please report the trial");
  if (expired.load()) throw DeadlineExceeded(done.load(), n);
  return res;
}

}  // namespace lemmm::server
