#pragma once
// Tiny force problems with known optima, for the per-solver tests (tests/unit/optimization/): 2-5
// variables, 1-2 rows, solved by hand in the comments of each test.
#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

#include "optimization/separable.hpp"  // core/src: the solvers' internal header

namespace lemmm::test {

// min sum_j c_j |x_j|^p  s.t.  A x = b,  l <= x <= u; rows of A given as lists.
inline detail::SepProblem sepProblem(double p, std::initializer_list<std::initializer_list<double>> rows, std::initializer_list<double> b,
                                     std::initializer_list<double> c, std::initializer_list<double> l, std::initializer_list<double> u) {
  detail::SepProblem P;
  P.p = p;
  P.m = static_cast<Eigen::Index>(rows.size());
  P.n = static_cast<Eigen::Index>(c.size());
  Eigen::Index r = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (double a : row) P.A(r, j++) = a;
    ++r;
  }
  r = 0;
  for (double v : b) P.b(r++) = v;
  std::size_t j = 0;
  for (double v : c) P.c[j++] = v;
  j = 0;
  for (double v : l) P.l[j++] = v;
  j = 0;
  for (double v : u) P.u[j++] = v;
  return P;
}

// A frame's problem: muscles with moment-arm columns A (rows = constrained coordinates), F^dyn `upper`,
// the criterion's scale d_i = F^dyn (activation criterion) and torques T.
inline ForceProblem forceProblem(std::initializer_list<std::initializer_list<double>> rows, std::initializer_list<double> torques,
                                 std::initializer_list<double> upper) {
  ForceProblem fp;
  fp.rows = static_cast<int>(rows.size());
  fp.muscles = static_cast<int>(upper.size());
  int r = 0;
  for (const auto& row : rows) {
    fp.coord[r] = r;
    int i = 0;
    for (double a : row) fp.A(r, i++) = a;
    ++r;
  }
  r = 0;
  for (double t : torques) fp.torque_Nm[r++] = t;
  int i = 0;
  for (double u : upper) {
    fp.upper_N[i] = u;
    fp.scale_N[i] = u;
    ++i;
  }
  return fp;
}

inline void expectNear(const detail::VarArray& x, std::initializer_list<double> expected, double tol) {
  std::size_t j = 0;
  for (double e : expected) {
    EXPECT_NEAR(x[j], e, tol) << "variable " << j;
    ++j;
  }
}

}  // namespace lemmm::test
