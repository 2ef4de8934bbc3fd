// Deterministic random objects for the bundled set, tests and benchmarks: convex hulls of integer
// points in a thin spherical shell, and exact random rigid motions, the same on every platform.
#pragma once

#include "core/convex_hull.h"
#include "core/rigid_motion.h"

#include <cstdint>
#include <random>
#include <vector>

namespace regrasp {

// A uniform integer in [lo, hi] by rejection (std::uniform_int_distribution is not portable:
// each standard library maps the engine's output differently).
inline std::int64_t uniform_integer(std::mt19937_64& engine, std::int64_t lo, std::int64_t hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;  // accept [0, limit): a multiple of span
  std::uint64_t draw;
  do draw = engine(); while (draw >= limit);
  return lo + static_cast<std::int64_t>(draw % span);
}

// `count` integer points with (radius - 1)² < |p|² <= radius², uniform among such lattice points.
// The shell is thin, so nearly every point is a hull vertex and the hull of n points has about 2n - 4 faces.
inline std::vector<Vec3q> random_shell_points(std::mt19937_64& engine, int count, std::int64_t radius) {
  std::vector<Vec3q> points;
  while (static_cast<int>(points.size()) < count) {
    const std::int64_t x = uniform_integer(engine, -radius, radius), y = uniform_integer(engine, -radius, radius),
                       z = uniform_integer(engine, -radius, radius);
    const std::int64_t r2 = x * x + y * y + z * z;
    if (r2 <= radius * radius && r2 > (radius - 1) * (radius - 1)) points.push_back(Vec3q{x, y, z});
  }
  return points;
}

// The convex hull of `points` random shell points of radius `radius` (at least 4 points).
inline Polyhedron random_convex_polyhedron(unsigned seed, int points, std::int64_t radius = 1000) {
  std::mt19937_64 engine(seed);
  return convex_hull_polyhedron(random_shell_points(engine, points, radius));
}

// A rotation from a random non-zero integer quaternion with entries in [-size, size].
inline Matrix3q random_rotation(std::mt19937_64& engine, std::int64_t size = 9) {
  for (;;) {
    const Integer a(uniform_integer(engine, -size, size)), b(uniform_integer(engine, -size, size)),
        c(uniform_integer(engine, -size, size)), d(uniform_integer(engine, -size, size));
    if (a != 0 || b != 0 || c != 0 || d != 0) return quaternion_rotation(a, b, c, d);
  }
}

// A random rational in [-size, size] with denominator in [1, denominator].
inline Rational random_rational(std::mt19937_64& engine, std::int64_t size, std::int64_t denominator) {
  const std::int64_t q = uniform_integer(engine, 1, denominator);
  Rational r(Integer(uniform_integer(engine, -size * q, size * q)), Integer(q));
  r.canonicalize();
  return r;
}

// A random rotation followed by a random rational translation (components in [-100, 100], denominators <= 7).
inline RigidMotion random_rigid_motion(std::mt19937_64& engine) {
  RigidMotion motion;
  motion.rotation = random_rotation(engine);
  motion.translation = {random_rational(engine, 100, 7), random_rational(engine, 100, 7),
                        random_rational(engine, 100, 7)};
  return motion;
}

}  // namespace regrasp
