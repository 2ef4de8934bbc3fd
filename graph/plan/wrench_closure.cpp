// The wrench LP on CGAL's exact QP solver, every wrench scaled to a primitive integer vector first.
#include "graph/plan/wrench_closure.h"

#include "core/exact_lp.h"
#include "core/precondition.h"
#include "core/rational_math.h"

#include <stdexcept>

namespace regrasp {
namespace {

using namespace exact_lp;

std::array<Integer, 6> integer_wrench(const Wrench& w) {
  const Integer scale = common_denominator(w);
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
  REGRASP_PRECONDITION(!wrenches.empty(), "at least one wrench");
  // Homogeneous form: some l with every l_j > 0 and sum l_j w_j = 0 exists iff one with every l_j >= 1 does
  // (scale it). Six equality rows and bounds only; minimising sum l_j gives the margin 1 / sum l_j.
  const int n = static_cast<int>(wrenches.size());
  Program lp(CGAL::EQUAL, true, ET(1), false, ET(0));
  for (int j = 0; j < n; ++j) {
    const std::array<Integer, 6> w = integer_wrench(wrenches[j]);
    for (int r = 0; r < 6; ++r) lp.set_a(j, r, et(w[r]));
    lp.set_c(j, ET(1));
  }
  for (int r = 0; r < 6; ++r) lp.set_b(r, ET(0));
  const Solution s = solve(lp);
  WrenchClosure out;
  out.rank = rank(wrenches);
  if (s.is_infeasible()) return out;  // no strictly positive combination is zero
  if (!s.is_optimal()) throw std::logic_error("wrench_closure: the LP is bounded below by n");
  out.positive_combination = true;
  out.t = 1 / rational(s.objective_value());
  out.closure = out.rank == 6;
  return out;
}

}  // namespace regrasp
