// make_polyhedron on valid objects: exact primitive internal normals known by hand, and merging of
// coplanar facets (triangulated cubes merge back to the cube; a non-convex union does not merge).
#include "core/errors.h"
#include "core/face_crossing.h"
#include "core/face_geometry.h"
#include "core/make_polyhedron.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace regrasp {
namespace {

using Facets = std::vector<std::vector<std::size_t>>;

Vec3q q(Rational x, Rational y, Rational z) { return {x, y, z}; }

// Unit cube, vertex i at (i&1, (i>>1)&1, (i>>2)&1); faces CCW seen from outside.
std::vector<Vec3q> cube_vertices() {
  std::vector<Vec3q> v;
  for (int i = 0; i < 8; ++i) v.push_back(q(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  return v;
}
const Facets cube_quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
const std::vector<Vec3q> cube_internal_normals = {q(0, 0, 1), q(0, 0, -1), q(0, 1, 0),
                                                  q(0, -1, 0), q(1, 0, 0), q(-1, 0, 0)};

// Whether b is a cyclic rotation of a (same polygon, same orientation), for vertex ids or points.
template <class T>
bool same_cycle(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t shift = 0; shift < a.size(); ++shift) {
    bool all = true;
    for (std::size_t k = 0; k < a.size() && all; ++k) all = a[k] == b[(k + shift) % b.size()];
    if (all) return true;
  }
  return false;
}

// The polygon of a face as points, to compare faces across vertex renumbering.
std::vector<Vec3q> points_of(const Polyhedron& p, std::size_t f) {
  std::vector<Vec3q> pts;
  for (std::size_t v : p.faces[f].vertices) pts.push_back(p.vertices[v]);
  return pts;
}

std::vector<Vec3q> cube_face_points(std::size_t f) {
  std::vector<Vec3q> pts;
  for (std::size_t v : cube_quads[f]) pts.push_back(cube_vertices()[v]);
  return pts;
}

TEST(MakePolyhedron, CubeNormalsPointInward) {
  Polyhedron p = make_polyhedron(cube_vertices(), cube_quads, "cube");
  ASSERT_EQ(p.faces.size(), 6u);
  EXPECT_EQ(p.vertices, cube_vertices());
  for (std::size_t f = 0; f < 6; ++f) {
    SCOPED_TRACE(f);
    EXPECT_EQ(p.faces[f].vertices, cube_quads[f]);
    EXPECT_EQ(p.faces[f].normal, cube_internal_normals[f]);
    EXPECT_EQ(p.faces[f].source_facets, std::vector<std::size_t>{f});
  }
}

TEST(MakePolyhedron, TetrahedronNormalsArePrimitiveIntegers) {
  // Corner tetrahedron with legs 2/7, 3/7, 6/7: the slanted face lies on 3x + 2y + z = 6/7.
  std::vector<Vec3q> v = {q(0, 0, 0), q(Rational(2, 7), 0, 0), q(0, Rational(3, 7), 0), q(0, 0, Rational(6, 7))};
  Facets f = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  Polyhedron p = make_polyhedron(v, f, "tetra");
  ASSERT_EQ(p.faces.size(), 4u);
  EXPECT_EQ(p.faces[0].normal, q(0, 0, 1));
  EXPECT_EQ(p.faces[1].normal, q(0, 1, 0));
  EXPECT_EQ(p.faces[2].normal, q(1, 0, 0));
  EXPECT_EQ(p.faces[3].normal, q(-3, -2, -1));
  for (const Face& face : p.faces)
    for (const Rational* c : {&face.normal.x, &face.normal.y, &face.normal.z}) EXPECT_EQ(c->get_den(), 1);
}

TEST(MakePolyhedron, NormalsFollowAnExactRotation) {
  // The 3-4-5 rotation about z maps the cube's normals to integer multiples of R n.
  auto rotate = [](const Vec3q& a) { return q(Rational(3, 5) * a.x - Rational(4, 5) * a.y, Rational(4, 5) * a.x + Rational(3, 5) * a.y, a.z); };
  std::vector<Vec3q> v;
  for (const Vec3q& c : cube_vertices()) v.push_back(rotate(c) + q(Rational(1, 3), -2, Rational(5, 11)));
  Polyhedron p = make_polyhedron(v, cube_quads, "rotated cube");
  for (std::size_t f = 0; f < 6; ++f) {
    SCOPED_TRACE(f);
    Vec3q expected = rotate(cube_internal_normals[f]);
    expected = Rational(cube_internal_normals[f].z == 0 ? 5 : 1) * expected;  // primitive: (3,4,0), (0,0,1), ...
    EXPECT_EQ(p.faces[f].normal, expected);
  }
}

Facets triangulate(const Facets& quads) {
  Facets triangles;
  for (const auto& f : quads) {
    triangles.push_back({f[0], f[1], f[2]});
    triangles.push_back({f[0], f[2], f[3]});
  }
  return triangles;
}

TEST(MakePolyhedron, TriangulatedCubeMergesIntoSixQuads) {
  const Facets triangles = triangulate(cube_quads);
  Polyhedron unmerged = make_polyhedron(cube_vertices(), triangles, "cube12");
  ASSERT_EQ(unmerged.faces.size(), 12u);
  for (std::size_t f = 0; f < 12; ++f) EXPECT_EQ(unmerged.faces[f].normal, cube_internal_normals[f / 2]);

  Polyhedron merged = make_polyhedron(cube_vertices(), triangles, "cube12", {.merge_coplanar = true});
  ASSERT_EQ(merged.faces.size(), 6u);
  EXPECT_EQ(merged.vertices, cube_vertices());
  for (std::size_t f = 0; f < 6; ++f) {
    SCOPED_TRACE(f);
    EXPECT_TRUE(same_cycle(merged.faces[f].vertices, cube_quads[f]));
    EXPECT_EQ(merged.faces[f].normal, cube_internal_normals[f]);
    EXPECT_EQ(merged.faces[f].source_facets, (std::vector<std::size_t>{2 * f, 2 * f + 1}));
  }
}

TEST(MakePolyhedron, MergeRemovesFaceCentresAndEdgeMidpoints) {
  // Each cube face is cut into four triangles around its centre (vertices 8..13); the edge 0-1
  // is split at its midpoint m = 14, which the bottom and front faces both use.
  std::vector<Vec3q> v = cube_vertices();
  Facets triangles;
  for (std::size_t f = 0; f < 6; ++f) {
    const auto& quad = cube_quads[f];
    Vec3q centre = Rational(1, 4) * (v[quad[0]] + v[quad[1]] + v[quad[2]] + v[quad[3]]);
    v.push_back(centre);
  }
  const std::size_t m = v.size();
  v.push_back(q(Rational(1, 2), 0, 0));
  for (std::size_t f = 0; f < 6; ++f) {
    const auto& quad = cube_quads[f];
    for (std::size_t k = 0; k < 4; ++k) {
      std::size_t a = quad[k], b = quad[(k + 1) % 4];
      if (std::min(a, b) == 0 && std::max(a, b) == 1) {
        triangles.push_back({a, m, 8 + f});
        triangles.push_back({m, b, 8 + f});
      } else {
        triangles.push_back({a, b, 8 + f});
      }
    }
  }
  ASSERT_EQ(triangles.size(), 26u);
  Polyhedron p = make_polyhedron(v, triangles, "cube26", {.merge_coplanar = true});
  ASSERT_EQ(p.faces.size(), 6u);
  EXPECT_EQ(p.vertices, cube_vertices());  // centres and the midpoint are no vertex of any face
  std::size_t first = 0;
  for (std::size_t f = 0; f < 6; ++f) {
    SCOPED_TRACE(f);
    EXPECT_TRUE(same_cycle(points_of(p, f), cube_face_points(f)));
    EXPECT_EQ(p.faces[f].normal, cube_internal_normals[f]);
    const std::size_t count = (f == 0 || f == 2) ? 5 : 4;  // bottom and front have the split edge
    std::vector<std::size_t> expected(count);
    for (std::size_t k = 0; k < count; ++k) expected[k] = first + k;
    EXPECT_EQ(p.faces[f].source_facets, expected);
    first += count;
  }
}

// L-shaped prism of height 1: the L (0,0)-(2,0)-(2,1)-(1,1)-(1,2)-(0,2) cut into three unit squares
// top and bottom, and eight wall rectangles. Non-convex object, every face convex.
struct LPrism {
  std::vector<Vec3q> vertices;
  Facets facets;
};
LPrism l_prism() {
  const int outline[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}};
  LPrism l;
  for (int z = 0; z < 2; ++z)
    for (const auto& xy : outline) l.vertices.push_back(q(xy[0], xy[1], z));
  // Vertex 4 (1,1) is the inner corner, shared by all three squares; the squares are
  // [0,1]^2 = {0,1,4,7}, [1,2]x[0,1] = {1,2,3,4}, [0,1]x[1,2] = {7,4,5,6} (CCW seen from +z).
  const Facets top = {{0, 1, 4, 7}, {1, 2, 3, 4}, {7, 4, 5, 6}};
  for (const auto& s : top) {
    l.facets.push_back({s[0] + 8, s[1] + 8, s[2] + 8, s[3] + 8});  // top, seen from +z
    l.facets.push_back({s[3], s[2], s[1], s[0]});                   // bottom, reversed
  }
  for (std::size_t k = 0; k < 8; ++k) {
    const std::size_t a = k, b = (k + 1) % 8;
    l.facets.push_back({a, b, b + 8, a + 8});  // walls: the outline runs CCW seen from +z
  }
  return l;
}

TEST(MakePolyhedron, NonConvexLPrismIsAccepted) {
  LPrism l = l_prism();
  Polyhedron p = make_polyhedron(l.vertices, l.facets, "L");
  ASSERT_EQ(p.faces.size(), 14u);
  for (std::size_t f = 0; f < 6; ++f) EXPECT_EQ(p.faces[f].normal, f % 2 == 0 ? q(0, 0, -1) : q(0, 0, 1));
  // Wall k runs along outline edge k, its internal normal is the edge direction turned left.
  const Vec3q wall_normals[8] = {q(0, 1, 0),  q(0, 1, 0),  q(-1, 0, 0), q(0, -1, 0),
                                 q(-1, 0, 0), q(0, -1, 0), q(1, 0, 0),  q(1, 0, 0)};
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(p.faces[6 + k].normal, wall_normals[k]);
}

TEST(MakePolyhedron, MergeKeepsFacetsWhoseUnionIsNotStrictlyConvex) {
  // The three squares of the L are coplanar but their union is not convex; the two rectangles of
  // the wall y = 0 have a convex union, but their common vertical edge ends at vertices where the
  // unmerged bottom and top squares meet too, so it cannot be dropped and the walls stay apart.
  LPrism l = l_prism();
  Polyhedron p = make_polyhedron(l.vertices, l.facets, "L", {.merge_coplanar = true});
  ASSERT_EQ(p.faces.size(), 14u);
  for (std::size_t f = 0; f < 14; ++f) EXPECT_EQ(p.faces[f].source_facets, std::vector<std::size_t>{f});
}

// A square frame [0,3]^2 x [0,1] with the hole [1,2]^2: genus 1, top and bottom made of four
// convex trapezoids each. Outer corners O_k = k, inner corners I_k = 4 + k at z = 0, +8 at z = 1.
LPrism square_frame() {
  const int outer[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}}, inner[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  LPrism frame;
  for (int z = 0; z < 2; ++z) {
    for (const auto& xy : outer) frame.vertices.push_back(q(xy[0], xy[1], z));
    for (const auto& xy : inner) frame.vertices.push_back(q(xy[0], xy[1], z));
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t o = k, o1 = (k + 1) % 4, i = 4 + k, i1 = 4 + (k + 1) % 4;
    frame.facets.push_back({o + 8, o1 + 8, i1 + 8, i + 8});  // top, CCW seen from +z
    frame.facets.push_back({i, i1, o1, o});                  // bottom
    frame.facets.push_back({o, o1, o1 + 8, o + 8});          // outer wall
    frame.facets.push_back({i1, i, i + 8, i1 + 8});          // wall of the hole, facing into it
  }
  return frame;
}

TEST(MakePolyhedron, GenusOneFrameIsAcceptedAndItsAnnulusNotMerged) {
  const LPrism frame = square_frame();
  const Vec3q outer_wall[4] = {q(0, 1, 0), q(-1, 0, 0), q(0, -1, 0), q(1, 0, 0)};
  const Vec3q hole_wall[4] = {q(0, -1, 0), q(1, 0, 0), q(0, 1, 0), q(-1, 0, 0)};  // into the material
  for (bool merge : {false, true}) {
    SCOPED_TRACE(merge);
    // The four top trapezoids are coplanar and edge-connected, but their union has a hole.
    Polyhedron p = make_polyhedron(frame.vertices, frame.facets, "frame", {.merge_coplanar = merge});
    ASSERT_EQ(p.faces.size(), 16u);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(p.faces[4 * k].normal, q(0, 0, -1));
      EXPECT_EQ(p.faces[4 * k + 1].normal, q(0, 0, 1));
      EXPECT_EQ(p.faces[4 * k + 2].normal, outer_wall[k]);
      EXPECT_EQ(p.faces[4 * k + 3].normal, hole_wall[k]);
    }
  }
}

TEST(MakePolyhedron, UnusedVerticesAreDropped) {
  std::vector<Vec3q> v = cube_vertices();
  v.insert(v.begin(), q(9, 9, 9));
  Facets quads = cube_quads;
  for (auto& f : quads)
    for (auto& i : f) ++i;
  Polyhedron p = make_polyhedron(v, quads, "cube+1");
  EXPECT_EQ(p.vertices, cube_vertices());
  for (std::size_t f = 0; f < 6; ++f) EXPECT_EQ(p.faces[f].vertices, cube_quads[f]);
}

TEST(MakePolyhedron, ErrorsNameSourceAndFace) {
  Facets reflex = cube_quads;
  std::swap(reflex[3][1], reflex[3][2]);  // a bow-tie: zero signed area
  try {
    make_polyhedron(cube_vertices(), reflex, "bad.off");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.off: face 3: zero signed area (the polygon overlaps itself)");
  }
}

// Two triangles given by points: whether faces_cross finds them meeting improperly.
// Points equal in both triangles get one vertex id (so they count as shared).
bool triangles_cross(const std::vector<Vec3q>& a, const std::vector<Vec3q>& b) {
  std::vector<Vec3q> vertices;
  auto id = [&](const Vec3q& p) {
    auto it = std::find(vertices.begin(), vertices.end(), p);
    if (it != vertices.end()) return static_cast<std::size_t>(it - vertices.begin());
    vertices.push_back(p);
    return vertices.size() - 1;
  };
  auto face = [&](const std::vector<Vec3q>& t) {
    Face f;
    for (const Vec3q& p : t) f.vertices.push_back(id(p));
    f.normal = primitive_integer_vector(-newell_normal(t));
    return f;
  };
  const Face fa = face(a), fb = face(b);
  return faces_cross(vertices, fa, fb);
}

TEST(FacesCross, KnownPairs) {
  const std::vector<Vec3q> a = {q(0, 0, 0), q(2, 0, 0), q(0, 2, 0)};
  const Rational h(1, 2);
  EXPECT_TRUE(triangles_cross(a, {q(h, h, -1), q(h, h, 1), q(3, 3, 0)}));   // pierces the interior
  EXPECT_FALSE(triangles_cross(a, {q(5, 5, -1), q(5, 5, 1), q(6, 6, 0)}));  // plane cut misses a
  EXPECT_FALSE(triangles_cross(a, {q(h, h, 1), q(1, 1, 2), q(0, 1, 2)}));   // above a's plane
  EXPECT_TRUE(triangles_cross(a, {q(h, h, 0), q(1, 1, 1), q(0, 1, 1)}));    // a vertex touches a
  EXPECT_TRUE(triangles_cross(a, {q(1, 1, -1), q(1, 1, 1), q(3, 3, 0)}));   // through a's edge point (1,1,0)
  // Sharing vertex (0,0,0): meeting only there is proper, running on into a is not.
  EXPECT_FALSE(triangles_cross(a, {q(0, 0, 0), q(0, 0, 1), q(-1, -1, 1)}));
  EXPECT_FALSE(triangles_cross(a, {q(0, 0, 0), q(-1, -1, 1), q(-1, -1, -1)}));
  EXPECT_TRUE(triangles_cross(a, {q(0, 0, 0), q(1, 1, 1), q(1, 1, -1)}));
  // Sharing the edge (0,0,0)-(2,0,0), any dihedral angle: proper.
  EXPECT_FALSE(triangles_cross(a, {q(2, 0, 0), q(0, 0, 0), q(1, -1, 1)}));
  EXPECT_FALSE(triangles_cross(a, {q(2, 0, 0), q(0, 0, 0), q(1, 1, 1)}));
  // Coplanar: adjacent along an edge, sharing a vertex only, overlapping, apart.
  EXPECT_FALSE(triangles_cross(a, {q(2, 0, 0), q(2, 2, 0), q(0, 2, 0)}));
  EXPECT_FALSE(triangles_cross(a, {q(2, 0, 0), q(3, 0, 0), q(3, 1, 0)}));
  EXPECT_TRUE(triangles_cross(a, {q(1, 0, 0), q(3, 0, 0), q(1, 1, 0)}));
  EXPECT_FALSE(triangles_cross(a, {q(3, 0, 0), q(4, 0, 0), q(3, 1, 0)}));
  EXPECT_TRUE(triangles_cross(a, {q(1, 1, 0), q(3, 1, 0), q(3, 3, 0)}));  // touches a's edge, no shared id
}

TEST(MakePolyhedron, SelfIntersectingSurfaceIsRefused) {
  // The triangulated cube with corner (1,1,1) pushed through the bottom to (1/2, 1/2, -1): every
  // local check passes, but the three fans at that corner pass through the bottom face.
  std::vector<Vec3q> v = cube_vertices();
  v[7] = q(Rational(1, 2), Rational(1, 2), -1);
  try {
    make_polyhedron(v, triangulate(cube_quads), "pushed");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(the surface meets itself)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regrasp
