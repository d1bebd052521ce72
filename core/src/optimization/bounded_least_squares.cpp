// Bounded-variable least squares (Stark & Parker 1995): min ||A F - T|| over 0 <= F <= u, the nearest
// achievable torque of an infeasible frame and the feasibility test of every frame that the fast dual
// attempt does not settle. The free set's columns stay linearly independent (at most `rows` of them), so
// every subproblem is a small full-rank least-squares solve.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "separable.hpp"

namespace lemmm::detail {

BvlsResult boundedLeastSquares(const ForceProblem& p, const VarArray& upper, const SolverSettings::BoundedLeastSquares& st) {
  BvlsResult out;
  const Index m = p.rows, n = p.muscles;
  using MatRV = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;
  VecR T(m);
  for (Index r = 0; r < m; ++r) T(r) = p.torque_Nm[r];
  enum : char { Lower, Upper, Free };
  std::array<char, kMaxVars> set{};
  VarArray F{};
  set.fill(Lower);
  for (Index i = 0; i < n; ++i)
    if (upper[i] <= 0.0) set[i] = Upper;  // F = 0 = u: fixed
  auto residual = [&]() {
    VecR r = T;
    for (Index i = 0; i < n; ++i) r -= p.A.col(i).head(m) * F[i];
    return r;
  };
  std::array<bool, kMaxVars> blocked{};
  int iter = 0;
  const Index maxIter = st.iterations_per_var * (n + m) + st.iterations_extra;
  while (iter < maxIter) {
    ++iter;
    const VecR r = residual();
    const double scale = std::max(1.0, T.norm());
    const double rn = r.norm();
    if (rn <= st.exact_rel * scale) break;  // T achieved exactly
    // Most violated KKT condition among the bounded variables: the cosine between the residual and the
    // column, signed so that positive means "moving off the bound reduces the residual".
    Index best = -1;
    double bestVal = st.kkt_cosine;
    for (Index i = 0; i < n; ++i) {
      if (set[i] == Free || upper[i] <= 0.0 || blocked[i]) continue;
      const double an = p.A.col(i).head(m).norm();
      if (an == 0.0) continue;
      const double w = p.A.col(i).head(m).dot(r) / (an * rn);
      const double score = set[i] == Lower ? w : -w;
      if (score > bestVal) {
        bestVal = score;
        best = i;
      }
    }
    if (best < 0) break;  // KKT conditions hold
    set[best] = Free;
    // Inner loop: move towards the unconstrained least-squares solution on the free set.
    for (Index inner = 0; inner < n + 2; ++inner) {
      std::array<Index, kMaxRows + 1> idx{};
      Index k = 0;
      for (Index i = 0; i < n && k <= m; ++i)
        if (set[i] == Free) idx[k++] = i;
      if (k > m) {  // numerically dependent columns: drop the newcomer and stop trying it
        set[best] = F[best] >= upper[best] ? Upper : Lower;
        blocked[best] = true;
        break;
      }
      if (k == 0) break;  // every variable went back to a bound: nothing left to move (and no empty QR)
      VecR rhs = T;
      for (Index i = 0; i < n; ++i)
        if (set[i] != Free) rhs -= p.A.col(i).head(m) * F[i];
      MatRV Af(m, k);
      for (Index j = 0; j < k; ++j) Af.col(j) = p.A.col(idx[j]).head(m);
      const VecR z = Af.colPivHouseholderQr().solve(rhs);
      // Largest step towards z that keeps the free variables within their bounds.
      double alpha = 1.0;
      Index hit = -1;
      for (Index j = 0; j < k; ++j) {
        const Index i = idx[j];
        const double zj = z(j), fj = F[i];
        double a = 1.0;
        if (zj < 0.0)
          a = fj / (fj - zj);
        else if (zj > upper[i])
          a = (upper[i] - fj) / (zj - fj);
        if (a < alpha) {
          alpha = a;
          hit = j;
        }
      }
      for (Index j = 0; j < k; ++j) F[idx[j]] += alpha * (z(j) - F[idx[j]]);
      if (hit < 0) break;  // all free variables inside: done with this outer step
      // Variables that reached a bound leave the free set.
      for (Index j = 0; j < k; ++j) {
        const Index i = idx[j];
        const double tolb = st.bound_rel * std::max(1.0, upper[i]);
        if (j == hit || F[i] <= tolb || F[i] >= upper[i] - tolb) {
          if (F[i] <= 0.5 * upper[i]) {
            F[i] = 0.0;
            set[i] = Lower;
          } else {
            F[i] = upper[i];
            set[i] = Upper;
          }
        }
      }
      if (idx[hit] == best && set[best] != Free) blocked[best] = true;  // the newcomer bounced straight back: rounding
    }
    // A variable that moved successfully unblocks the others.
    if (set[best] == Free) blocked.fill(false);
  }
  out.iterations = iter;
  out.F = F;
  const VecR r = residual();
  for (Index row = 0; row < m; ++row) out.achieved[row] = T(row) - r(row);
  out.distance = r.norm();
  return out;
}

}  // namespace lemmm::detail
