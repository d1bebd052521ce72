// Google Benchmarks of lemmm_formats: reading a 10 000-row, two-leg IK .mot (40 columns, OpenSim's
// space-padded "%16.8f" between tabs, degrees) and its ID .sto (40 columns, "%.8f", float-noise times),
// generated here; assembling the trial from the pair; writing a table back. The budget for reading the
// pair is 20 ms (docs/formats.md). Run: build/release/bench/lemmm_bench_formats --benchmark_repetitions=10
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lemmm/formats/storage.hpp"
#include "lemmm/formats/trial_assembly.hpp"

namespace lemmm::formats {
namespace {

constexpr std::size_t kRows = 10000;

std::vector<std::string> ikColumns() {
  std::vector<std::string> c = {"time", "pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx", "pelvis_ty", "pelvis_tz"};
  for (const char* side : {"_r", "_l"})
    for (const char* q :
         {"hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "knee_angle_beta", "ankle_angle", "subtalar_angle", "mtp_angle"})
      c.push_back(std::string(q) + side);
  for (const char* q : {"lumbar_extension", "lumbar_bending", "lumbar_rotation"}) c.emplace_back(q);
  for (const char* side : {"_r", "_l"})
    for (const char* q : {"arm_flex", "arm_add", "arm_rot", "elbow_flex", "pro_sup", "wrist_flex", "wrist_dev"}) c.push_back(std::string(q) + side);
  return c;  // 40
}

// A Storage file of kRows rows: column 0 the time (+ noise), the others smooth waves, printed with fmt.
std::string storageText(const char* title, bool degrees, const std::vector<std::string>& columns, const char* fmt, double noise) {
  std::string s = std::string(title) + "\nversion=1\nnRows=" + std::to_string(kRows) + "\nnColumns=" + std::to_string(columns.size()) +
                  "\ninDegrees=" + (degrees ? "yes" : "no") + "\nendheader\n";
  for (std::size_t c = 0; c < columns.size(); ++c) s += (c ? "\t" : "") + columns[c];
  s += '\n';
  char buf[64];
  for (std::size_t r = 0; r < kRows; ++r) {
    const double t = 0.01 * static_cast<double>(r);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = c == 0 ? t + (r % 3 == 0 ? -noise : noise / 2) : 40.0 * std::sin(6.3 * t + static_cast<double>(c));
      std::snprintf(buf, sizeof buf, fmt, v);
      if (c) s += '\t';
      s += buf;
    }
    s += '\n';
  }
  return s;
}

struct Files {
  std::string mot;
  std::string sto;
  Files() {
    const std::vector<std::string> ik = ikColumns();
    std::vector<std::string> id = {"time"};
    for (std::size_t c = 1; c < ik.size(); ++c) id.push_back(ik[c] + (ik[c].starts_with("pelvis_t") && c > 3 ? "_force" : "_moment"));
    mot = storageText("Coordinates", true, ik, "%16.8f", 0.0);
    sto = storageText("Inverse Dynamics Generalized Forces", false, id, "%.8f", 6.6e-7);
  }
};

const Files& files() {
  static const Files f;
  return f;
}

void BM_ReadIkIdPair(benchmark::State& state) {
  const Files& f = files();
  for (auto _ : state) {
    StorageTable ik = readStorage(f.mot, "kinematics");
    StorageTable id = readStorage(f.sto, "kinetics");
    benchmark::DoNotOptimize(ik.values.data());
    benchmark::DoNotOptimize(id.values.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * (f.mot.size() + f.sto.size())));
  state.SetLabel("10000 rows x 40 columns, .mot + .sto (" + std::to_string((f.mot.size() + f.sto.size()) >> 20) + " MiB)");
}
BENCHMARK(BM_ReadIkIdPair)->Unit(benchmark::kMillisecond);

void BM_ReadAndAssemble(benchmark::State& state) {
  const Files& f = files();
  for (auto _ : state) {
    const StorageTable ik = readStorage(f.mot, "kinematics");
    const StorageTable id = readStorage(f.sto, "kinetics");
    AssembledTrial a = assembleTrial(ik, &id);
    benchmark::DoNotOptimize(a.time_s.data());
  }
  state.SetLabel("the pair read, then both legs assembled (pairing by time, degrees to rad)");
}
BENCHMARK(BM_ReadAndAssemble)->Unit(benchmark::kMillisecond);

void BM_WriteStorage(benchmark::State& state) {
  const StorageTable ik = readStorage(files().mot, "kinematics");
  for (auto _ : state) {
    std::string s = writeStorage(ik);
    benchmark::DoNotOptimize(s.data());
  }
  state.SetLabel("the 10000 x 40 IK table, shortest round-trip numbers");
}
BENCHMARK(BM_WriteStorage)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lemmm::formats

BENCHMARK_MAIN();
