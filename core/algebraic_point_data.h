// Exact points and shapes as plain data a checker can re-verify with rational polynomial arithmetic:
// an algebraic point, and the geometry of a focus cell (its vertices and bounding box).
#pragma once
//
// AlgebraicPointData: x_k = numerators[k](α) / denominator(α), α the only root of `polynomial` in the
// open interval (lower, upper). Polynomials are integer coefficient lists, lowest degree first; `polynomial` is square-free, has no
// root at lower or upper and exactly one in between; denominator(α) ≠ 0. `decimals` are for people:
// each coordinate to 30 decimals, within 10^-30 of the true value. Produced by AlgebraicPoint::data().

#include "core/rational.h"

#include <array>
#include <string>
#include <vector>

namespace regrasp {

struct AlgebraicPointData {
  std::vector<Integer> polynomial;
  Rational lower, upper;
  std::array<std::vector<Integer>, 3> numerators;
  std::vector<Integer> denominator;
  std::array<std::string, 3> decimals;
  friend bool operator==(const AlgebraicPointData&, const AlgebraicPointData&) = default;
};

// The exact shape of a focus cell (--geometry): its vertices (isolated points where patches of three
// boundary surfaces of the cell meet, papers/exact-method.md §6.5), and its axis-aligned bounding box as
// 30-decimal bounds rounded outwards (a true enclosure). box_tight[k]: axis k's bounds are the exact
// extremes rounded outwards (within 10^-30); otherwise certified outer bounds from faceted pieces.
struct CellGeometry {
  std::vector<AlgebraicPointData> vertices;
  std::array<std::string, 3> box_min, box_max;
  std::array<bool, 3> box_tight{};
  friend bool operator==(const CellGeometry&, const CellGeometry&) = default;
};

}  // namespace regrasp
