// Normal sets for the spanning and combo tests: analytic cases with a known boundary mu, and random sets
// including the degenerate kinds (repeats, multiples, antipodes, z = 0, poles, axes).
#pragma once

#include "core/vec3.h"

#include <array>
#include <random>
#include <vector>

namespace regrasp::testing {

inline std::array<Vec3q, 4> regular_tetrahedron() { return {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}}; }

// Unit rational vectors: three on the circle z = 7/25 (radius 24/25), at azimuths 0 and
// +-acos(-3/5), and the south pole. The facet of the three lies on z = 7/25, the other three
// facets are farther (0.318 and 0.410), so sigma = 7/25 and the boundary is mu = tan(asin 7/25) = 7/24.
inline std::array<Vec3q, 4> boundary_at_seven_twentyfourths() {
  const Rational r(24, 25), z(7, 25);
  return {{{r, 0, z}, {Rational(-3, 5) * r, Rational(4, 5) * r, z},
           {Rational(-3, 5) * r, Rational(-4, 5) * r, z}, {0, 0, -1}}};
}

// Three integer normals (x, y, 1) with x^2 + y^2 = 9 (so |N| = sqrt(10) z, irrational lengths) and
// the south pole: that facet lies on z = 1/sqrt(10), the others at 0.337 and 0.344, so the boundary
// is mu = tan(asin(1/sqrt 10)) = 1/3 although sigma itself is irrational.
inline std::array<Vec3q, 4> boundary_at_one_third() { return {{{195, 0, 65}, {-99, 168, 65}, {-99, -168, 65}, {0, 0, -1}}}; }

inline Vec3q random_nonzero_vector(std::mt19937& rng, long range) {
  std::uniform_int_distribution<long> coordinate(-range, range);
  Vec3q v;
  while (v == Vec3q{}) v = {Rational(coordinate(rng)), Rational(coordinate(rng)), Rational(coordinate(rng))};
  return v;
}

// Normals with coordinates in [-range, range]; a small range makes repeats, z = 0, axis and polar
// normals frequent, and every kind is mixed in on purpose besides.
inline std::vector<Vec3q> random_normals(std::mt19937& rng, std::size_t n, long range) {
  std::vector<Vec3q> normals;
  std::uniform_int_distribution<int> kind(0, 9);
  while (normals.size() < n) {
    Vec3q v = random_nonzero_vector(rng, range);
    switch (kind(rng)) {
      case 0: if (!normals.empty()) v = normals[rng() % normals.size()]; break;            // repeat
      case 1: if (!normals.empty()) v = Rational(1 + rng() % 3) * normals[rng() % normals.size()]; break;
      case 2: v.z = 0; if (v == Vec3q{}) v.x = 1; break;                                  // equator
      case 3: v = {0, 0, Rational(rng() % 2 ? 1 : -1)}; break;                            // pole
      case 4: if (!normals.empty()) v = -normals[rng() % normals.size()]; break;          // antipode
      default: break;
    }
    normals.push_back(v);
  }
  return normals;
}

}  // namespace regrasp::testing
