#include "lemmm/emg_processing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lemmm/errors.hpp"
#include "lemmm/signal.hpp"

namespace lemmm {

std::vector<double> emgEnvelope(std::span<const double> raw, double fs_hz, const EmgFilterSettings& s) {
  LEMMM_DEMAND(!raw.empty(), "emgEnvelope: an empty signal");
  double sum = 0.0;
  for (double v : raw) sum += v;
  const double mean = sum / static_cast<double>(raw.size());
  std::vector<double> x(raw.begin(), raw.end());
  for (double& v : x) v -= mean;
  const double band[2] = {s.band_low_hz, s.band_high_hz};
  std::vector<double> y = sosFiltFilt(butterworthSos(s.order, band, FilterBand::BandPass, fs_hz), x);
  for (double& v : y) v = std::abs(v);
  const double envelope[1] = {s.envelope_hz};
  return sosFiltFilt(butterworthSos(s.order, envelope, FilterBand::LowPass, fs_hz), y);
}

std::vector<double> resampleLinear(std::span<const double> t, std::span<const double> v, std::span<const double> at) {
  LEMMM_DEMAND(t.size() == v.size() && !t.empty(), "resampleLinear: one value per time");
  std::vector<double> out;
  out.reserve(at.size());
  std::size_t j = 0;
  for (double x : at) {
    LEMMM_DEMAND(x >= t.front() && x <= t.back(), "resampleLinear: a time outside the samples' span");
    // The interval [t[j], t[j+1]] holding x; times to sample at usually increase, so j moves forward.
    if (j > 0 && x < t[j]) j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
    while (j + 1 < t.size() && t[j + 1] <= x) ++j;
    if (j + 1 == t.size()) {
      out.push_back(v.back());
      continue;
    }
    const double w = (x - t[j]) / (t[j + 1] - t[j]);
    out.push_back(v[j] + w * (v[j + 1] - v[j]));
  }
  return out;
}

double pearson(std::span<const double> a, std::span<const double> b) {
  LEMMM_DEMAND(a.size() == b.size() && a.size() >= 2, "pearson: two series of one length >= 2");
  const double n = static_cast<double>(a.size());
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  if (saa == 0.0 || sbb == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return sab / std::sqrt(saa * sbb);
}

LagResult bestLag(std::span<const double> predicted, std::span<const double> measured, double dt_s, double max_lag_s) {
  LEMMM_DEMAND(predicted.size() == measured.size() && dt_s > 0.0 && max_lag_s >= 0.0, "bestLag: two series of one length");
  const long n = static_cast<long>(predicted.size());
  const long kmax = static_cast<long>(std::floor(max_lag_s / dt_s + 1e-9));
  LagResult best{0.0, std::numeric_limits<double>::quiet_NaN()};
  long bestK = 0;
  for (long k = 0; k <= kmax; ++k)
    for (long sign : {1L, -1L}) {
      if (k == 0 && sign < 0) continue;
      const long s = sign * k;
      const long from = std::max(0L, -s), to = std::min(n, n - s);  // i with both i and i + s inside
      if (to - from < 3) continue;
      const double r = pearson(predicted.subspan(static_cast<std::size_t>(from), static_cast<std::size_t>(to - from)),
                               measured.subspan(static_cast<std::size_t>(from + s), static_cast<std::size_t>(to - from)));
      if (std::isnan(r)) continue;
      if (std::isnan(best.r) || r > best.r || (r == best.r && std::labs(s) < std::labs(bestK))) {
        best = {-static_cast<double>(s) * dt_s, r};  // measured[i + s] matches predicted[i]: it leads by -s frames
        bestK = s;
      }
    }
  return best;
}

double onAgreement(std::span<const double> a, std::span<const double> b, double threshold) {
  LEMMM_DEMAND(a.size() == b.size() && !a.empty(), "onAgreement: two series of one length");
  const double pa = *std::max_element(a.begin(), a.end()), pb = *std::max_element(b.begin(), b.end());
  std::size_t agree = 0;
  for (std::size_t i = 0; i < a.size(); ++i) agree += (a[i] > threshold * pa) == (b[i] > threshold * pb) ? 1 : 0;
  return static_cast<double>(agree) / static_cast<double>(a.size());
}

}  // namespace lemmm
