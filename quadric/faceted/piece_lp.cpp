// The piece LP on CGAL's exact QP solver: every row scaled to integers, CGAL::Gmpz as exact type.
#include "quadric/faceted/piece_lp.h"

#include "core/exact_lp.h"

#include <stdexcept>

namespace regrasp {
namespace {

using namespace exact_lp;

Integer abs_sum(const Vec3q& g) { return Rational(abs(g.x) + abs(g.y) + abs(g.z)).get_num(); }

}  // namespace

PieceSolution solve_piece(const std::vector<const FacetedVolume*>& volumes) {
  // Variables x, y, z free, t <= 1; rows  D g·x - D |g|_1 t >= D b  with D = den(b) (g is integer).
  Program lp(CGAL::LARGER, false, ET(0), false, ET(0));
  lp.set_u(3, true, ET(1));
  lp.set_c(3, ET(-1));  // minimise -t
  int row = 0;
  for (const FacetedVolume* v : volumes)
    for (const HalfSpace& h : v->halfspaces) {
      const Integer d = h.offset.get_den();
      lp.set_a(0, row, et(d * h.normal.x.get_num()));
      lp.set_a(1, row, et(d * h.normal.y.get_num()));
      lp.set_a(2, row, et(d * h.normal.z.get_num()));
      lp.set_a(3, row, et(-d * abs_sum(h.normal)));
      lp.set_b(row, et(h.offset.get_num()));
      ++row;
    }
  const Solution s = solve(lp);
  if (!s.is_optimal()) throw std::logic_error("solve_piece: the LP is always feasible and bounded");

  PieceSolution out;
  auto value = s.variable_values_begin();
  out.point.x = rational(*value++);
  out.point.y = rational(*value++);
  out.point.z = rational(*value++);
  out.t = rational(*value);
  out.status = sgn(out.t) > 0 ? PieceStatus::interior : sgn(out.t) == 0 ? PieceStatus::touching : PieceStatus::empty;
  // CGAL's multipliers of >= rows are <= 0 (c + lambda^T A = 0 on free variables): y = -lambda, and y of
  // the scaled row D g times D is y of the row g.
  auto lambda = s.optimality_certificate_begin();
  for (const FacetedVolume* v : volumes) {
    std::vector<Rational> ys;
    for (const HalfSpace& h : v->halfspaces) {
      Rational y = -rational(*lambda++) * Rational(h.offset.get_den());
      y.canonicalize();
      ys.push_back(y);
    }
    out.multipliers.push_back(std::move(ys));
  }
  return out;
}

}  // namespace regrasp
