#pragma once
// Butterworth filters as second-order sections, applied forward and backward (zero lag), written exactly as
// SciPy defines them, so that a lab can reproduce lemmm's filtering in Python:
//   sos = scipy.signal.butter(order, cutoff_hz, btype, output="sos", fs=fs_hz)
//   y   = scipy.signal.sosfiltfilt(sos, x)            (padtype="odd", padlen = 3 * ntaps: its defaults)
// The design follows scipy.signal's own steps (buttap, lp2lp/lp2hp/lp2bp_zpk with the bilinear transform's
// pre-warping, bilinear_zpk, zpk2sos with pairing="nearest"); filtering is the transposed direct form II
// of sosfilt, started from sosfilt_zi's steady state. Used for the coordinates before inverse dynamics
// (DESIGN 6b, 6 Hz as OpenSim's ID tool) and for raw EMG (DESIGN 6c). Outside the per-frame kernels: these
// allocate.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace lemmm {

enum class FilterBand { LowPass, HighPass, BandPass };

// One second-order section: b0 b1 b2 a0 a1 a2 (a0 = 1), as a row of SciPy's sos array.
using SosSection = std::array<double, 6>;

// The digital Butterworth filter of `order` (>= 1) with cutoff(s) in Hz (one for low- and high-pass, low
// and high for band-pass; each in (0, fs/2)) at sampling rate fs_hz. Callers check user settings first
// and report them at their pointer; a bad argument here is a caller's bug (LEMMM_DEMAND: InternalError).
std::vector<SosSection> butterworthSos(int order, std::span<const double> cutoff_hz, FilterBand band, double fs_hz);

// sosfilt: the sections in cascade over x, from the states zi (two per section; empty: zero), which hold
// the final states after.
std::vector<double> sosFilter(std::span<const SosSection> sos, std::span<const double> x, std::vector<std::array<double, 2>>* zi = nullptr);

// sosfilt_zi: the states of a unit step's steady state (multiply by x[0] to start on a constant).
std::vector<std::array<double, 2>> sosFilterInitialStates(std::span<const SosSection> sos);

// The edge sosfiltfilt extends the signal by (its default padlen): 3 * (2 * sections + 1 - min(number of
// sections with b2 = 0, number with a2 = 0)). A signal must be longer than it.
std::size_t sosFiltFiltPadding(std::span<const SosSection> sos);

// sosfiltfilt with its defaults: odd extension by sosFiltFiltPadding samples at each end, forward from
// zi * first sample, backward from zi * last output. x must be longer than the padding (LEMMM_DEMAND).
std::vector<double> sosFiltFilt(std::span<const SosSection> sos, std::span<const double> x);

}  // namespace lemmm
