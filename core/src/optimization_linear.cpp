// p = 1 (a linear criterion): a dense bounded-variable primal simplex method with Bland's rule (which
// cannot cycle). The problem has at most six equality rows, so the basis inverse is kept explicitly.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "optimization_internal.hpp"

namespace lemmm::detail {
namespace {

constexpr int kMaxCols = 2 * kMaxVars + kMaxRows;
enum class At : std::uint8_t { Lower, Upper, Basic };

struct Lp {
  int m = 0, n = 0;  // rows; columns (structural, then one artificial per row)
  Eigen::Matrix<double, kMaxRows, kMaxCols> A = Eigen::Matrix<double, kMaxRows, kMaxCols>::Zero();
  std::array<double, kMaxCols> lo{}, up{}, x{};
  std::array<At, kMaxCols> at{};
  std::array<int, kMaxRows> basis{};
  Eigen::Matrix<double, kMaxRows, kMaxRows> Binv = Eigen::Matrix<double, kMaxRows, kMaxRows>::Zero();
};

bool iterate(Lp& lp, const std::array<double, kMaxCols>& c, int& iterations) {
  const int m = lp.m;
  double cmax = 0.0;
  for (int j = 0; j < lp.n; ++j) cmax = std::max(cmax, std::abs(c[static_cast<std::size_t>(j)]));
  double amax = 0.0;
  for (int j = 0; j < lp.n; ++j) amax = std::max(amax, lp.A.col(j).head(m).cwiseAbs().maxCoeff());
  const double epsCost = 1e-11 * std::max(cmax, 1e-300) * std::max(1.0, amax);
  const double epsPivot = 1e-11;
  for (int guard = 0; guard < 20000; ++guard) {
    ++iterations;
    Eigen::Matrix<double, kMaxRows, 1> cb = Eigen::Matrix<double, kMaxRows, 1>::Zero();
    for (int i = 0; i < m; ++i) cb(i) = c[static_cast<std::size_t>(lp.basis[static_cast<std::size_t>(i)])];
    const Eigen::Matrix<double, kMaxRows, 1> y = lp.Binv.transpose() * cb;  // simplex multipliers
    int enter = -1;
    double dir = 0.0;
    for (int j = 0; j < lp.n; ++j) {  // Bland: the lowest eligible index
      const auto uj = static_cast<std::size_t>(j);
      if (lp.at[uj] == At::Basic || lp.up[uj] <= lp.lo[uj]) continue;
      double yd = 0.0;  // y . a_j (a plain loop: GCC 12 misreads Eigen's vectorised head(m).dot as out of bounds)
      for (int i = 0; i < m; ++i) yd += y(i) * lp.A(i, j);
      const double d = c[uj] - yd;
      if (lp.at[uj] == At::Lower && d < -epsCost) { enter = j; dir = 1.0; break; }
      if (lp.at[uj] == At::Upper && d > epsCost) { enter = j; dir = -1.0; break; }
    }
    if (enter < 0) return true;  // optimal
    const auto ue = static_cast<std::size_t>(enter);
    const Eigen::Matrix<double, kMaxRows, 1> w = lp.Binv * lp.A.col(enter);
    double theta = lp.up[ue] - lp.lo[ue];  // bound flip
    int leave = -1;
    for (int i = 0; i < m; ++i) {
      const auto bi = static_cast<std::size_t>(lp.basis[static_cast<std::size_t>(i)]);
      const double rate = dir * w(i);  // basic variable changes by -rate * theta
      double t = std::numeric_limits<double>::infinity();
      if (rate > epsPivot) t = (lp.x[bi] - lp.lo[bi]) / rate;
      else if (rate < -epsPivot && std::isfinite(lp.up[bi])) t = (lp.up[bi] - lp.x[bi]) / -rate;
      t = std::max(t, 0.0);
      if (t < theta || (t == theta && leave >= 0 && lp.basis[static_cast<std::size_t>(i)] < lp.basis[static_cast<std::size_t>(leave)])) {
        theta = t;
        leave = i;
      }
    }
    if (!std::isfinite(theta)) return false;  // unbounded (cannot happen with positive costs)
    lp.x[ue] += dir * theta;
    for (int i = 0; i < m; ++i) lp.x[static_cast<std::size_t>(lp.basis[static_cast<std::size_t>(i)])] -= dir * theta * w(i);
    if (leave < 0) {
      lp.at[ue] = dir > 0 ? At::Upper : At::Lower;
      lp.x[ue] = dir > 0 ? lp.up[ue] : lp.lo[ue];
      continue;
    }
    const auto ul = static_cast<std::size_t>(leave);
    const auto out = static_cast<std::size_t>(lp.basis[ul]);
    const bool toLower = dir * w(leave) > 0.0;
    lp.at[out] = toLower ? At::Lower : At::Upper;
    lp.x[out] = toLower ? lp.lo[out] : lp.up[out];
    lp.basis[ul] = enter;
    lp.at[ue] = At::Basic;
    // Basis inverse update (product form): pivot on w(leave).
    const double piv = w(leave);
    lp.Binv.row(leave) /= piv;
    for (int i = 0; i < m; ++i)
      if (i != leave) lp.Binv.row(i) -= w(i) * lp.Binv.row(leave);
  }
  return false;
}

}  // namespace

bool simplexSepSolver(const SepProblem& P, const ForceOptions& /*o*/, std::array<double, kMaxVars>& xout, int& iterations) {
  Lp lp;
  lp.m = P.m;
  iterations = 0;
  std::array<int, kMaxCols> origin{};  // variable of P for each column (negative column of a split free variable: -1 - j)
  std::array<double, kMaxCols> cost{};
  int n = 0;
  for (int j = 0; j < P.n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const bool freeVar = !std::isfinite(P.l[uj]);
    auto add = [&](double sign, int tag) {
      const auto un = static_cast<std::size_t>(n);
      lp.A.col(n).head(P.m) = sign * P.A.col(j).head(P.m);
      lp.lo[un] = 0.0;
      lp.up[un] = freeVar ? std::numeric_limits<double>::infinity() : P.u[uj] - P.l[uj];
      cost[un] = P.c[uj];
      origin[un] = tag;
      lp.at[un] = At::Lower;
      ++n;
    };
    add(1.0, j);
    if (freeVar) add(-1.0, -1 - j);
  }
  const int nStruct = n;
  // Structural variables start at their lower bound 0; one artificial per row absorbs b.
  for (int r = 0; r < P.m; ++r) {
    const auto un = static_cast<std::size_t>(n);
    const double sign = P.b(r) >= 0.0 ? 1.0 : -1.0;
    lp.A.col(n).setZero();
    lp.A(r, n) = sign;
    lp.lo[un] = 0.0;
    lp.up[un] = std::numeric_limits<double>::infinity();
    lp.x[un] = std::abs(P.b(r));
    lp.at[un] = At::Basic;
    lp.basis[static_cast<std::size_t>(r)] = n;
    lp.Binv(r, r) = sign;
    ++n;
  }
  lp.n = n;
  std::array<double, kMaxCols> phase1{};
  for (int j = nStruct; j < n; ++j) phase1[static_cast<std::size_t>(j)] = 1.0;
  if (!iterate(lp, phase1, iterations)) return false;
  double infeas = 0.0, bmax = 0.0;
  for (int j = nStruct; j < n; ++j) infeas += lp.x[static_cast<std::size_t>(j)];
  for (int r = 0; r < P.m; ++r) bmax = std::max(bmax, std::abs(P.b(r)));
  if (infeas > 1e-9 * (1.0 + bmax)) return false;
  for (int j = nStruct; j < n; ++j) lp.up[static_cast<std::size_t>(j)] = 0.0;  // artificials stay at zero
  if (!iterate(lp, cost, iterations)) return false;
  xout.fill(0.0);
  for (int k = 0; k < nStruct; ++k) {
    const int o = origin[static_cast<std::size_t>(k)];
    const double v = lp.x[static_cast<std::size_t>(k)];
    if (o >= 0) xout[static_cast<std::size_t>(o)] += v + (std::isfinite(P.l[static_cast<std::size_t>(o)]) ? P.l[static_cast<std::size_t>(o)] : 0.0);
    else xout[static_cast<std::size_t>(-1 - o)] -= v;
  }
  return true;
}

}  // namespace lemmm::detail
