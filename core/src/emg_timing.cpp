#include "lemmm/emg_timing.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lemmm/model_io.hpp"

namespace lemmm {

const std::vector<std::array<double, 2>>* EmgTiming::intervals(std::string_view muscle_id) const noexcept {
  for (const auto& [id, iv] : on)
    if (id == muscle_id) return &iv;
  return nullptr;
}

namespace {

using ojson = nlohmann::ordered_json;

std::array<double, 2> percentInterval(const ojson& v, const std::string& ptr) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw ModelError(ptr, "must be [start, end] in percent of the gait cycle");
  const std::array<double, 2> iv{v[0].get<double>(), v[1].get<double>()};
  if (!(iv[0] >= 0.0 && iv[0] < iv[1] && iv[1] <= 100.0)) throw ModelError(ptr, "must satisfy 0 <= start < end <= 100");
  return iv;
}

}  // namespace

std::shared_ptr<const EmgTiming> parseEmgTiming(std::string_view text) {
  ojson doc;
  try {
    doc = ojson::parse(text);
  } catch (const ojson::exception& e) {
    throw ModelError("", std::string("not valid JSON: ") + e.what());
  }
  auto out = std::make_shared<EmgTiming>();
  if (!doc.is_object()) throw ModelError("", "must be a JSON object");
  if (doc.contains("source") && doc["source"].is_string()) out->source = doc["source"].get<std::string>();
  const auto phases = doc.find("phases");
  if (phases == doc.end() || !phases->is_object() || phases->empty()) throw ModelError("/phases", "must map phase ids to [start, end]");
  const ojson names = doc.value("phase_names", ojson::object());
  for (auto it = phases->begin(); it != phases->end(); ++it) {
    const auto iv = percentInterval(it.value(), "/phases/" + it.key());
    EmgPhase p{it.key(), names.contains(it.key()) && names[it.key()].is_string() ? names[it.key()].get<std::string>() : it.key(), iv[0], iv[1]};
    if (!out->phases.empty() && p.start_percent < out->phases.back().end_percent)
      throw ModelError("/phases/" + it.key(), "phases must follow each other in cycle order without overlap");
    out->phases.push_back(std::move(p));
  }
  const auto on = doc.find("on");
  if (on == doc.end() || !on->is_object()) throw ModelError("/on", "must map muscle ids to lists of [start, end]");
  for (auto it = on->begin(); it != on->end(); ++it) {
    const std::string ptr = "/on/" + it.key();
    if (!it.value().is_array()) throw ModelError(ptr, "must be a list of [start, end]");
    std::vector<std::array<double, 2>> ivs;
    for (std::size_t k = 0; k < it.value().size(); ++k) ivs.push_back(percentInterval(it.value()[k], ptr + "/" + std::to_string(k)));
    out->on.emplace_back(it.key(), std::move(ivs));
  }
  return out;
}

std::shared_ptr<const EmgTiming> loadEmgTiming(const std::string& path) { return parseEmgTiming(readDataFile(path, "EMG timing")); }

std::string defaultEmgTimingPath() { return defaultDataDir() + "/emg/perry1992_emg_timing.json"; }

double coverage(const std::vector<std::array<double, 2>>& intervals, double start, double end) noexcept {
  if (!(end > start)) return 0.0;
  double covered = 0.0;
  for (const auto& iv : intervals) covered += std::max(0.0, std::min(end, iv[1]) - std::max(start, iv[0]));
  return covered / (end - start);
}

EmgConcordance computeEmgConcordance(const EmgTiming& emg, const Model& model, const std::vector<double>& pct,
                                     const std::function<double(std::size_t, std::size_t)>& force, double threshold) {
  EmgConcordance out;
  out.threshold = threshold;
  const std::size_t nf = pct.size(), np = emg.phases.size();
  const auto inPhase = [&](std::size_t i, const EmgPhase& p) { return pct[i] >= p.start_percent && pct[i] <= p.end_percent; };
  out.phase_frames.assign(np, 0);
  for (std::size_t k = 0; k < np; ++k)
    for (std::size_t i = 0; i < nf; ++i) out.phase_frames[k] += inPhase(i, emg.phases[k]) ? 1 : 0;
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const auto* on = emg.intervals(model.muscles[m].id);
    if (!on) continue;
    EmgMuscle em;
    em.muscle = m;
    em.on = on;
    for (std::size_t i = 0; i < nf; ++i) em.peak_N = std::max(em.peak_N, force(m, i));
    for (std::size_t k = 0; k < np; ++k) {
      const EmgPhase& p = emg.phases[k];
      if (out.phase_frames[k] == 0) {
        em.cells.emplace_back();
        continue;
      }
      double sum = 0.0;
      for (std::size_t i = 0; i < nf; ++i)
        if (inPhase(i, p)) sum += force(m, i);
      EmgCell c;
      c.predicted = sum / out.phase_frames[k] > threshold * em.peak_N;
      c.emg = coverage(*on, p.start_percent, p.end_percent) >= 0.5;
      em.cells.push_back(c);
      ++em.total;
      em.agree += c.agree() ? 1 : 0;
    }
    out.agree += em.agree;
    out.total += em.total;
    out.muscles.push_back(std::move(em));
  }
  return out;
}

}  // namespace lemmm
