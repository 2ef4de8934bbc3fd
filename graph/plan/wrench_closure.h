// Force closure of a set of contact wrenches, decided exactly: the origin is strictly inside the convex hull
// of the wrenches iff they span R^6 and some combination with every weight positive is zero (one LP on
// CGAL's exact solver: minimise sum l_j subject to sum l_j w_j = 0, every l_j >= 1).
#pragma once

#include "core/rational.h"

#include <array>
#include <vector>

namespace regrasp {

using Wrench = std::array<Rational, 6>;

struct WrenchClosure {
  bool closure = false;               // rank == 6 and positive_combination
  bool positive_combination = false;  // the LP is feasible
  std::size_t rank = 0;
  Rational t;                         // 1 / (the LP optimum): a margin in (0, 1/n], when feasible
};

// Inputs: at least one wrench. Scaling a wrench by a positive factor changes neither answer.
WrenchClosure wrench_closure(const std::vector<Wrench>& wrenches);

}  // namespace regrasp
