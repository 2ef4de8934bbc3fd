// Combo enumeration: analytic sets, range search against brute force on hundreds of random normal
// sets (degenerate ones included), invariance under exact rotations and rescaling, and the
// monotonicity of the exact angle keys the range search sorts and boxes by.
#include "core/combos.h"

#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/rigid_motion.h"
#include "core/sphere_sort_keys.h"
#include "tests/support/spanning_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace regrasp {
namespace {

using testing::random_normals;

std::vector<Vec3q> octahedron_normals() {
  std::vector<Vec3q> n;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) n.push_back({x, y, z});
  return n;
}

void expect_both_methods(const std::vector<Vec3q>& normals, const Rational& mu,
                         const std::vector<Combo>& expected) {
  EXPECT_EQ(enumerate_combos(normals, mu, ComboMethod::brute_force), expected);
  EXPECT_EQ(enumerate_combos(normals, mu, ComboMethod::range_tree), expected);
}

TEST(Combos, RegularTetrahedron) {
  std::vector<Vec3q> t{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  expect_both_methods(t, Rational(1, 5), {{0, 1, 2, 3}});
  expect_both_methods(t, Rational(35, 99), {{0, 1, 2, 3}});
  expect_both_methods(t, Rational(99, 280), {});
}

// Octahedron normals (+-1, +-1, +-1): a spanning quadruple has no antipodal pair, so it picks one of
// e1 = (1,1,1), e2 = (1,1,-1), e3 = (1,-1,1), e4 = (-1,1,1) with signs s_i; their only relation is
// e1 - e2 - e3 - e4 = 0, so s_i e_i positively span iff s = +-(1,-1,-1,-1): the two regular
// tetrahedra {1,2,4,7} (even number of minus signs) and {0,3,5,6}, sigma = 1/3 for both.
TEST(Combos, OctahedronHasExactlyTheTwoInscribedTetrahedra) {
  auto n = octahedron_normals();  // index = 4 [x > 0] + 2 [y > 0] + [z > 0]
  expect_both_methods(n, Rational(0), {{0, 3, 5, 6}, {1, 2, 4, 7}});
  expect_both_methods(n, Rational(1, 5), {{0, 3, 5, 6}, {1, 2, 4, 7}});
  expect_both_methods(n, Rational(99, 280), {});
}

// The six axis normals never positively span: four of them miss a sign of some coordinate.
TEST(Combos, CubeHasNone) {
  std::vector<Vec3q> cube{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  expect_both_methods(cube, Rational(0), {});
}

TEST(Combos, FewerThanFourNormals) {
  expect_both_methods({}, Rational(1, 5), {});
  expect_both_methods({{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, Rational(1, 5), {});
}

// mu = 0 asks for every positively spanning quadruple: it tests the range search's candidate
// boxes directly, with no theta filter behind them to hide a miss.
TEST(Combos, RangeTreeEqualsBruteForceOnRandomNormalSets) {
  std::mt19937 rng(1);
  const std::array<Rational, 4> mus{Rational(0), Rational(1, 20), Rational(1, 5), Rational(1, 3)};
  std::uniform_int_distribution<std::size_t> size(4, 28);
  std::size_t total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    long range = std::array<long, 4>{1, 2, 5, 1000}[trial % 4];
    auto normals = random_normals(rng, size(rng), range);
    const Rational& mu = mus[(trial / 4) % 4];
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " range " << range << " mu " << mu);
    auto brute = enumerate_combos(normals, mu, ComboMethod::brute_force);
    EXPECT_EQ(enumerate_combos(normals, mu, ComboMethod::range_tree), brute);
    total += brute.size();
  }
  EXPECT_GT(total, 10000u);  // the comparison is not vacuous
}

// Random convex hulls of 6 to 20 shell points (about 8 to 36 faces), and each moved by an exact
// random rigid motion (normals rebuilt from the moved vertices): one combo set for all of them.
TEST(Combos, RangeTreeEqualsBruteForceOnRandomPolyhedra) {
  std::mt19937_64 engine(12);
  std::size_t total = 0;
  for (unsigned seed = 0; seed < 220; ++seed) {
    Polyhedron p = random_convex_polyhedron(seed, 6 + seed % 15, seed % 3 ? 1000 : 6);
    const Rational mu = seed % 2 ? Rational(1, 5) : Rational(1, 12);
    SCOPED_TRACE(::testing::Message() << "seed " << seed << " faces " << p.faces.size());
    auto brute = enumerate_combos(face_normals(p), mu, ComboMethod::brute_force);
    EXPECT_EQ(enumerate_combos(face_normals(p), mu, ComboMethod::range_tree), brute);
    Polyhedron q = moved(p, random_rigid_motion(engine));
    EXPECT_EQ(enumerate_combos(face_normals(q), mu, ComboMethod::range_tree), brute);
    total += brute.size();
  }
  EXPECT_GT(total, 1000u);
}

// Every bundled object up to 160 faces (brute force on random-400 alone would take minutes).
TEST(Combos, RangeTreeEqualsBruteForceOnBundledObjects) {
  int objects = 0;
  for (const auto& entry : std::filesystem::directory_iterator(REGRASP_SOURCE_DIR "/data/objects")) {
    if (entry.path().extension() != ".off") continue;
    Polyhedron p = read_polyhedron(entry.path().string());
    if (p.faces.size() > 160) continue;
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_EQ(enumerate_combos(face_normals(p), Rational(1, 5), ComboMethod::range_tree),
              enumerate_combos(face_normals(p), Rational(1, 5), ComboMethod::brute_force));
    ++objects;
  }
  EXPECT_GE(objects, 10);
}

// Nothing spans once mu >= 1/(2 sqrt 2): 99/280 is just above it.
TEST(Combos, NoneFromOneOverTwoRootTwo) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    auto normals = random_normals(rng, 20, 7);
    SCOPED_TRACE(trial);
    EXPECT_TRUE(enumerate_combos(normals, Rational(99, 280)).empty());
  }
}

// A rotation changes the sorted order, the boxes and the range tree, not the combos; nor does a
// positive rescaling of each normal.
TEST(Combos, InvariantUnderExactRotationsAndScaling) {
  std::mt19937 rng(4);
  std::mt19937_64 engine(4);
  std::uniform_int_distribution<int> scale(1, 50);
  for (int trial = 0; trial < 60; ++trial) {
    auto normals = random_normals(rng, 16, trial % 2 ? 2 : 30);
    Rational mu = trial % 3 ? Rational(1, 5) : Rational(0);
    auto combos = enumerate_combos(normals, mu);
    Matrix3q r = random_rotation(engine);
    std::vector<Vec3q> turned;
    for (const Vec3q& v : normals) {
      Rational s(scale(rng), scale(rng));
      s.canonicalize();
      turned.push_back(s * (r * v));
    }
    SCOPED_TRACE(trial);
    EXPECT_EQ(enumerate_combos(turned, mu), combos);
    EXPECT_EQ(enumerate_combos(turned, mu, ComboMethod::brute_force), combos);
  }
}

// The keys must order directions as beta and alpha do; compared with atan2 only where the double
// angles differ by far more than their rounding error (1e-9 rad against about 1e-15).
TEST(SphereSortKeys, MonotoneInTheAngles) {
  std::mt19937 rng(8);
  auto beta = [](const Vec3q& v) {
    return std::atan2(std::hypot(v.x.get_d(), v.y.get_d()), v.z.get_d());
  };
  auto alpha = [](const Vec3q& v) {
    double a = std::atan2(v.y.get_d(), v.x.get_d());
    return a < 0 ? a + 2 * std::numbers::pi : a;
  };
  for (int trial = 0; trial < 20000; ++trial) {
    auto n = random_normals(rng, 2, trial % 2 ? 3 : 1000);
    SCOPED_TRACE(trial);
    if (std::abs(beta(n[0]) - beta(n[1])) > 1e-9)
      EXPECT_EQ(polar_key(n[0]) < polar_key(n[1]), beta(n[0]) < beta(n[1]));
    bool on_axis = (n[0].x == 0 && n[0].y == 0) || (n[1].x == 0 && n[1].y == 0);
    if (!on_axis && std::abs(alpha(n[0]) - alpha(n[1])) > 1e-9)
      EXPECT_EQ(azimuth_key(n[0]) < azimuth_key(n[1]), alpha(n[0]) < alpha(n[1]));
  }
  EXPECT_EQ(azimuth_key({1, 0, 5}), 0);
  EXPECT_EQ(azimuth_key({0, 1, 0}), 1);
  EXPECT_EQ(azimuth_key({-1, 0, 0}), 2);
  EXPECT_EQ(azimuth_key({0, -1, 0}), 3);
  EXPECT_EQ(polar_key({0, 0, 3}), -1);
  EXPECT_EQ(polar_key({4, 5, 0}), 0);
  EXPECT_EQ(polar_key({0, 0, -3}), 1);
}

}  // namespace
}  // namespace regrasp
