// Random normal sets for the spanning and combo tests, including the degenerate kinds
// (repeats, multiples, antipodes, z = 0, poles, axes).
#pragma once

#include "core/vec3.h"

#include <random>
#include <vector>

namespace regrasp::testing {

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
