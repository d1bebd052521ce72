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

#include "separable.hpp"

namespace lemmm::detail {
namespace {

std::mutex& ipoptMutex() {
  static std::mutex mu;
  return mu;
}

constexpr double kInf = 1e20;  // Ipopt's default nlp_upper_bound_inf

using IpIndex = Ipopt::Index;  // Ipopt's indices are int (detail::Index is Eigen's)
using Ipopt::Number;

// min sum c_i |x_i|^p  s.t.  A x = b, l <= x <= u.  With `epigraph`, an extra variable t (last) and
// objective t, constraints x_i - t u_i <= 0 (min-max activation).
class SeparableNlp final : public Ipopt::TNLP {
 public:
  SeparableNlp(const SepProblem& P, bool epigraph, double hessian_floor)
      : P_(P), n_(static_cast<IpIndex>(P.n)), m_(static_cast<IpIndex>(P.m)), epi_(epigraph), floor_(hessian_floor) {}
  std::array<double, kMaxVars + 1> x{};
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;
  IpIndex iterations = 0;

  bool get_nlp_info(IpIndex& n, IpIndex& m, IpIndex& nnz_jac, IpIndex& nnz_h, IndexStyleEnum& style) override {
    n = n_ + (epi_ ? 1 : 0);
    m = m_ + (epi_ ? n_ : 0);
    nnz_jac = m_ * n_ + (epi_ ? 2 * n_ : 0);
    nnz_h = epi_ ? 0 : n_;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(IpIndex n, Number* xl, Number* xu, IpIndex m, Number* gl, Number* gu) override {
    for (IpIndex j = 0; j < n_; ++j) {
      xl[j] = std::isfinite(P_.l[j]) ? P_.l[j] : -kInf;
      xu[j] = std::isfinite(P_.u[j]) ? P_.u[j] : kInf;
    }
    if (epi_) {
      xl[n - 1] = 0.0;
      xu[n - 1] = 1.0;
    }
    for (IpIndex r = 0; r < m_; ++r) gl[r] = gu[r] = P_.b(r);
    for (IpIndex r = m_; r < m; ++r) {
      gl[r] = -kInf;
      gu[r] = 0.0;
    }
    return true;
  }
  bool get_starting_point(IpIndex n, bool init_x, Number* x0, bool, Number*, Number*, IpIndex, bool, Number*) override {
    if (!init_x) return false;
    // The thesis' initial guess (routine IndForcPred): half the dynamic force.
    for (IpIndex j = 0; j < n_; ++j) x0[j] = std::isfinite(P_.u[j]) && std::isfinite(P_.l[j]) ? 0.5 * (P_.l[j] + P_.u[j]) : 0.0;
    if (epi_) x0[n - 1] = 0.75;
    return true;
  }
  bool eval_f(IpIndex n, const Number* xv, bool, Number& f) override {
    if (epi_) {
      f = xv[n - 1];
      return true;
    }
    f = 0.0;
    for (IpIndex j = 0; j < n_; ++j) f += P_.cost(j, xv[j]);
    return true;
  }
  bool eval_grad_f(IpIndex n, const Number* xv, bool, Number* g) override {
    for (IpIndex j = 0; j < n; ++j) g[j] = 0.0;
    if (epi_) {
      g[n - 1] = 1.0;
      return true;
    }
    for (IpIndex j = 0; j < n_; ++j) {
      const double a = std::abs(xv[j]), s = xv[j] < 0.0 ? -1.0 : 1.0;
      g[j] = P_.p * P_.c[j] * (P_.p == 2.0 ? a : std::pow(a, P_.p - 1.0)) * s;
    }
    return true;
  }
  bool eval_g(IpIndex n, const Number* xv, bool, IpIndex, Number* g) override {
    for (IpIndex r = 0; r < m_; ++r) {
      double v = 0.0;
      for (IpIndex j = 0; j < n_; ++j) v += P_.A(r, j) * xv[j];
      g[r] = v;
    }
    if (epi_)
      for (IpIndex j = 0; j < n_; ++j) g[m_ + j] = xv[j] - xv[n - 1] * P_.u[j];
    return true;
  }
  bool eval_jac_g(IpIndex n, const Number*, bool, IpIndex, IpIndex, IpIndex* iRow, IpIndex* jCol, Number* values) override {
    IpIndex k = 0;
    if (!values) {
      for (IpIndex r = 0; r < m_; ++r)
        for (IpIndex j = 0; j < n_; ++j) {
          iRow[k] = r;
          jCol[k] = j;
          ++k;
        }
      if (epi_)
        for (IpIndex j = 0; j < n_; ++j) {
          iRow[k] = m_ + j;
          jCol[k] = j;
          ++k;
          iRow[k] = m_ + j;
          jCol[k] = n - 1;
          ++k;
        }
      return true;
    }
    for (IpIndex r = 0; r < m_; ++r)
      for (IpIndex j = 0; j < n_; ++j) values[k++] = P_.A(r, j);
    if (epi_)
      for (IpIndex j = 0; j < n_; ++j) {
        values[k++] = 1.0;
        values[k++] = -P_.u[j];
      }
    return true;
  }
  bool eval_h(IpIndex, const Number* xv, bool, Number obj_factor, IpIndex, const Number*, bool, IpIndex, IpIndex* iRow, IpIndex* jCol,
              Number* values) override {
    if (epi_) return true;
    if (!values) {
      for (IpIndex j = 0; j < n_; ++j) {
        iRow[j] = j;
        jCol[j] = j;
      }
      return true;
    }
    for (IpIndex j = 0; j < n_; ++j) {
      const double a = std::max(std::abs(xv[j]), floor_);
      const double p = P_.p;
      values[j] = obj_factor * p * (p - 1.0) * P_.c[j] * (p == 2.0 ? 1.0 : std::pow(a, p - 2.0));
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn st, IpIndex n, const Number* xv, const Number*, const Number*, IpIndex, const Number*, const Number*,
                         Number, const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities*) override {
    status = st;
    for (IpIndex j = 0; j < n; ++j) x[j] = xv[j];
    if (ip_data) iterations = ip_data->iter_count();
  }

 private:
  const SepProblem& P_;
  const IpIndex n_, m_;  // variables and equality rows of P_
  bool epi_;
  double floor_;
};

bool runIpopt(const SepProblem& P, bool epigraph, const SolverSettings::Ipopt& settings, std::array<double, kMaxVars + 1>& x, int& iterations) {
  Ipopt::SmartPtr<SeparableNlp> nlp = new SeparableNlp(P, epigraph, settings.hessian_floor);
  std::lock_guard<std::mutex> lock(ipoptMutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& opt = *app->Options();
  // LEMMM_IPOPT_PRINT_LEVEL=5 shows Ipopt's iterations (debugging aid).
  const char* pl = std::getenv("LEMMM_IPOPT_PRINT_LEVEL");
  opt.SetIntegerValue("print_level", pl ? std::atoi(pl) : 0);
  opt.SetStringValue("sb", "yes");
  opt.SetNumericValue("tol", settings.tol);
  opt.SetNumericValue("constr_viol_tol", settings.constr_viol_tol);
  opt.SetNumericValue("acceptable_tol", settings.acceptable_tol);
  opt.SetNumericValue("bound_relax_factor", 0.0);  // the bounds are physical: 0 <= F <= F^dyn exactly
  opt.SetStringValue("honor_original_bounds", "yes");
  opt.SetStringValue("mu_strategy", "adaptive");
  opt.SetNumericValue("obj_scaling_factor", settings.obj_scaling_factor);
  opt.SetStringValue("jac_c_constant", "yes");
  opt.SetStringValue("jac_d_constant", "yes");
  opt.SetStringValue("hessian_constant", (!epigraph && P.p == 2.0) ? "yes" : "no");
  opt.SetIntegerValue("max_iter", settings.max_iter);
  opt.SetStringValue("linear_solver", "mumps");
  if (app->Initialize() != Ipopt::Solve_Succeeded) return false;
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  x = nlp->x;
  iterations = static_cast<int>(nlp->iterations);
  // "Search direction becoming too small": the iterate no longer changes at machine precision, which for
  // these convex problems happens at the optimum just above tol (callers check torques and agreement).
  return st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level || st == Ipopt::Search_Direction_Becomes_Too_Small;
}

}  // namespace

bool ipoptSepSolver(const SepProblem& P, const SolverSettings& settings, VarArray& x, int& iterations) {
  VarArray s{};
  const SepProblem Q = scaleToActivations(P, s);  // Ipopt's tolerances then act on activations of order one
  std::array<double, kMaxVars + 1> y{};
  const bool ok = runIpopt(Q, false, settings.ipopt, y, iterations);
  for (Index j = 0; j < P.n; ++j) x[j] = std::clamp(y[j] * s[j], P.l[j], P.u[j]);  // rounding of y * s must not leave the box
  return ok;
}

void solveMinMaxWithIpopt(const ForceProblem& fp, const ForceOptions& o, ForceSolution& s) {
  // Infeasible frames take the same route as the default solver (nearest torque, then its face).
  ForceOptions o2 = o;
  o2.reserves.enabled = false;
  o2.criterion = Criterion{CriterionType::Activation, 2.0};
  const BvlsResult bv = boundedLeastSquares(fp, fp.upper_N, o.settings.bvls);
  if (fp.rows > 0 && bv.distance > feasibilityTolerance(fp, o.settings)) {
    solveFrameWith(fp, o2, ipoptSepSolver, s);
    s.objective = s.max_activation;
    return;
  }
  SepProblem P;
  std::array<int, kMaxVars> var{};
  makeSeparable(fp, o2, fp.upper_N, 2.0, P, var);
  VarArray scale{};
  const SepProblem Q = scaleToActivations(P, scale);  // activations: the epigraph reads y_i <= t
  std::array<double, kMaxVars + 1> x{};
  int it = 0;
  const bool ok = runIpopt(Q, true, o.settings.ipopt, x, it);
  s.force_N.fill(0.0);
  for (Index j = 0; j < P.n; ++j) s.force_N[var[j]] = std::clamp(x[j] * scale[j], P.l[j], P.u[j]);
  s.iterations = it;
  s.status = ok ? FrameStatus::Optimal : FrameStatus::SolverFailure;
  s.max_activation = 0.0;
  for (int i = 0; i < fp.muscles; ++i)
    if (fp.upper_N[i] > 0.0) s.max_activation = std::max(s.max_activation, s.force_N[i] / fp.upper_N[i]);
  for (int r = 0; r < fp.rows; ++r) {
    double a = 0.0;
    for (int i = 0; i < fp.muscles; ++i) a += fp.A(r, i) * s.force_N[i];
    s.residual_Nm[r] = a - fp.torque_Nm[r];
  }
  s.objective = s.max_activation;
}

}  // namespace lemmm::detail
