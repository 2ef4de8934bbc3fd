// The wrench LP on CGAL's exact QP solver, every wrench scaled to a primitive integer vector first.
#include "graph/wrench_closure.h"

#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <stdexcept>

namespace regrasp {
namespace {

using ET = CGAL::Gmpz;
using Program = CGAL::Quadratic_program<ET>;

ET et(const Integer& z) { return ET(z.get_mpz_t()); }

std::array<Integer, 6> integer_wrench(const Wrench& w) {
  Integer scale = 1;
  for (const Rational& c : w) mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), c.get_den().get_mpz_t());
  std::array<Integer, 6> out;
  for (std::size_t r = 0; r < 6; ++r) out[r] = Rational(w[r] * scale).get_num();
  return out;
}

std::size_t rank(std::vector<Wrench> rows) {
  std::size_t r = 0;
  for (std::size_t col = 0; col < 6 && r < rows.size(); ++col) {
    std::size_t pivot = r;
    while (pivot < rows.size() && rows[pivot][col] == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[pivot], rows[r]);
    for (std::size_t k = r + 1; k < rows.size(); ++k) {
      if (rows[k][col] == 0) continue;
      const Rational f = rows[k][col] / rows[r][col];
      for (std::size_t c = col; c < 6; ++c) rows[k][c] -= f * rows[r][c];
    }
    ++r;
  }
  return r;
}

}  // namespace

WrenchClosure wrench_closure(const std::vector<Wrench>& wrenches) {
  if (wrenches.empty()) throw std::invalid_argument("wrench_closure: no wrenches");
  const int n = static_cast<int>(wrenches.size());
  const int t = n;  // variables l_0..l_{n-1}, t
  Program lp(CGAL::EQUAL, true, ET(0), false, ET(0));
  lp.set_l(t, false);
  lp.set_u(t, true, ET(1));
  lp.set_c(t, ET(-1));
  for (int j = 0; j < n; ++j) {
    const std::array<Integer, 6> w = integer_wrench(wrenches[j]);
    for (int r = 0; r < 6; ++r) lp.set_a(j, r, et(w[r]));
    lp.set_a(j, 6, ET(1));
    lp.set_a(j, 7 + j, ET(1));
    lp.set_a(t, 7 + j, ET(-1));
    lp.set_r(7 + j, CGAL::LARGER);
  }
  lp.set_b(6, ET(1));
  const CGAL::Quadratic_program_solution<ET> s = CGAL::solve_linear_program(lp, ET());
  WrenchClosure out;
  out.rank = rank(wrenches);
  if (s.is_infeasible()) return out;  // the origin is not even in the hull
  if (!s.is_optimal()) throw std::logic_error("wrench_closure: the LP is bounded (t <= 1)");
  out.in_hull = true;
  const CGAL::Quotient<ET> value = *(s.variable_values_begin() + t);
  out.t = Rational(Integer(value.numerator().mpz()), Integer(value.denominator().mpz()));
  out.t.canonicalize();  // the solver's quotients are not reduced (shared/STACK.md)
  out.closure = out.rank == 6 && sgn(out.t) > 0;
  return out;
}

}  // namespace regrasp
