#pragma once
// Measured EMG against predicted activation (DESIGN section 6c): a raw channel into its linear envelope
// (mean removed, band-pass, full-wave rectified, low-pass; every filter a zero-lag Butterworth as SciPy's
// sosfiltfilt, lemmm/signal.hpp), resampling onto the trial's frames, and the agreement measures a muscle's
// comparison reports. Outside the per-frame kernels: these allocate.
#include <cstddef>
#include <span>
#include <vector>

namespace lemmm {

// The settings of raw EMG's processing (the defaults of options.emg; each cutoff in Hz).
struct EmgFilterSettings {
  int order = 4;                                    // of each Butterworth design
  double band_low_hz = 20.0, band_high_hz = 450.0;  // band-pass of the raw signal: movement artefact, noise
  double envelope_hz = 6.0;                         // low-pass of the rectified signal: the linear envelope
};

// The linear envelope of one raw channel sampled at fs_hz:
//   y = sosfiltfilt(butter(order, envelope_hz, fs=fs), |sosfiltfilt(butter(order, [low, high], "bandpass",
//       fs=fs), x - mean(x))|)
// The caller checks the settings against fs (every cutoff below fs / 2, low < high) and the length (more
// than sosFiltFiltPadding of the band-pass); a violation here is a caller's bug (LEMMM_DEMAND).
std::vector<double> emgEnvelope(std::span<const double> raw, double fs_hz, const EmgFilterSettings& settings = {});

// Linear interpolation of values sampled at the increasing times time_s, at each of at_s (which must lie in
// [time_s.front(), time_s.back()]).
std::vector<double> resampleLinear(std::span<const double> time_s, std::span<const double> values, std::span<const double> at_s);

// Pearson's correlation of two series of one length (>= 2); NaN when either is constant.
double pearson(std::span<const double> a, std::span<const double> b);

// The shift of `measured` against `predicted` (frames dt_s apart) within +-max_lag_s that maximises their
// correlation over the frames both cover: r(k) = pearson(predicted[i], measured[i - k]), lag_s = k dt_s,
// positive when the measured envelope leads the activation (DESIGN 6c: EMG precedes force by the
// electromechanical delay). Ties go to the smaller |k|; a shift leaving fewer than 3 common frames is not
// tried.
struct LagResult {
  double lag_s = 0.0;
  double r = 0.0;
};
LagResult bestLag(std::span<const double> predicted, std::span<const double> measured, double dt_s, double max_lag_s = 0.1);

// The share of frames (0 to 1) where both series are "on" or both "off"; on means above `threshold` times
// the series' own peak.
double onAgreement(std::span<const double> a, std::span<const double> b, double threshold = 0.2);

}  // namespace lemmm
