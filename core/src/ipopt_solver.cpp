// The reference solver: Ipopt with exact first and second derivatives, behind a private problem class
// (as Simbody's OptimizerSystem hides it). Ipopt's MUMPS linear solver keeps global state and is not
// thread-safe (coin-or/Ipopt issue 733), so every solve holds one process-wide mutex.
#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>

#include "optimization_internal.hpp"

namespace lemmm::detail {
namespace {

std::mutex& ipoptMutex() {
  static std::mutex mu;
  return mu;
}

constexpr double kInf = 1e20;  // Ipopt's default nlp_upper_bound_inf

using Ipopt::Index;
using Ipopt::Number;

// min sum c_i |x_i|^p  s.t.  A x = b, l <= x <= u.  With `epigraph`, an extra variable t (last) and
// objective t, constraints x_i - t u_i <= 0 (min-max activation).
class SeparableNlp final : public Ipopt::TNLP {
 public:
  SeparableNlp(const SepProblem& P, bool epigraph) : P_(P), epi_(epigraph) {}
  std::array<double, kMaxVars + 1> x{};
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;
  Index iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = P_.n + (epi_ ? 1 : 0);
    m = P_.m + (epi_ ? P_.n : 0);
    nnz_jac = P_.m * P_.n + (epi_ ? 2 * P_.n : 0);
    nnz_h = epi_ ? 0 : P_.n;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index j = 0; j < P_.n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      xl[j] = std::isfinite(P_.l[uj]) ? P_.l[uj] : -kInf;
      xu[j] = std::isfinite(P_.u[uj]) ? P_.u[uj] : kInf;
    }
    if (epi_) { xl[n - 1] = 0.0; xu[n - 1] = 1.0; }
    for (Index r = 0; r < P_.m; ++r) gl[r] = gu[r] = P_.b(r);
    for (Index r = P_.m; r < m; ++r) { gl[r] = -kInf; gu[r] = 0.0; }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    if (!init_x) return false;
    // The thesis' initial guess (routine IndForcPred): half the dynamic force.
    for (Index j = 0; j < P_.n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      x0[j] = std::isfinite(P_.u[uj]) && std::isfinite(P_.l[uj]) ? 0.5 * (P_.l[uj] + P_.u[uj]) : 0.0;
    }
    if (epi_) x0[n - 1] = 0.75;
    return true;
  }
  bool eval_f(Index n, const Number* xv, bool, Number& f) override {
    if (epi_) { f = xv[n - 1]; return true; }
    f = 0.0;
    for (Index j = 0; j < P_.n; ++j) f += P_.cost(j, xv[j]);
    return true;
  }
  bool eval_grad_f(Index n, const Number* xv, bool, Number* g) override {
    for (Index j = 0; j < n; ++j) g[j] = 0.0;
    if (epi_) { g[n - 1] = 1.0; return true; }
    for (Index j = 0; j < P_.n; ++j) {
      const double a = std::abs(xv[j]), s = xv[j] < 0.0 ? -1.0 : 1.0;
      g[j] = P_.p * P_.c[static_cast<std::size_t>(j)] * (P_.p == 2.0 ? a : std::pow(a, P_.p - 1.0)) * s;
    }
    return true;
  }
  bool eval_g(Index n, const Number* xv, bool, Index m, Number* g) override {
    for (Index r = 0; r < P_.m; ++r) {
      double v = 0.0;
      for (Index j = 0; j < P_.n; ++j) v += P_.A(r, j) * xv[j];
      g[r] = v;
    }
    if (epi_)
      for (Index j = 0; j < P_.n; ++j) g[P_.m + j] = xv[j] - xv[n - 1] * P_.u[static_cast<std::size_t>(j)];
    (void)m;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    Index k = 0;
    if (!values) {
      for (Index r = 0; r < P_.m; ++r)
        for (Index j = 0; j < P_.n; ++j) { iRow[k] = r; jCol[k] = j; ++k; }
      if (epi_)
        for (Index j = 0; j < P_.n; ++j) {
          iRow[k] = P_.m + j; jCol[k] = j; ++k;
          iRow[k] = P_.m + j; jCol[k] = n - 1; ++k;
        }
      return true;
    }
    for (Index r = 0; r < P_.m; ++r)
      for (Index j = 0; j < P_.n; ++j) values[k++] = P_.A(r, j);
    if (epi_)
      for (Index j = 0; j < P_.n; ++j) { values[k++] = 1.0; values[k++] = -P_.u[static_cast<std::size_t>(j)]; }
    return true;
  }
  bool eval_h(Index, const Number* xv, bool, Number obj_factor, Index, const Number*, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    if (epi_) return true;
    if (!values) {
      for (Index j = 0; j < P_.n; ++j) { iRow[j] = j; jCol[j] = j; }
      return true;
    }
    for (Index j = 0; j < P_.n; ++j) {
      const double a = std::max(std::abs(xv[j]), 1e-12);
      const double p = P_.p;
      values[j] = obj_factor * p * (p - 1.0) * P_.c[static_cast<std::size_t>(j)] * (p == 2.0 ? 1.0 : std::pow(a, p - 2.0));
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn st, Index n, const Number* xv, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status = st;
    for (Index j = 0; j < n; ++j) x[static_cast<std::size_t>(j)] = xv[j];
    if (ip_data) iterations = ip_data->iter_count();
  }

 private:
  const SepProblem& P_;
  bool epi_;
};

bool runIpopt(const SepProblem& P, bool epigraph, std::array<double, kMaxVars + 1>& x, int& iterations) {
  Ipopt::SmartPtr<SeparableNlp> nlp = new SeparableNlp(P, epigraph);
  std::lock_guard<std::mutex> lock(ipoptMutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& opt = *app->Options();
  // LEMMM_IPOPT_PRINT_LEVEL=5 shows Ipopt's iterations (debugging aid).
  const char* pl = std::getenv("LEMMM_IPOPT_PRINT_LEVEL");
  opt.SetIntegerValue("print_level", pl ? std::atoi(pl) : 0);
  opt.SetStringValue("sb", "yes");
  opt.SetNumericValue("tol", 1e-12);
  opt.SetNumericValue("constr_viol_tol", 1e-12);
  opt.SetNumericValue("acceptable_tol", 1e-10);
  opt.SetNumericValue("bound_relax_factor", 0.0);  // the bounds are physical: 0 <= F <= F^dyn exactly
  opt.SetStringValue("honor_original_bounds", "yes");
  opt.SetStringValue("mu_strategy", "adaptive");
  // Activations of small muscles are ~1e-5: a larger objective scale keeps the barrier term mu/x from
  // biasing them (the agreement target is 1e-6 N).
  opt.SetNumericValue("obj_scaling_factor", 1e4);
  opt.SetStringValue("jac_c_constant", "yes");
  opt.SetStringValue("jac_d_constant", "yes");
  opt.SetStringValue("hessian_constant", (!epigraph && P.p == 2.0) ? "yes" : "no");
  opt.SetIntegerValue("max_iter", 3000);
  opt.SetStringValue("linear_solver", "mumps");
  if (app->Initialize() != Ipopt::Solve_Succeeded) return false;
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  x = nlp->x;
  iterations = static_cast<int>(nlp->iterations);
  // "Search direction becoming too small": the iterate no longer changes at machine precision, which for
  // these convex problems happens at the optimum just above tol (callers check torques and agreement).
  return st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level ||
         st == Ipopt::Search_Direction_Becomes_Too_Small;
}

}  // namespace

bool ipoptSepSolver(const SepProblem& P, const ForceOptions&, std::array<double, kMaxVars>& x, int& iterations) {
  std::array<double, kMaxVars> s{};
  const SepProblem Q = scaleToActivations(P, s);  // Ipopt's tolerances then act on activations of order one
  std::array<double, kMaxVars + 1> y{};
  const bool ok = runIpopt(Q, false, y, iterations);
  for (int j = 0; j < P.n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    x[uj] = std::clamp(y[uj] * s[uj], P.l[uj], P.u[uj]);  // rounding of y * s must not leave the box
  }
  return ok;
}

void solveMinMaxWithIpopt(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s) {
  // Infeasible frames take the same route as the default solver (nearest torque, then its face).
  ForceOptions o2 = o;
  o2.reserves.enabled = false;
  o2.criterion = Criterion{CriterionType::Activation, 2.0};
  const BvlsResult bv = boundedLeastSquares(fp, fp.upper_N);
  double tmax = 0.0;
  for (int r = 0; r < fp.rows; ++r) tmax = std::max(tmax, std::abs(fp.torque_Nm[static_cast<std::size_t>(r)]));
  if (fp.rows > 0 && bv.distance > 1e-9 * (1.0 + tmax)) {
    solveFrameWith(fp, o2, ipoptSepSolver, s);
    s.objective = s.max_activation;
    return;
  }
  SepProblem P;
  std::array<int, kMaxVars> var{};
  makeSep(fp, o2, fp.upper_N, 2.0, P, var);
  std::array<double, kMaxVars> scale{};
  const SepProblem Q = scaleToActivations(P, scale);  // activations: the epigraph reads y_i <= t
  std::array<double, kMaxVars + 1> x{};
  int it = 0;
  const bool ok = runIpopt(Q, true, x, it);
  s.force_N.fill(0.0);
  for (int j = 0; j < P.n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    s.force_N[static_cast<std::size_t>(var[uj])] = std::clamp(x[uj] * scale[uj], P.l[uj], P.u[uj]);
  }
  s.iterations = it;
  s.status = ok ? FrameStatus::Optimal : FrameStatus::SolverFailure;
  s.max_activation = 0.0;
  for (int i = 0; i < fp.muscles; ++i)
    if (fp.upper_N[static_cast<std::size_t>(i)] > 0.0)
      s.max_activation = std::max(s.max_activation, s.force_N[static_cast<std::size_t>(i)] / fp.upper_N[static_cast<std::size_t>(i)]);
  for (int r = 0; r < fp.rows; ++r) {
    double a = 0.0;
    for (int i = 0; i < fp.muscles; ++i) a += fp.A(r, i) * s.force_N[static_cast<std::size_t>(i)];
    s.residual_Nm[static_cast<std::size_t>(r)] = a - fp.torque_Nm[static_cast<std::size_t>(r)];
  }
  s.objective = s.max_activation;
}

}  // namespace lemmm::detail
