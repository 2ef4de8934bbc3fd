// A double-precision proposer for the piece LP of papers/faceted.md §3: maximise t subject to
// a_h·x - t >= b_h for every row and t <= 1, by the dual simplex method on 4x4 bases.
#pragma once
//
// It only proposes: the optimum, its basis and multipliers are re-verified exactly by the callers
// (papers/exact-method.md, "The fast path"). Rows should be scaled to |a_h|_1 = 1 and coordinates to
// O(1), which makes its fixed tolerances meaningful. Deterministic: fixed start and pivot rules.

#include <array>
#include <span>

namespace regrasp {

// a·x - t >= b.
struct LpRow {
  std::array<double, 3> a;
  double b;
};

struct DoubleLpSolution {
  bool solved = false;           // false: iteration cap or a singular basis (the caller falls back)
  bool early = false;            // stopped at t < stop_below: t bounds t* from above, x is not feasible
  double t = 0;                  // the optimum t*
  std::array<double, 3> x{};     // an optimal x
  std::array<int, 4> basis{};    // the rows of the optimal basis; -1 is the row t <= 1
  std::array<double, 4> y{};     // their multipliers: y >= 0 (up to rounding), sum y_k (a_k, 1) = (0, 1)
};

// Inputs: at least three rows whose a span R^3 (else solved = false). The dual simplex method keeps a
// dual feasible basis whose vertex's t bounds t* from above, so once that t is below `stop_below` the
// basis already proves t* < stop_below: it stops there (solved, `early`), since an emptiness
// certificate needs no more.
DoubleLpSolution solve_piece_lp(std::span<const LpRow> rows, double stop_below = -1e300);

}  // namespace regrasp
