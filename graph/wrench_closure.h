// Force closure of a set of contact wrenches, decided exactly: the origin is strictly inside the convex hull
// of the wrenches iff they span R^6 and some convex combination with every weight positive is zero (one LP
// on CGAL's exact solver: maximise t subject to sum l_j w_j = 0, sum l_j = 1, l_j >= t, l >= 0).
#pragma once

#include "core/rational.h"

#include <array>
#include <vector>

namespace regrasp {

using Wrench = std::array<Rational, 6>;

struct WrenchClosure {
  bool closure = false;  // rank == 6 and t > 0
  bool in_hull = false;  // some convex combination is zero (the LP is feasible)
  std::size_t rank = 0;
  Rational t;            // the LP optimum (the smallest weight of the best combination; <= 1/n), when in_hull
};

// Inputs: at least one wrench. Scaling a wrench by a positive factor changes neither answer.
WrenchClosure wrench_closure(const std::vector<Wrench>& wrenches);

}  // namespace regrasp
