#include "core/exact_lp.h"

#include <CGAL/QP_functions.h>

namespace regrasp::exact_lp {

Rational rational(const CGAL::Quotient<ET>& q) {
  Rational r(Integer(q.numerator().mpz()), Integer(q.denominator().mpz()));
  r.canonicalize();
  return r;
}

Solution solve(const Program& lp) { return CGAL::solve_linear_program(lp, ET()); }

}  // namespace regrasp::exact_lp
