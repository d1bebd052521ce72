#include "lemmm/service/engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lemmm/errors.hpp"
#include "lemmm/model_io.hpp"
#include "lemmm/pipeline.hpp"

namespace lemmm::service {

std::vector<SeriesSlot> planSlots(const Model& model, const std::vector<Quantity>& outputs) {
  std::vector<SeriesSlot> slots;
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const Muscle& mu = model.muscles[m];
    for (Quantity q : outputs) {
      if (q == Quantity::MomentArms) {
        for (int c = 0; c < kNumCoords; ++c)
          if (mu.crosses[c]) slots.push_back({m, q, c});
      } else if (q == Quantity::MomentVectors) {
        for (std::size_t k = 0; k < kMomentComponents.size(); ++k)
          if (mu.hasMomentVector(kMomentComponents[k].joint)) slots.push_back({m, q, static_cast<int>(k)});
      } else {
        slots.push_back({m, q, 0});
      }
    }
  }
  return slots;
}

namespace {

double slotValue(const SeriesSlot& s, const Data& d) {
  const std::size_t m = s.muscle;
  const MuscleGeometry& g = d.geometry[m];
  const MuscleState& st = d.states[m];
  switch (s.quantity) {
    case Quantity::MtLength: return g.mt_length_m;
    case Quantity::MtShorteningVelocity: return g.mt_shortening_velocity_m_s;
    case Quantity::MomentArms: return g.moment_arm_m[s.component];
    case Quantity::MomentVectors: return g.moment_vectors.component(kMomentComponents[s.component]);
    case Quantity::FiberLength: return st.fiber_length_m;
    case Quantity::TendonLength: return st.tendon_length_m;
    case Quantity::TendonStrain: return st.tendon_strain;
    case Quantity::PennationAngle: return st.pennation_angle_rad;
    case Quantity::FiberShorteningVelocity: return st.fiber_shortening_velocity_m_s;
    case Quantity::StaticForce: return st.static_force_N;
    case Quantity::TendonForce: return st.tendon_force_N;
    case Quantity::DynamicForce: return st.dynamic_force_N;
    case Quantity::State: return static_cast<double>(st.state);
    case Quantity::Force: return d.forces.force_N[m];
    case Quantity::Activation: {
      const double u = d.problem.upper_N[m];
      return u > 0.0 ? d.forces.force_N[m] / u : 0.0;
    }
  }
  return 0.0;
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// Safety net: the input limits keep every result finite; should one not be, fail loudly (500) rather
// than return nulls.
bool allFinite(const Model& model, const FrameCoordinates& in, const Data& d, Stage last) {
  bool ok = std::isfinite(d.kinematics.theta5_rad) && std::isfinite(d.kinematics.theta5_dot_rad_s);
  for (double q : in.qdot_rad_s) ok = ok && std::isfinite(q);
  for (std::size_t k = 0; k < model.muscles.size() && ok; ++k) {
    const auto& g = d.geometry[k];
    ok = std::isfinite(g.mt_length_m) && std::isfinite(g.mt_shortening_velocity_m_s);
    for (double a : g.moment_arm_m) ok = ok && std::isfinite(a);
    for (const Vec3& v : g.moment_vectors.about_m) ok = ok && finite(v);
    if (last >= Stage::MuscleState) {
      const auto& s = d.states[k];
      for (double v : {s.fiber_length_m, s.fiber_shortening_velocity_m_s, s.dynamic_force_N, s.tendon_strain, s.tendon_length_m,
                       s.pennation_angle_rad, s.static_force_N, s.tendon_force_N})
        ok = ok && std::isfinite(v);
    }
    if (last == Stage::Forces) ok = ok && std::isfinite(d.forces.force_N[k]);
  }
  if (last == Stage::Forces) {
    ok = ok && std::isfinite(d.forces.objective) && std::isfinite(d.forces.max_activation);
    for (int r = 0; r < d.problem.rows; ++r) ok = ok && std::isfinite(d.forces.residual_Nm[r]) && std::isfinite(d.forces.reserve_torque_Nm[r]);
  }
  return ok;
}

std::uint8_t muscleFlags(const MuscleState& st) {
  return static_cast<std::uint8_t>((st.strain_warning ? kFlagStrain : 0) | (st.velocity_warning ? kFlagVelocity : 0) |
                                   (!st.converged ? kFlagUnconverged : 0) | (st.state == FiberState::Overstretched ? kFlagOverstretched : 0));
}

// Keeps what the response carries of frame i (only the requested series).
void record(const ComputeResult& res, SideResult& side, std::size_t i, const Data& d) {
  const std::size_t n = res.frames;
  side.patella_rad[i] = d.kinematics.theta5_rad;
  side.patella_rad_s[i] = d.kinematics.theta5_dot_rad_s;
  for (std::size_t s = 0; s < res.slots.size(); ++s) side.values[s * n + i] = slotValue(res.slots[s], d);
  if (res.last >= Stage::MuscleState)
    for (std::size_t m = 0; m < d.muscleCount(); ++m) side.flags[m * n + i] = muscleFlags(d.states[m]);
  if (res.last == Stage::Forces) {
    FrameSummary& fs = side.summary[i];
    fs.status = d.forces.status;
    fs.objective = d.forces.objective;
    fs.iterations = d.forces.iterations;
    fs.max_activation = d.forces.max_activation;
    for (int r = 0; r < d.problem.rows; ++r) {
      fs.residual_Nm[r] = d.forces.residual_Nm[r];
      fs.reserve_torque_Nm[r] = d.forces.reserve_torque_Nm[r];
    }
    if (i == 0) {
      side.rows = d.problem.rows;
      side.row_coord = d.problem.coord;
    }
  }
}

}  // namespace

LoadedModel loadModelFile(const std::string& path) {
  const std::string text = readDataFile(path, "model");
  LoadedModel m;
  m.model = parseModel(text, path);
  m.provenance = {m.model->name, sha256Hex(text)};
  return m;
}

Engine::Engine(const Model& model, Provenance provenance, const EngineConfig& config, std::shared_ptr<const EmgTiming> emg)
    : model_(model),
      provenance_(std::move(provenance)),
      pool_{std::make_unique<WorkerPool>(config.threads, config.queue_capacity), {}},
      emg_(std::move(emg)),
      models_(model, config.model_cache_capacity) {
  if (config.ipopt_lane) ipopt_.emplace(Lane{std::make_unique<WorkerPool>(1, config.queue_capacity), {}});
  for (Lane* lane : {&pool_, ipopt_ ? &*ipopt_ : nullptr})
    if (lane)
      for (std::size_t w = 0; w < lane->pool->threadCount(); ++w) lane->workspaces.push_back(std::make_unique<Data>(model));
}

namespace {
bool usesIpopt(const Request& req) noexcept { return req.endpoint == Endpoint::Forces && req.options.solver == SolverKind::Ipopt; }

// Drops the slots of `res` not in `keep` (slot-major values of every side), in place.
void keepSlots(ComputeResult& res, const std::vector<bool>& keep) {
  const std::size_t n = res.frames;
  for (SideResult& side : res.sides) {
    std::size_t to = 0;
    for (std::size_t s = 0; s < res.slots.size(); ++s)
      if (keep[s])
        std::copy_n(side.values.begin() + static_cast<std::ptrdiff_t>(s * n), n, side.values.begin() + static_cast<std::ptrdiff_t>(to++ * n));
    side.values.resize(to * n);
  }
  std::size_t to = 0;
  for (std::size_t s = 0; s < res.slots.size(); ++s)
    if (keep[s]) res.slots[to++] = res.slots[s];
  res.slots.resize(to);
}
}  // namespace

Engine::Lane& Engine::laneFor(const Request& req) { return ipopt_ && usesIpopt(req) ? *ipopt_ : pool_; }

const WorkerPool& Engine::poolFor(const Request& req) const noexcept { return ipopt_ && usesIpopt(req) ? *ipopt_->pool : *pool_.pool; }

Computed Engine::compute(Request request, const DocumentChoice& document, std::chrono::steady_clock::time_point deadline,
                         std::atomic<std::uint64_t>* progress) {
  Computed c{std::move(request), {}, document};
  if (document.format != ResponseFormat::Json) c.request.outputs = {document.table.quantity};
  c.result = run(c.request, deadline, progress);
  return c;
}

void Engine::write(const Computed& c, const ResponseSink& sink) const {
  if (c.document.format == ResponseFormat::Json)
    writeResponse(model_, c.request, c.result, sink, &provenance_);
  else
    sink(encodeTable(model_, c.request, c.result, c.document.format, c.document.table, &provenance_));
}

std::string Engine::document(const Computed& c) const {
  if (c.document.format == ResponseFormat::Json) return encodeResponse(model_, c.request, c.result, &provenance_);
  return encodeTable(model_, c.request, c.result, c.document.format, c.document.table, &provenance_);
}

std::size_t Engine::estimatedBytes(const Computed& c) noexcept { return estimateResponseBytes(c.result); }

ComputeResult Engine::run(Request& req, std::chrono::steady_clock::time_point deadline, std::atomic<std::uint64_t>* frames_done) {
  models_.resolve(req);
  ComputeResult res;
  res.last = Stage::Geometry;
  for (Quantity q : req.outputs) res.last = std::max(res.last, quantityStage(q));
  res.last = std::max(res.last, endpointStage(req.endpoint));  // /muscle-state: its warnings; /forces: the optimization
  // With events and EMG data, /forces compares every muscle's force of every frame: the force series are
  // kept for it, and dropped after if the response does not carry them.
  const bool emg = emg_ && req.endpoint == Endpoint::Forces &&
                   std::any_of(req.sides.begin(), req.sides.end(), [](const SideRequest& s) { return s.events.has_value(); });
  const bool forceAsked = std::find(req.outputs.begin(), req.outputs.end(), Quantity::Force) != req.outputs.end();
  std::vector<Quantity> planned = req.outputs;
  if (emg && !forceAsked) planned.insert(std::upper_bound(planned.begin(), planned.end(), Quantity::Force), Quantity::Force);
  res.slots = planSlots(model_, planned);
  for (const SideRequest& in : req.sides) {
    SideResult side;
    side.side = in.side;
    side.model = in.model ? in.model.get() : &model_;
    side.prepared = prepareTrial(*side.model, in.trial);
    const std::size_t n = side.prepared.frames.size();
    res.frames = n;
    side.values.assign(res.slots.size() * n, 0.0);
    side.patella_rad.assign(n, 0.0);
    side.patella_rad_s.assign(n, 0.0);
    if (res.last >= Stage::MuscleState) side.flags.assign(side.model->muscles.size() * n, 0);
    if (res.last == Stage::Forces) side.summary.assign(n, FrameSummary{});
    if (in.events) {
      side.gait_percent = gaitCyclePercent(*in.events, in.trial.time_s);
      side.stance = stanceFrames(*in.events, in.trial.time_s, side.gait_percent);
    }
    res.sides.push_back(std::move(side));
  }
  const std::size_t n = res.frames, total = n * res.sides.size();
  Lane& lane = laneFor(req);
  WorkerPool& pool = *lane.pool;

  // Frames are dealt to the chunks in turn (0, k, 2k, ... then 1, k+1, ...) rather than in blocks: costly
  // frames come in runs (the infeasible push-off frames of gait), and interleaving spreads them. Both
  // sides' frames share the pool: index j is frame j % n of side j / n.
  const std::size_t stride = std::max<std::size_t>(1, std::min({total, pool.threadCount() * kChunksPerWorker, pool.queueCapacity()}));
  std::vector<std::size_t> order;
  order.reserve(total);
  for (std::size_t s0 = 0; s0 < stride; ++s0)
    for (std::size_t j = s0; j < total; j += stride) order.push_back(j);
  std::atomic<bool> expired{false};
  std::atomic<std::size_t> done{0};
  std::atomic<long> badFrame{-1};
  pool.parallelFor(total, [&](std::size_t worker, std::size_t b, std::size_t e) {
    std::unique_ptr<Data>& data = lane.workspaces[worker];
    for (std::size_t k = b; k < e; ++k) {
      if (expired.load(std::memory_order_relaxed)) return;
      if (std::chrono::steady_clock::now() > deadline) {
        expired.store(true, std::memory_order_relaxed);
        return;
      }
      const std::size_t j = order[k], s = j / n, i = j % n;
      SideResult& side = res.sides[s];
      const Model& m = *side.model;
      if (data->muscleCount() != m.muscles.size()) data = std::make_unique<Data>(m);
      const FrameCoordinates& in = side.prepared.frames[i];
      computeFrame(m, *data, in, res.last, frameTorques(req.sides[s].trial, i), req.options);
      if (!allFinite(m, in, *data, res.last)) {
        long expected = -1;
        badFrame.compare_exchange_strong(expected, static_cast<long>(i));
        return;
      }
      record(res, side, i, *data);
      done.fetch_add(1, std::memory_order_relaxed);
      if (frames_done) frames_done->fetch_add(1, std::memory_order_relaxed);
    }
  });
  // Safety net: the input limits keep every result finite; should one not be, fail loudly (500, with no
  // detail beyond the frame) rather than return nulls.
  LEMMM_DEMAND(badFrame.load() < 0, "non-finite result at frame " + std::to_string(badFrame.load()) + "; please report the trial");
  if (expired.load()) throw DeadlineExceeded(done.load(), total);
  if (emg) {
    std::vector<std::size_t> forceSlot(model_.muscles.size(), res.slots.size());
    for (std::size_t s = 0; s < res.slots.size(); ++s)
      if (res.slots[s].quantity == Quantity::Force) forceSlot[res.slots[s].muscle] = s;
    for (SideResult& side : res.sides)
      if (!side.gait_percent.empty()) {
        res.emg_timing = emg_;
        side.emg = computeEmgConcordance(*emg_, *side.model, side.gait_percent,
                                         [&](std::size_t mu, std::size_t i) { return res.series(side, forceSlot[mu])[i]; });
      }
    if (!forceAsked) {
      std::vector<bool> keep(res.slots.size());
      for (std::size_t s = 0; s < res.slots.size(); ++s) keep[s] = res.slots[s].quantity != Quantity::Force;
      keepSlots(res, keep);
    }
  }
  return res;
}

}  // namespace lemmm::service
