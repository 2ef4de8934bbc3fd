// CGAL's exact LP solver as regrasp uses it: integer input (CGAL::Gmpz) and exact rational output. The one
// home of the solver's setup, for the piece LP (quadric/faceted/piece_lp) and the wrench LP (graph/plan).
#pragma once
//
// The one header that includes CGAL: include it from a .cpp only, so CGAL stays out of every other header.

#include "core/rational.h"

#include <CGAL/Gmpz.h>
#include <CGAL/QP_models.h>
#include <CGAL/QP_solution.h>

namespace regrasp::exact_lp {

using ET = CGAL::Gmpz;
using Program = CGAL::Quadratic_program<ET>;
using Solution = CGAL::Quadratic_program_solution<ET>;

inline ET et(const Integer& z) { return ET(z.get_mpz_t()); }

// A value of the solution as a canonical rational (the solver's quotients are not reduced, shared/STACK.md).
Rational rational(const CGAL::Quotient<ET>& q);

// CGAL::solve_linear_program with exact arithmetic throughout.
Solution solve(const Program& lp);

}  // namespace regrasp::exact_lp
