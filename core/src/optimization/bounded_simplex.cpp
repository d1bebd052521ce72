// p = 1 (a linear criterion): a dense bounded-variable primal simplex method with Bland's rule (which
// cannot cycle). The problem has at most six equality rows, so the basis inverse is kept explicitly.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "separable.hpp"

namespace lemmm::detail {
namespace {

constexpr int kMaxCols = 2 * kMaxVars + kMaxRows;
enum class At : std::uint8_t { Lower, Upper, Basic };

struct Lp {
  Index m = 0, n = 0;  // rows; columns (structural, then one artificial per row)
  Eigen::Matrix<double, kMaxRows, kMaxCols> A = Eigen::Matrix<double, kMaxRows, kMaxCols>::Zero();
  std::array<double, kMaxCols> lo{}, up{}, x{};
  std::array<At, kMaxCols> at{};
  std::array<Index, kMaxRows> basis{};
  Eigen::Matrix<double, kMaxRows, kMaxRows> Binv = Eigen::Matrix<double, kMaxRows, kMaxRows>::Zero();
};

bool iterate(Lp& lp, const std::array<double, kMaxCols>& c, const SolverSettings::Simplex& st, int& iterations) {
  const Index m = lp.m;
  double cmax = 0.0;
  for (Index j = 0; j < lp.n; ++j) cmax = std::max(cmax, std::abs(c[j]));
  double amax = 0.0;
  for (Index j = 0; j < lp.n; ++j) amax = std::max(amax, lp.A.col(j).head(m).cwiseAbs().maxCoeff());
  const double epsCost = st.cost_rel * std::max(cmax, kTiny) * std::max(1.0, amax);
  const double epsPivot = st.pivot;
  for (int guard = 0; guard < st.max_pivots; ++guard) {
    ++iterations;
    Eigen::Matrix<double, kMaxRows, 1> cb = Eigen::Matrix<double, kMaxRows, 1>::Zero();
    for (Index i = 0; i < m; ++i) cb(i) = c[lp.basis[i]];
    const Eigen::Matrix<double, kMaxRows, 1> y = lp.Binv.transpose() * cb;  // simplex multipliers
    Index enter = -1;
    double dir = 0.0;
    for (Index j = 0; j < lp.n; ++j) {  // Bland: the lowest eligible index
      if (lp.at[j] == At::Basic || lp.up[j] <= lp.lo[j]) continue;
      double yd = 0.0;  // y . a_j (a plain loop: GCC 12 misreads Eigen's vectorised head(m).dot as out of bounds)
      for (Index i = 0; i < m; ++i) yd += y(i) * lp.A(i, j);
      const double d = c[j] - yd;
      if (lp.at[j] == At::Lower && d < -epsCost) {
        enter = j;
        dir = 1.0;
        break;
      }
      if (lp.at[j] == At::Upper && d > epsCost) {
        enter = j;
        dir = -1.0;
        break;
      }
    }
    if (enter < 0) return true;  // optimal
    const Eigen::Matrix<double, kMaxRows, 1> w = lp.Binv * lp.A.col(enter);
    double theta = lp.up[enter] - lp.lo[enter];  // bound flip
    Index leave = -1;
    for (Index i = 0; i < m; ++i) {
      const Index bi = lp.basis[i];
      const double rate = dir * w(i);  // basic variable changes by -rate * theta
      double t = std::numeric_limits<double>::infinity();
      if (rate > epsPivot)
        t = (lp.x[bi] - lp.lo[bi]) / rate;
      else if (rate < -epsPivot && std::isfinite(lp.up[bi]))
        t = (lp.up[bi] - lp.x[bi]) / -rate;
      t = std::max(t, 0.0);
      if (t < theta || (t == theta && leave >= 0 && lp.basis[i] < lp.basis[leave])) {
        theta = t;
        leave = i;
      }
    }
    if (!std::isfinite(theta)) return false;  // unbounded (cannot happen with positive costs)
    lp.x[enter] += dir * theta;
    for (Index i = 0; i < m; ++i) lp.x[lp.basis[i]] -= dir * theta * w(i);
    if (leave < 0) {
      lp.at[enter] = dir > 0 ? At::Upper : At::Lower;
      lp.x[enter] = dir > 0 ? lp.up[enter] : lp.lo[enter];
      continue;
    }
    const Index out = lp.basis[leave];
    const bool toLower = dir * w(leave) > 0.0;
    lp.at[out] = toLower ? At::Lower : At::Upper;
    lp.x[out] = toLower ? lp.lo[out] : lp.up[out];
    lp.basis[leave] = enter;
    lp.at[enter] = At::Basic;
    // Basis inverse update (product form): pivot on w(leave).
    const double piv = w(leave);
    lp.Binv.row(leave) /= piv;
    for (Index i = 0; i < m; ++i)
      if (i != leave) lp.Binv.row(i) -= w(i) * lp.Binv.row(leave);
  }
  return false;
}

}  // namespace

bool simplexSepSolver(const SepProblem& P, const SolverSettings& settings, VarArray& xout, int& iterations) {
  const SolverSettings::Simplex& st = settings.simplex;
  Lp lp;
  lp.m = P.m;
  iterations = 0;
  std::array<Index, kMaxCols> origin{};  // variable of P for each column (negative column of a split free variable: -1 - j)
  std::array<double, kMaxCols> cost{};
  Index n = 0;
  for (Index j = 0; j < P.n; ++j) {
    const bool freeVar = !std::isfinite(P.l[j]);
    auto add = [&](double sign, Index tag) {
      lp.A.col(n).head(P.m) = sign * P.A.col(j).head(P.m);
      lp.lo[n] = 0.0;
      lp.up[n] = freeVar ? std::numeric_limits<double>::infinity() : P.u[j] - P.l[j];
      cost[n] = P.c[j];
      origin[n] = tag;
      lp.at[n] = At::Lower;
      ++n;
    };
    add(1.0, j);
    if (freeVar) add(-1.0, -1 - j);
  }
  const Index nStruct = n;
  // Structural variables start at their lower bound 0; one artificial per row absorbs b.
  for (Index r = 0; r < P.m; ++r) {
    const double sign = P.b(r) >= 0.0 ? 1.0 : -1.0;
    lp.A.col(n).setZero();
    lp.A(r, n) = sign;
    lp.lo[n] = 0.0;
    lp.up[n] = std::numeric_limits<double>::infinity();
    lp.x[n] = std::abs(P.b(r));
    lp.at[n] = At::Basic;
    lp.basis[r] = n;
    lp.Binv(r, r) = sign;
    ++n;
  }
  lp.n = n;
  std::array<double, kMaxCols> phase1{};
  for (Index j = nStruct; j < n; ++j) phase1[j] = 1.0;
  if (!iterate(lp, phase1, st, iterations)) return false;
  double infeas = 0.0, bmax = 0.0;
  for (Index j = nStruct; j < n; ++j) infeas += lp.x[j];
  for (Index r = 0; r < P.m; ++r) bmax = std::max(bmax, std::abs(P.b(r)));
  if (infeas > st.phase_one_rel * (1.0 + bmax)) return false;
  for (Index j = nStruct; j < n; ++j) lp.up[j] = 0.0;  // artificials stay at zero
  if (!iterate(lp, cost, st, iterations)) return false;
  xout.fill(0.0);
  for (Index k = 0; k < nStruct; ++k) {
    const Index o = origin[k];
    const double v = lp.x[k];
    if (o >= 0)
      xout[o] += v + (std::isfinite(P.l[o]) ? P.l[o] : 0.0);
    else
      xout[-1 - o] -= v;
  }
  return true;
}

}  // namespace lemmm::detail
