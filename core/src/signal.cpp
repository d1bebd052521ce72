#include "lemmm/signal.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "lemmm/errors.hpp"

namespace lemmm {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Zeros, poles and gain of a filter (SciPy's zpk form).
struct Zpk {
  std::vector<Complex> z, p;
  double k = 1.0;
};

// buttap: the analog prototype, poles -exp(i pi m / 2N) for m = -N+1, -N+3, ..., N-1; no zeros; gain 1.
Zpk butterPrototype(int n) {
  Zpk f;
  for (int m = -n + 1; m < n; m += 2) f.p.push_back(-std::exp(Complex(0.0, kPi * m / (2.0 * n))));
  return f;
}

Complex prod(const std::vector<Complex>& v, Complex shift, double sign) {
  Complex r(1.0, 0.0);
  for (const Complex& x : v) r *= shift + sign * x;
  return r;
}

// lp2lp_zpk, lp2hp_zpk and lp2bp_zpk of scipy.signal (analog frequency transforms).
Zpk lowpass(Zpk f, double wo) {
  const int degree = static_cast<int>(f.p.size() - f.z.size());
  for (Complex& z : f.z) z *= wo;
  for (Complex& p : f.p) p *= wo;
  f.k *= std::pow(wo, degree);
  return f;
}

Zpk highpass(Zpk f, double wo) {
  const int degree = static_cast<int>(f.p.size() - f.z.size());
  const double gain = std::real(prod(f.z, 0.0, -1.0) / prod(f.p, 0.0, -1.0));
  for (Complex& z : f.z) z = wo / z;
  for (Complex& p : f.p) p = wo / p;
  f.z.insert(f.z.end(), static_cast<std::size_t>(degree), Complex(0.0, 0.0));
  f.k *= gain;
  return f;
}

Zpk bandpass(const Zpk& f, double wo, double bw) {
  const int degree = static_cast<int>(f.p.size() - f.z.size());
  Zpk out;
  const auto split = [&](const std::vector<Complex>& in, std::vector<Complex>& to) {
    std::vector<Complex> lp;
    for (const Complex& x : in) lp.push_back(x * bw / 2.0);  // z * bw / 2, rounded as SciPy writes it
    for (const Complex& x : lp) to.push_back(x + std::sqrt(x * x - wo * wo));
    for (const Complex& x : lp) to.push_back(x - std::sqrt(x * x - wo * wo));
  };
  split(f.z, out.z);
  split(f.p, out.p);
  out.z.insert(out.z.end(), static_cast<std::size_t>(degree), Complex(0.0, 0.0));
  out.k = f.k * std::pow(bw, degree);
  return out;
}

// bilinear_zpk with fs = 2 (frequencies normalised to Nyquist, as butter does).
Zpk bilinear(const Zpk& f) {
  constexpr double fs2 = 4.0;
  const int degree = static_cast<int>(f.p.size() - f.z.size());
  Zpk out;
  for (const Complex& z : f.z) out.z.push_back((fs2 + z) / (fs2 - z));
  for (const Complex& p : f.p) out.p.push_back((fs2 + p) / (fs2 - p));
  out.z.insert(out.z.end(), static_cast<std::size_t>(degree), Complex(-1.0, 0.0));
  out.k = f.k * std::real(prod(f.z, fs2, -1.0) / prod(f.p, fs2, -1.0));
  return out;
}

constexpr double kTol = 100 * 2.220446049250313e-16;  // _cplxreal's tolerance: 100 eps

bool isReal(const Complex& c) { return c.imag() == 0.0; }

// _cplxreal: the complex values with positive imaginary part (each conjugate pair once, averaged), sorted
// by real part then |imag|, followed by the real values sorted.
std::vector<Complex> conjugatePairsThenReals(std::vector<Complex> v) {
  std::stable_sort(v.begin(), v.end(), [](const Complex& a, const Complex& b) {
    return a.real() != b.real() ? a.real() < b.real() : std::abs(a.imag()) < std::abs(b.imag());
  });
  std::vector<Complex> reals, pos, neg;
  for (const Complex& c : v) {
    if (std::abs(c.imag()) <= kTol * std::abs(c))
      reals.emplace_back(c.real(), 0.0);
    else
      (c.imag() > 0 ? pos : neg).push_back(c);
  }
  LEMMM_DEMAND(pos.size() == neg.size(), "complex values without their conjugates");
  std::vector<Complex> out;
  for (std::size_t i = 0; i < pos.size(); ++i) out.push_back((pos[i] + std::conj(neg[i])) / 2.0);
  out.insert(out.end(), reals.begin(), reals.end());
  return out;
}

std::size_t worst(const std::vector<Complex>& p) {  // the pole nearest the unit circle
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (std::abs(1.0 - std::abs(p[i])) < std::abs(1.0 - std::abs(p[best]))) best = i;
  return best;
}

enum class Which { Any, Real, NonReal };

// _nearest_real_complex_idx: the index of the value of `from` nearest `to`, among the real or the complex
// ones only if asked (the first of equally near ones: argsort is stable here).
std::size_t nearest(const std::vector<Complex>& from, const Complex& to, Which which) {
  std::size_t best = from.size();
  for (std::size_t i = 0; i < from.size(); ++i) {
    if ((which == Which::Real && !isReal(from[i])) || (which == Which::NonReal && isReal(from[i]))) continue;
    if (best == from.size() || std::abs(from[i] - to) < std::abs(from[best] - to)) best = i;
  }
  LEMMM_DEMAND(best < from.size(), "no zero to pair");
  return best;
}

Complex take(std::vector<Complex>& v, std::size_t i) {
  const Complex c = v[i];
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  return c;
}

// zpk2sos with pairing "nearest" (butter's default for digital filters): the pole nearest the unit circle
// with its conjugate (or the worst remaining real pole) and the zeros nearest it, section by section, the
// worst last; the gain goes to the first section.
std::vector<SosSection> zpkToSos(Zpk f) {
  const std::size_t n = std::max(f.z.size(), f.p.size());
  f.z.resize(n, Complex(0.0, 0.0));
  f.p.resize(n, Complex(0.0, 0.0));
  const std::size_t sections = (n + 1) / 2;
  if (n % 2 == 1) {
    f.p.emplace_back(0.0, 0.0);
    f.z.emplace_back(0.0, 0.0);
  }
  std::vector<Complex> z = conjugatePairsThenReals(f.z), p = conjugatePairsThenReals(f.p);
  const auto realCount = [](const std::vector<Complex>& v) { return std::count_if(v.begin(), v.end(), isReal); };
  struct Pairing {
    Complex z1, z2, p1, p2;
    int zeros = 2;  // how many of z1, z2 the section has (_single_zpksos right-aligns a shorter numerator)
  };
  std::vector<Pairing> pairs;
  for (std::size_t s = 0; s < sections; ++s) {
    const Complex p1 = take(p, worst(p));
    Complex p2, z1, z2;
    int zeros = 2;
    if (isReal(p1) && realCount(p) == 0) {  // the last real pole: with the nearest real zero
      z1 = take(z, nearest(z, p1, Which::Real));
      p2 = z2 = 0.0;
    } else if (p.size() + 1 == z.size() && !isReal(p1) && realCount(p) == 1 && realCount(z) == 1) {
      z1 = take(z, nearest(z, p1, Which::NonReal));  // a complex pair must take complex zeros
      p2 = std::conj(p1);
      z2 = std::conj(z1);
    } else {
      if (isReal(p1)) {
        std::vector<std::size_t> reals;
        std::vector<Complex> rp;
        for (std::size_t i = 0; i < p.size(); ++i)
          if (isReal(p[i])) {
            reals.push_back(i);
            rp.push_back(p[i]);
          }
        p2 = take(p, reals[worst(rp)]);
      } else {
        p2 = std::conj(p1);
      }
      if (!z.empty()) {
        z1 = take(z, nearest(z, p1, Which::Any));
        if (!isReal(z1))
          z2 = std::conj(z1);
        else if (!z.empty())
          z2 = take(z, nearest(z, p1, Which::Real));
        else
          zeros = 1;
      } else {
        zeros = 0;  // no more zeros
      }
    }
    pairs.push_back({z1, z2, p1, p2, zeros});
  }
  std::reverse(pairs.begin(), pairs.end());
  std::vector<SosSection> sos;
  for (std::size_t s = 0; s < sections; ++s) {
    const Pairing& q = pairs[s];
    const double k = s == 0 ? f.k : 1.0;
    // zpk2tf: b = poly(z), a = poly(p), real parts (the roots come in conjugate pairs or are real); the
    // gain multiplies the first section's numerator.
    SosSection c{};
    if (q.zeros == 2)
      c = {1.0, std::real(-(q.z1 + q.z2)), std::real(q.z1 * q.z2)};
    else if (q.zeros == 1)
      c = {0.0, 1.0, std::real(-q.z1)};
    else
      c = {0.0, 0.0, 1.0};
    for (int i = 0; i < 3; ++i) c[i] *= k;
    c[3] = 1.0;
    c[4] = std::real(-(q.p1 + q.p2));
    c[5] = std::real(q.p1 * q.p2);
    sos.push_back(c);
  }
  return sos;
}

}  // namespace

std::vector<SosSection> butterworthSos(int order, std::span<const double> cutoff_hz, FilterBand band, double fs_hz) {
  LEMMM_DEMAND(order >= 1 && std::isfinite(fs_hz) && fs_hz > 0.0, "butterworthSos: order >= 1 and a positive sampling rate");
  LEMMM_DEMAND(cutoff_hz.size() == (band == FilterBand::BandPass ? 2u : 1u), "butterworthSos: one cutoff, or two for band-pass");
  std::vector<double> warped;
  for (double c : cutoff_hz) {
    const double wn = 2.0 * c / fs_hz;  // butter's Wn, normalised to Nyquist
    LEMMM_DEMAND(wn > 0.0 && wn < 1.0, "butterworthSos: a cutoff in (0, fs/2), got " + std::to_string(c) + " Hz");
    warped.push_back(4.0 * std::tan(kPi * wn / 2.0));  // 2 fs tan(pi Wn / fs) with fs = 2
  }
  const Zpk proto = butterPrototype(order);
  Zpk analog;
  switch (band) {
    case FilterBand::LowPass: analog = lowpass(proto, warped[0]); break;
    case FilterBand::HighPass: analog = highpass(proto, warped[0]); break;
    case FilterBand::BandPass:
      LEMMM_DEMAND(warped[0] < warped[1], "butterworthSos: band-pass cutoffs low < high");
      analog = bandpass(proto, std::sqrt(warped[0] * warped[1]), warped[1] - warped[0]);
      break;
  }
  return zpkToSos(bilinear(analog));
}

std::vector<double> sosFilter(std::span<const SosSection> sos, std::span<const double> x, std::vector<std::array<double, 2>>* zi) {
  std::vector<std::array<double, 2>> zero(sos.size(), {0.0, 0.0});
  std::vector<std::array<double, 2>>& z = zi ? *zi : zero;
  if (z.empty()) z = zero;
  LEMMM_DEMAND(z.size() == sos.size(), "sosFilter: two states per section");
  std::vector<double> y(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) {
    double cur = x[n];
    for (std::size_t s = 0; s < sos.size(); ++s) {  // transposed direct form II (scipy's _sosfilt)
      const SosSection& c = sos[s];
      const double out = c[0] * cur + z[s][0];
      z[s][0] = c[1] * cur - c[4] * out + z[s][1];
      z[s][1] = c[2] * cur - c[5] * out;
      cur = out;
    }
    y[n] = cur;
  }
  return y;
}

std::vector<std::array<double, 2>> sosFilterInitialStates(std::span<const SosSection> sos) {
  std::vector<std::array<double, 2>> zi;
  double scale = 1.0;
  for (const SosSection& c : sos) {
    // lfilter_zi: solve (I - companion(a)^T) zi = b[1:] - a[1:] b0, here [[1 + a1, -1], [a2, 1]].
    const double b0 = c[0] / c[3], b1 = c[1] / c[3], b2 = c[2] / c[3], a1 = c[4] / c[3], a2 = c[5] / c[3];
    const double r0 = b1 - a1 * b0, r1 = b2 - a2 * b0;
    const double det = (1.0 + a1) + a2;
    const double z0 = (r0 + r1) / det;
    zi.push_back({scale * z0, scale * (r1 - a2 * z0)});
    scale *= (c[0] + c[1] + c[2]) / (c[3] + c[4] + c[5]);  // the section's gain at zero frequency
  }
  return zi;
}

std::size_t sosFiltFiltPadding(std::span<const SosSection> sos) {
  const auto b2zero = std::count_if(sos.begin(), sos.end(), [](const SosSection& c) { return c[2] == 0.0; });
  const auto a2zero = std::count_if(sos.begin(), sos.end(), [](const SosSection& c) { return c[5] == 0.0; });
  const std::size_t ntaps = 2 * sos.size() + 1 - static_cast<std::size_t>(std::min(b2zero, a2zero));
  return 3 * ntaps;
}

std::vector<double> sosFiltFilt(std::span<const SosSection> sos, std::span<const double> x) {
  const std::size_t edge = sosFiltFiltPadding(sos), n = x.size();
  LEMMM_DEMAND(n > edge, "sosFiltFilt: the signal must be longer than the padding (" + std::to_string(edge) + " samples)");
  // odd_ext: 2 x[0] - x[edge..1], x, 2 x[n-1] - x[n-2..n-1-edge].
  std::vector<double> ext;
  ext.reserve(n + 2 * edge);
  for (std::size_t i = edge; i >= 1; --i) ext.push_back(2.0 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= edge; ++i) ext.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
  const std::vector<std::array<double, 2>> zi = sosFilterInitialStates(sos);
  std::vector<std::array<double, 2>> state = zi;
  for (auto& s : state) s = {s[0] * ext.front(), s[1] * ext.front()};
  std::vector<double> y = sosFilter(sos, ext, &state);
  std::reverse(y.begin(), y.end());
  state = zi;
  for (auto& s : state) s = {s[0] * y.front(), s[1] * y.front()};
  y = sosFilter(sos, y, &state);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(edge), y.end() - static_cast<std::ptrdiff_t>(edge)};
}

}  // namespace lemmm
