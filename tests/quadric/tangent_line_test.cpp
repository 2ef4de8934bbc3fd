// Surfaces tangent along a whole line (quadric/tangent_line.h) and the pieces such a tangency decides,
// against answers known by hand: the line, the tangent plane and the residual plane of three configurations,
// and constructed objects whose piece is touching along a segment, interior or empty when one face is moved
// by one unit in 10^6 — on the algebraic path alone and behind the fast path, each certificate re-checked
// by the independent checker (the exact graph of such an object through the CLI: tests/cli/graph_command_strip_cone_test.cpp).
#include "core/convex_hull.h"
#include "core/union_volume.h"
#include "graph/check/graph_check.h"
#include "graph/exact_builder.h"
#include "quadric/algebraic_points.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/tangent_line.h"
#include "tests/support/strip_cone.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace regrasp {
namespace {

Vec3q vq(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

bool parallel(const Vec3q& a, const Vec3q& b) { return cross(a, b) == Vec3q{} && a != Vec3q{} && b != Vec3q{}; }

// SPEC §3's vertex cone |N|²|x − v|² − (1 + mu²)((x − v)·N)² as a Quadric.
Quadric cone(const Vec3q& v, const Vec3q& N, const Rational& mu) {
  Mat3q A{};
  const Rational n[3] = {N.x, N.y, N.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A[i][j] = (i == j ? dot(N, N) : Rational(0)) - (1 + mu * mu) * n[i] * n[j];
  return centred(A, v);
}

// Faces z = 0 and z = 4 with internal normals ±z, mu = 3/4: the cones at p = 0 and q = (3, 0, 4) are
// translated copies, q − p on both (|horizontal| = 3 = mu · 4): tangent along the line pq, and since
// Q_p − Q_q is affine, {Q_p = Q_q = 0} is that line alone (the rest of the curve lies at infinity).
TEST(TangentLine, TranslatedConesAlongTheirCommonGenerator) {
  const Rational mu(3, 4);
  const Vec3q p = vq(0, 0, 0), q = vq(3, 0, 4);
  const auto t = tangent_line(cone(p, vq(0, 0, 1), mu), cone(q, vq(0, 0, -1), mu), {p, q});
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->point == p || t->point == q);
  EXPECT_TRUE(parallel(t->direction, vq(3, 0, 4)));
  EXPECT_TRUE(parallel(t->tangent_plane.b, vq(4, 0, -3)));  // contains the line and the y axis
  EXPECT_EQ(t->tangent_plane(p), 0);
  EXPECT_FALSE(t->residual_plane);
}

// Normals (1, 0, 5) at a = 0 and (1, 0, −5) at b = (0, 0, 10), mu = 1/5: each cone contains the z axis
// (at angle theta from its axis) and the reflection in z = 5 maps one cone onto the other, so they are
// tangent along the z axis (tangent plane x = 0) and the rest of their intersection is the conic in z = 5.
TEST(TangentLine, MirroredConesHaveTheMirrorPlaneAsResidualPlane) {
  const Rational mu(1, 5);
  const Vec3q a = vq(0, 0, 0), b = vq(0, 0, 10);
  const auto t = tangent_line(cone(a, vq(1, 0, 5), mu), cone(b, vq(1, 0, -5), mu), {a, b});
  ASSERT_TRUE(t);
  EXPECT_TRUE(parallel(t->direction, vq(0, 0, 1)));
  EXPECT_TRUE(parallel(t->tangent_plane.b, vq(1, 0, 0)));
  ASSERT_TRUE(t->residual_plane);
  EXPECT_TRUE(parallel(t->residual_plane->b, vq(0, 0, 1)));
  EXPECT_EQ((*t->residual_plane)(vq(7, -3, 5)), 0);
}

// The strip pair of the edge on the y axis of the face z = 0 (planes x = ±z/5 at mu = 1/5) and the cone with
// apex b = (1, 0, 5) on the plane x = z/5 and normal (−1, 2, −2): that plane is tangent to the cone (the
// restriction to the directions (1, s, 5) is a multiple of (11 s + 52)²), along (11, −52, 55); the residual plane is
// the pair's other plane x = −z/5.
TEST(TangentLine, AStripPlaneTangentToAnotherFacesCone) {
  const Rational mu(1, 5);
  const Vec3q v = vq(0, -5, 0), e = vq(0, 10, 0), N = vq(0, 0, 1), m = cross(N, e);
  const Quadric strip = product(affine(m, v), affine(m, v)) + Rational(-1) * (mu * mu * dot(e, e)) *
                                                                   product(affine(N, v), affine(N, v));
  const Vec3q b = vq(1, 0, 5);
  const Quadric cone_b = cone(b, vq(-1, 2, -2), mu);
  // Why the decider needs the line: the critical system of the pair contains it for every direction.
  for (const Vec3q& c : {vq(1000003, 1009, 17), vq(-13, 1000033, 101)})
    EXPECT_THROW(critical_points(c, strip, cone_b), PositiveDimensional);
  const auto t = tangent_line(strip, cone_b, {v, v + e, b});
  ASSERT_TRUE(t);
  EXPECT_EQ(t->point, b);
  EXPECT_TRUE(parallel(t->direction, vq(11, -52, 55)));
  EXPECT_TRUE(parallel(t->tangent_plane.b, vq(5, 0, -1)));
  ASSERT_TRUE(t->residual_plane);
  EXPECT_TRUE(parallel(t->residual_plane->b, vq(5, 0, 1)));
  EXPECT_EQ((*t->residual_plane)(vq(0, 3, 0)), 0);
}

// A common line is not enough: the cone at q = (3, 0, 4) with axis (12, 15, 16) also contains the line
// through 0 and q (cos = 4/5 at mu = 3/4), but its tangent plane there is another one; nor are two
// cones in general position tangent.
TEST(TangentLine, NoneForACommonTransversalLineOrGeneralCones) {
  const Rational mu(3, 4);
  const Vec3q p = vq(0, 0, 0), q = vq(3, 0, 4);
  EXPECT_FALSE(tangent_line(cone(p, vq(0, 0, 1), mu), cone(q, vq(12, 15, 16), mu), {p, q}));
  EXPECT_FALSE(tangent_line(cone(p, vq(0, 0, 1), mu), cone(vq(1, 2, 3), vq(1, 1, 1), mu), {p, vq(1, 2, 3)}));
}

// ---- Pieces decided by such a tangency ----------------------------------------------------------------

std::size_t face_with_normal(const Polyhedron& p, const Vec3q& n) {
  for (std::size_t i = 0; i < p.faces.size(); ++i)
    if (parallel(p.faces[i].normal, n) && dot(p.faces[i].normal, n) > 0) return i;
  ADD_FAILURE() << "no face with that normal";
  return 0;
}

const Rational kMillionth(1, 1000000);

// A bottom triangle with its rightmost corner p = 0, a top triangle at height 4 with its leftmost corner
// q = (3 + delta, 0, 4), mu = 3/4. P_bottom^+ ∩ P_top^+ = (F_b + K) ∩ (F_t − K) is non-empty iff
// F_t − F_b (x ≥ 3 + delta, x = 3 + delta only at q − p) meets the disk of radius mu·4 = 3: at delta = 0
// only q − p does, on the circle, and the piece is the segment [p, q] on the two cones' tangent line;
// delta = −10^-6 overlaps (interior), +10^-6 leaves a gap (empty).
struct Slab {
  Polyhedron p;
  std::vector<PieceFace> piece;
  explicit Slab(const Rational& delta) {
    std::vector<Vec3q> pts{vq(0, 0, 0), vq(-10, -5, 0), vq(-10, 5, 0), vq(3, 0, 4), vq(13, -5, 4), vq(13, 5, 4)};
    for (std::size_t k = 3; k < 6; ++k) pts[k].x += delta;
    p = convex_hull_polyhedron(pts);
    piece = {{face_with_normal(p, vq(0, 0, 1)), Side::above}, {face_with_normal(p, vq(0, 0, -1)), Side::above}};
  }
};

// The strip/cone tangency of tests/support/strip_cone.h, with its piece P_i^+ ∩ P_j^-.
struct StripCone {
  Polyhedron p;
  std::vector<PieceFace> piece;
  explicit StripCone(const Rational& delta) : p(testing::strip_cone(delta)) {
    piece = {{face_with_normal(p, vq(0, 0, 1)), Side::above}, {face_with_normal(p, vq(-1, 2, -2)), Side::below}};
  }
};

// The face whose vertex set holds these three points.
std::size_t face_through(const Polyhedron& p, const std::vector<Vec3q>& points) {
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    std::size_t on = 0;
    for (std::size_t v : p.faces[f].vertices)
      on += std::count(points.begin(), points.end(), p.vertices[v]);
    if (on == points.size()) return f;
  }
  ADD_FAILURE() << "no face through these points";
  return 0;
}

// Mirrored cones: the bottom face F_1 (normal (1, 0, 5)) has its leftmost corner a = 0, the top face F_2
// (normal (1, 0, −5)) its rightmost corner b = (delta, 0, 10); at delta = 0 the cones at a and b are mirror
// images in z = 5, tangent along the z axis, with the plane x = 0 between P_1^+ = F_1 + K_1 (x ≥ 0) and
// P_2^- = F_2 − K_2 (x ≤ delta): P_1^+ ∩ P_2^- is the ray of the z axis above b. The side faces through
// a, (10, ∓5, −2) and (−10, ∓5, 8) + delta hold b strictly inside their P^+ and bound the ray: touching
// along a segment from b; delta = 10^-6 overlaps (interior), −10^-6 separates (empty). mu = 1/5.
struct MirroredCones {
  Polyhedron p;
  std::vector<PieceFace> piece;
  explicit MirroredCones(const Rational& delta) {
    std::vector<Vec3q> pts{vq(0, 0, 0), vq(10, -5, -2), vq(10, 5, -2), vq(0, 0, 10), vq(-10, -5, 8), vq(-10, 5, 8)};
    for (std::size_t k = 3; k < 6; ++k) pts[k].x += delta;
    p = convex_hull_polyhedron(pts);
    piece = {{face_with_normal(p, vq(1, 0, 5)), Side::above},
             {face_with_normal(p, vq(1, 0, -5)), Side::below},
             {face_through(p, {pts[0], pts[1], pts[4]}), Side::above},
             {face_through(p, {pts[0], pts[2], pts[5]}), Side::above}};
  }
};

std::string sides_of(const std::vector<PieceFace>& piece) {
  std::string s;
  for (const PieceFace& f : piece) s += f.side == Side::above ? '+' : '-';
  return s;
}

// The decision in both modes has the expected status; its witness lies in (strictly inside, for interior)
// every factor by UnionVolume; its certificate passes the independent checker.
template <class Object>
void expect_decisions(const Rational& mu, const Rational& delta, PieceStatus expected) {
  const Object o(delta);
  const GraphChecker checker(o.p, mu);
  std::vector<GraphChecker::Factor> factors;
  for (const PieceFace& f : o.piece) factors.push_back({f.face, f.side == Side::above ? '+' : '-'});
  for (DecisionMode mode : {DecisionMode::algebraic_only, DecisionMode::fast_then_algebraic}) {
    SCOPED_TRACE(::testing::Message() << "delta " << delta.get_str() << " mode " << static_cast<int>(mode));
    const PieceDecision d = PieceDecider(o.p, mu, mode).decide(o.piece);
    EXPECT_EQ(d.status, expected);
    if (d.point) {  // in every factor; strictly inside all of them iff interior
      std::size_t inside = 0;
      for (const PieceFace& f : o.piece) {
        const Location l = UnionVolume(o.p, f.face, mu).locate(*d.point, f.side);
        EXPECT_NE(l, Location::outside);
        inside += l == Location::inside;
      }
      EXPECT_EQ(inside == o.piece.size(), expected == PieceStatus::interior);
    }
    if (expected != PieceStatus::interior) {
      // touching: the tangent plane's certificate (sigma = 0); empty: the near-tangent plane's (sigma < 0)
      ASSERT_TRUE(d.certificate);
      EXPECT_EQ(check_dual_certificate(o.p, mu, o.piece, *d.certificate),
                expected == PieceStatus::empty ? DualCheck::proves_empty : DualCheck::proves_no_interior);
    }
    EXPECT_EQ(checker.piece_failure(factors, piece_certificate(d, sides_of(o.piece))), std::nullopt);
  }
}

TEST(TangentLinePieces, TranslatedConesTouchAlongASegmentAndOneMillionthDecidesEitherWay) {
  const Rational mu(3, 4);
  expect_decisions<Slab>(mu, 0, PieceStatus::touching);
  expect_decisions<Slab>(mu, -kMillionth, PieceStatus::interior);
  expect_decisions<Slab>(mu, kMillionth, PieceStatus::empty);
}

TEST(TangentLinePieces, AStripTangentToAConeTouchesAlongASegmentAndOneMillionthDecidesEitherWay) {
  const Rational mu(1, 5);
  expect_decisions<StripCone>(mu, 0, PieceStatus::touching);
  expect_decisions<StripCone>(mu, -kMillionth, PieceStatus::interior);
  expect_decisions<StripCone>(mu, kMillionth, PieceStatus::empty);
}

TEST(TangentLinePieces, MirroredConesTouchAlongASegmentAndOneMillionthDecidesEitherWay) {
  const Rational mu(1, 5);
  expect_decisions<MirroredCones>(mu, 0, PieceStatus::touching);
  expect_decisions<MirroredCones>(mu, kMillionth, PieceStatus::interior);
  expect_decisions<MirroredCones>(mu, -kMillionth, PieceStatus::empty);
}

}  // namespace
}  // namespace regrasp
