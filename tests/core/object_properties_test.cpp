// Edge counts and exact convexity on hand-built solids whose answers are known.
#include "core/object_properties.h"

#include <gtest/gtest.h>

namespace regrasp {
namespace {

// A unit cube [0,1]^3 built by hand: faces CCW seen from outside, internal normals.
Polyhedron unit_cube() {
  Polyhedron p;
  for (int i = 0; i < 8; ++i) p.vertices.push_back({Rational(i & 1), Rational((i >> 1) & 1), Rational((i >> 2) & 1)});
  auto face = [&](std::vector<std::size_t> v, Vec3q n) { p.faces.push_back({std::move(v), n, {p.faces.size()}}); };
  face({0, 2, 3, 1}, {0, 0, 1});   // z = 0, seen from below
  face({4, 5, 7, 6}, {0, 0, -1});  // z = 1
  face({0, 1, 5, 4}, {0, 1, 0});   // y = 0
  face({2, 6, 7, 3}, {0, -1, 0});  // y = 1
  face({0, 4, 6, 2}, {1, 0, 0});   // x = 0
  face({1, 3, 7, 5}, {-1, 0, 0});  // x = 1
  return p;
}

TEST(ObjectProperties, CubeHasTwelveEdgesAndIsConvex) {
  Polyhedron cube = unit_cube();
  EXPECT_EQ(edge_count(cube), 12u);
  EXPECT_TRUE(is_convex(cube));
}

TEST(ObjectProperties, AVertexBeyondAFacePlaneIsNotConvex) {
  Polyhedron cube = unit_cube();
  // (1,1,1) moved to (3/2,1,1) lies outside the plane x = 1 of the face through vertex 1.
  cube.vertices[7] = {Rational(3, 2), Rational(1), Rational(1)};
  EXPECT_FALSE(is_convex(cube));
}

TEST(ObjectProperties, AVertexOnAFacePlaneIsStillConvex) {
  Polyhedron cube = unit_cube();
  cube.vertices[7] = {Rational(1), Rational(1, 2), Rational(1)};  // on the planes x = 1 and z = 1
  EXPECT_TRUE(is_convex(cube));
}

}  // namespace
}  // namespace regrasp
