// Test helpers for the spanning and combo tests: exact rotations by Pythagorean quaternions and
// random normal sets, including the degenerate kinds (repeats, z = 0, poles, axes).
#pragma once

#include "core/vec3.h"

#include <array>
#include <random>
#include <vector>

namespace regrasp::testing {

// The rotation of the unit quaternion q / |q| (integer q != 0): rational entries over |q|^2.
inline Vec3q rotate(const std::array<long, 4>& q, const Vec3q& v) {
  const long a = q[0], b = q[1], c = q[2], d = q[3];
  const Rational s = a * a + b * b + c * c + d * d;
  auto row = [&](long rx, long ry, long rz) -> Rational { return (rx * v.x + ry * v.y + rz * v.z) / s; };
  return {row(a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)),
          row(2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)),
          row(2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d)};
}

inline std::array<long, 4> random_quaternion(std::mt19937& rng) {
  std::uniform_int_distribution<long> coordinate(-9, 9);
  std::array<long, 4> q{};
  while (q == std::array<long, 4>{}) q = {coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng)};
  return q;
}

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
