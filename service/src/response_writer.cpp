#include "lemmm/service/response_writer.hpp"

#include "lemmm/service/warnings.hpp"

namespace lemmm::service {
namespace {

// A per-side value: unsuffixed responses write the one side's value, suffixed ones an object keyed by the
// sides that have one (has(side)).
template <class Has, class Write>
void perSide(JsonWriter& w, const Request& req, const ComputeResult& res, Has&& has, Write&& write) {
  if (!req.suffixed) {
    write(res.sides.front());
    return;
  }
  w.beginObject();
  for (const SideResult& side : res.sides)
    if (has(side)) {
      w.key(sideKey(side.side));
      write(side);
    }
  w.endObject();
}
constexpr auto kEverySide = [](const SideResult&) { return true; };

void writeUnits(JsonWriter& w, const Request& req, bool events) {
  w.key("units");
  w.beginObject();
  w.member("time", "s");
  w.member("coordinates", "rad");
  w.member("speeds", "rad/s");
  if (events) w.member("gait_cycle_percent", "%");
  for (Quantity q : req.outputs) w.member(quantityName(q), quantityUnit(q));
  if (req.endpoint == Endpoint::Forces) {
    w.member("frames.objective", "1");
    w.member("frames.max_activation", "1");
    w.member("frames.residuals", "N m");
    if (req.options.reserves.enabled) w.member("frames.reserve_torques", "N m");
  }
  w.endObject();
}

// Coordinates and speeds as computed (joint convention), with the patella angle theta5, of every side.
template <class Value>
void writeJointSeries(JsonWriter& w, const char* key, const Request& req, const ComputeResult& res, Value&& value,
                      std::vector<double> SideResult::*patella) {
  const std::size_t n = res.frames;
  w.key(key);
  w.beginObject();
  for (const SideResult& side : res.sides) {
    for (std::size_t c = 0; c < kNumCoords; ++c) {
      w.key(sideKeyed(kCoordIds[c], side.side, req.suffixed));
      w.series(n, [&](std::size_t i) { return value(side.prepared.frames[i], c); });
    }
    w.key(sideKeyed("patella_angle", side.side, req.suffixed));
    const std::vector<double>& p = side.*patella;
    w.series(n, [&](std::size_t i) { return p[i]; });
  }
  w.endObject();
}

void writeSpeedsDerived(JsonWriter& w, const Request& req, const ComputeResult& res) {
  bool any = false;
  for (const SideResult& side : res.sides) any = any || side.prepared.anySpeedDerived();
  if (!any) return;
  w.key("speeds_derived");
  w.beginObject();
  w.key("coordinates");
  w.beginArray();
  for (const SideResult& side : res.sides)
    for (std::size_t c = 0; c < kNumCoords; ++c)
      if (side.prepared.speed_derived[c]) w.value(sideKeyed(kCoordIds[c], side.side, req.suffixed));
  w.endArray();
  w.member("method", kDerivedSpeedMethod);
  w.endObject();
}

void writeGaitCycle(JsonWriter& w, const Request& req, const ComputeResult& res) {
  bool events = false, stance = false;
  for (const SideResult& side : res.sides) {
    events = events || !side.gait_percent.empty();
    stance = stance || !side.stance.empty();
  }
  if (events) {
    w.key("gait_cycle_percent");
    perSide(
        w, req, res, [](const SideResult& side) { return !side.gait_percent.empty(); },
        [&](const SideResult& side) { w.series(side.gait_percent.size(), [&](std::size_t i) { return side.gait_percent[i]; }); });
  }
  if (stance) {
    w.key("stance");
    perSide(
        w, req, res, [](const SideResult& side) { return !side.stance.empty(); },
        [&](const SideResult& side) { w.series(side.stance.size(), [&](std::size_t i) { return static_cast<bool>(side.stance[i]); }); });
  }
}

void writeMuscles(JsonWriter& w, const Model& model, const Request& req, const ComputeResult& res) {
  const std::size_t n = res.frames, nslots = res.slots.size();
  w.key("muscles");
  w.beginObject();
  for (const SideResult& side : res.sides) {
    std::size_t slot = 0;
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      w.key(sideKeyed(model.muscles[m].id, side.side, req.suffixed));
      w.beginObject();
      for (Quantity q : req.outputs) {
        w.key(quantityName(q));
        if (q == Quantity::MomentArms || q == Quantity::MomentVectors) {
          w.beginObject();
          for (; slot < nslots && res.slots[slot].muscle == m && res.slots[slot].quantity == q; ++slot) {
            const auto c = static_cast<std::size_t>(res.slots[slot].component);
            w.key(q == Quantity::MomentArms ? kCoordIds[c] : kMomentComponents[c].key);
            const double* v = res.series(side, slot);
            w.series(n, [v](std::size_t i) { return v[i]; });
          }
          w.endObject();
        } else if (q == Quantity::State) {
          const double* v = res.series(side, slot++);
          w.series(n, [v](std::size_t i) { return toString(static_cast<FiberState>(static_cast<int>(v[i]))); });
        } else {
          const double* v = res.series(side, slot++);
          w.series(n, [v](std::size_t i) { return v[i]; });
        }
      }
      w.endObject();
    }
  }
  w.endObject();
}

void writeSideFrames(JsonWriter& w, const Request& req, const ComputeResult& res, const SideResult& side) {
  const std::size_t n = res.frames;
  w.beginObject();
  if (req.endpoint == Endpoint::Forces && n > 0) {
    const auto& fs = side.summary;
    w.key("status");
    w.series(n, [&](std::size_t i) { return toString(fs[i].status); });
    w.key("objective");
    w.series(n, [&](std::size_t i) { return fs[i].objective; });
    w.key("iterations");
    w.series(n, [&](std::size_t i) { return static_cast<std::size_t>(fs[i].iterations); });
    w.key("max_activation");
    w.series(n, [&](std::size_t i) { return fs[i].max_activation; });
    const auto perRow = [&](const char* key, std::array<double, kNumTorqueCoords> FrameSummary::*member) {
      w.key(key);
      w.beginObject();
      for (int r = 0; r < side.rows; ++r) {
        w.key(sideKeyed(kCoordIds[side.row_coord[r]], side.side, req.suffixed));
        w.series(n, [&](std::size_t i) { return (fs[i].*member)[r]; });
      }
      w.endObject();
    };
    perRow("residuals", &FrameSummary::residual_Nm);
    if (req.options.reserves.enabled) perRow("reserve_torques", &FrameSummary::reserve_torque_Nm);
  }
  w.endObject();
}

void writeEmgTiming(JsonWriter& w, const Model& model, const Request& req, const ComputeResult& res, const EmgTiming& emg) {
  bool any = false;
  for (const SideResult& side : res.sides) any = any || side.emg.has_value();
  if (!any) return;
  w.key("emg_timing");
  perSide(
      w, req, res, [](const SideResult& side) { return side.emg.has_value(); },
      [&](const SideResult& side) {
        const EmgConcordance& c = *side.emg;
        w.object([&] {
          w.member("source", emg.source);
          w.member("threshold", c.threshold);
          w.member("rule",
                   "a muscle is predicted on in a phase when its mean force over the phase's frames exceeds threshold x its peak "
                   "force over the trial; EMG is on when the on-intervals cover at least half of the phase; concordance is the "
                   "percentage of agreeing (muscle, phase) cells, phases without frames skipped");
          w.key("phases");
          w.beginArray();
          for (std::size_t k = 0; k < emg.phases.size(); ++k)
            w.object([&] {
              w.member("id", emg.phases[k].id);
              w.member("name", emg.phases[k].name);
              w.member("start_percent", emg.phases[k].start_percent);
              w.member("end_percent", emg.phases[k].end_percent);
              w.member("frames", static_cast<std::size_t>(c.phase_frames[k]));
            });
          w.endArray();
          w.key("muscles");
          w.object([&] {
            for (const EmgMuscle& em : c.muscles) {
              w.key(sideKeyed(model.muscles[em.muscle].id, side.side, req.suffixed));
              w.object([&] {
                w.key("on_intervals_percent");
                w.arrayOf(*em.on, [&](const std::array<double, 2>& iv) { w.arrayOf(iv, [&](double v) { w.value(v); }); });
                w.member("peak_force_N", em.peak_N);
                w.key("phases");
                w.object([&] {
                  for (std::size_t k = 0; k < emg.phases.size(); ++k) {
                    w.key(emg.phases[k].id);
                    if (!em.cells[k]) {
                      w.beginObject();
                      w.member("skipped", true);
                      w.endObject();
                      continue;
                    }
                    w.object([&] {
                      w.member("predicted", em.cells[k]->predicted);
                      w.member("emg", em.cells[k]->emg);
                      w.member("agree", em.cells[k]->agree());
                    });
                  }
                });
                w.member("agree", static_cast<std::size_t>(em.agree));
                w.member("cells", static_cast<std::size_t>(em.total));
                w.member("concordance_percent", em.concordancePercent());
              });
            }
          });
          w.member("agree", static_cast<std::size_t>(c.agree));
          w.member("cells", static_cast<std::size_t>(c.total));
          w.member("concordance_percent", c.concordancePercent());
        });
      });
}

void writeWarnings(JsonWriter& w, const std::vector<Warning>& warnings) {
  w.key("warnings");
  w.beginArray();
  for (const Warning& x : warnings) {
    w.beginObject();
    w.member("code", x.code);
    w.member("message", x.message);
    if (!x.muscle.empty()) w.member("muscle", x.muscle);
    if (!x.side.empty()) w.member("side", x.side);
    if (x.has_frames) {
      w.key("frames");
      w.beginArray();
      for (std::size_t f : x.frames) w.value(f);
      w.endArray();
    }
    w.endObject();
  }
  w.endArray();
}

}  // namespace

void writeResponse(const Model& model, const Request& req, const ComputeResult& res, const ResponseSink& sink, const Provenance* provenance) {
  JsonWriter w(sink);
  w.beginObject();
  w.member("endpoint", endpointPath(req.endpoint));
  w.key("model");
  w.beginObject();
  w.member("name", model.name);
  w.member("muscles", model.muscles.size());
  w.endObject();
  if (provenance) writeMeta(w, *provenance, req);
  if (req.suffixed) {
    w.key("sides");
    w.arrayOf(res.sides, [&](const SideResult& s) { w.value(sideKey(s.side)); });
  }
  w.key("time");
  const Trial& t = req.trial();
  w.series(res.frames, [&](std::size_t i) { return t.time_s[i]; });
  bool events = false;
  for (const SideResult& side : res.sides) events = events || !side.gait_percent.empty();
  writeGaitCycle(w, req, res);
  writeUnits(w, req, events);
  writeJointSeries(
      w, "coordinates", req, res, [](const FrameCoordinates& f, std::size_t c) { return f.q_rad[c]; }, &SideResult::patella_rad);
  writeJointSeries(
      w, "speeds", req, res, [](const FrameCoordinates& f, std::size_t c) { return f.qdot_rad_s[c]; }, &SideResult::patella_rad_s);
  writeSpeedsDerived(w, req, res);
  writeMuscles(w, model, req, res);
  w.key("frames");
  perSide(w, req, res, kEverySide, [&](const SideResult& side) { writeSideFrames(w, req, res, side); });
  if (res.emg_timing) writeEmgTiming(w, model, req, res, *res.emg_timing);
  writeWarnings(w, collectWarnings(model, req, res));
  w.endObject();
  w.finish();
}

std::size_t estimateResponseBytes(const ComputeResult& result) noexcept {
  constexpr std::size_t kBytesPerNumber = 20, kNumbersPerFrame = 30, kFixedBytes = 256;
  return kFixedBytes + result.sides.size() * result.frames * (result.slots.size() + kNumbersPerFrame) * kBytesPerNumber;
}

std::string encodeResponse(const Model& model, const Request& request, const ComputeResult& result, const Provenance* provenance) {
  std::string out;
  out.reserve(estimateResponseBytes(result));
  writeResponse(
      model, request, result,
      [&out](std::string_view piece) {
        out += piece;
        return true;
      },
      provenance);
  return out;
}

std::string encodeProblem(const Problem& p) {
  return writeToString([&](JsonWriter& w) {
    w.object([&] {
      w.member("type", p.type.empty() ? std::string("about:blank") : p.type);
      w.member("title", p.title);
      w.member("status", p.status);
      if (!p.detail.empty()) w.member("detail", p.detail);
      if (!p.instance.empty()) w.member("instance", p.instance);
      w.key("errors");
      w.arrayOf(p.errors, [&](const ProblemItem& e) {
        w.object([&] {
          w.member("pointer", e.pointer);
          w.member("code", itemCodeName(e.code));
          w.member("message", e.message);
          if (!e.part.empty()) {
            w.member("part", e.part);
            if (e.line) w.member("line", e.line);
            if (e.column) w.member("column", e.column);
          }
        });
      });
    });
  });
}

std::string encodeModel(const Model& m, const Subject* subject, Side side) {
  const auto coordinates = [](JsonWriter& w, int count, const auto& keep) {
    w.beginArray();
    for (int c = 0; c < count; ++c)
      if (keep(c)) w.value(kCoordIds[c]);
    w.endArray();
  };
  return writeToString(
      [&](JsonWriter& w) {
        w.object([&] {
          w.member("name", m.name);
          w.member("description", m.description);
          w.key("coordinates");
          w.arrayOf(m.coordinates, [&](const CoordinateInfo& c) {
            w.object([&] {
              w.member("id", c.id);
              w.key("range_rad");
              w.arrayOf(std::array<double, 2>{c.min_rad, c.max_rad}, [&](double v) { w.value(v); });
            });
          });
          w.key("torque_coordinates");
          coordinates(w, kNumTorqueCoords, [](int) { return true; });
          w.key("muscles");
          w.arrayOf(m.muscles, [&](const Muscle& mu) {
            w.object([&] {
              w.member("number", mu.number);
              w.member("id", mu.id);
              w.member("name", mu.name);
              w.member("max_isometric_force_N", mu.params.max_isometric_force_N);
              w.member("optimal_fiber_length_m", mu.params.optimal_fiber_length_m);
              w.member("pennation_angle_rad", mu.params.pennation_angle_rad);
              w.member("tendon_slack_length_m", mu.params.tendon_slack_length_m);
              w.key("coordinates");
              coordinates(w, kNumCoords, [&](int c) { return mu.crosses[c]; });
              w.member("path_points", mu.path.size());
            });
          });
          if (subject) {
            w.key("subject");
            w.object([&] {
              w.member("form", subject->form);
              w.member("side", sideKey(side));
              const SegmentScales& sc = subject->scales[index(side)];
              w.key("factors");
              w.object([&] {
                for (int b = 0; b < kNumBodies; ++b) {
                  w.key(kBodyNames[b]);
                  w.arrayOf(std::array<double, 3>{sc.factors[b].x(), sc.factors[b].y(), sc.factors[b].z()}, [&](double v) { w.value(v); });
                }
              });
              w.member("max_isometric_force_factor", sc.max_isometric_force_factor);
              if (subject->mass_kg) w.member("mass_kg", *subject->mass_kg);
              if (subject->height_m) w.member("height_m", *subject->height_m);
              w.member("strength", subject->strength);
              w.key("ignored_segments");
              w.arrayOf(subject->ignored_segments, [&](const std::string& seg) { w.value(seg); });
            });
          }
        });
      },
      16384);
}

std::string encodeReadiness(std::string_view status, std::size_t queue_depth, std::size_t queue_threshold) {
  return writeToString([&](JsonWriter& w) {
    w.object([&] {
      w.member("status", status);
      w.member("queue_depth", queue_depth);
      w.member("queue_threshold", queue_threshold);
    });
  });
}

std::string encodeHealth(const Model& m, std::size_t threads, std::string_view status) {
  return writeToString([&](JsonWriter& w) {
    w.beginObject();
    w.member("status", status);
    w.member("model", m.name);
    w.member("muscles", m.muscles.size());
    w.member("threads", threads);
    w.endObject();
  });
}

}  // namespace lemmm::service
