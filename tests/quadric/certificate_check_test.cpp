// SPEC §3 dual certificates and PieceDecider's fast path on pieces with known answers: a thin slab whose
// two big faces, taken on their far sides, are separated by the plane z = 1/2 (empty), the same faces
// facing each other (interior), a hand-made certificate, and corrupted ones that the checker must refuse.
#include "core/convex_hull.h"
#include "core/union_volume.h"
#include "quadric/certificates/certificate_check.h"
#include "quadric/certificates/dual_certificate.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/piece_lp.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace regrasp;

Vec3q vq(int x, int y, int z) { return {Rational(x), Rational(y), Rational(z)}; }

// The box [0, 100] x [0, 100] x [0, 1].
Polyhedron slab() {
  std::vector<Vec3q> points;
  for (int x : {0, 100})
    for (int y : {0, 100})
      for (int z : {0, 1}) points.push_back(vq(x, y, z));
  return convex_hull_polyhedron(points);
}

std::size_t face_with_normal(const Polyhedron& p, const Vec3q& n) {
  for (std::size_t i = 0; i < p.faces.size(); ++i)
    if (p.faces[i].normal == n) return i;
  ADD_FAILURE() << "no face with that normal";
  return 0;
}

struct SlabCase : ::testing::Test {
  Polyhedron p = slab();
  Rational mu{1, 5};
  std::size_t bottom = face_with_normal(p, vq(0, 0, 1)), top = face_with_normal(p, vq(0, 0, -1));
  // Below both faces: the bottom's cones open downwards from z = 0, the top's upwards from z = 1.
  std::vector<PieceFace> apart{{bottom, Side::below}, {top, Side::below}};
  std::vector<PieceFace> facing{{bottom, Side::above}, {top, Side::above}};
  std::vector<UnionVolume> volumes;
  void SetUp() override {
    for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
  }
};

TEST_F(SlabCase, HandMadeSeparationIsACertificate) {
  // w_bottom = (0,0,1), w_top = (0,0,-1): polar to the downward and upward cones; max w·v = 0 and -1.
  const DualCertificate c{{vq(0, 0, 1), vq(0, 0, -1)}};
  EXPECT_EQ(check_dual_certificate(p, mu, apart, c), DualCheck::proves_empty);
  // The same vectors do not separate the facing sides (they are not polar to those cones).
  EXPECT_EQ(check_dual_certificate(p, mu, facing, c), DualCheck::invalid);
}

TEST_F(SlabCase, FarSidesAreEmptyWithACheckedCertificate) {
  const PieceDecision v = PieceDecider(p, mu, DecisionMode::fast_then_algebraic).decide(apart);
  ASSERT_EQ(v.status, PieceStatus::empty);
  EXPECT_EQ(v.path, PiecePath::fast);
  ASSERT_TRUE(v.certificate.has_value());
  EXPECT_EQ(check_dual_certificate(p, mu, apart, *v.certificate), DualCheck::proves_empty);

  // Corruptions: Σ w != 0; Σ w = 0 but w_0 tilted out of the polar cone; a shortened certificate.
  DualCertificate c = *v.certificate;
  c.w[0].x += Rational(1, 1000);
  EXPECT_EQ(check_dual_certificate(p, mu, apart, c), DualCheck::invalid);
  c = *v.certificate;
  const Vec3q tilt = vq(10, 0, 0);
  const Rational scale = abs(c.w[0].z) + 1;
  c.w[0] = c.w[0] + scale * tilt;
  c.w[1] = c.w[1] - scale * tilt;
  EXPECT_EQ(check_dual_certificate(p, mu, apart, c), DualCheck::invalid);
  c = *v.certificate;
  c.w.pop_back();
  EXPECT_EQ(check_dual_certificate(p, mu, apart, c), DualCheck::invalid);
}

TEST_F(SlabCase, FacingSidesAreInteriorWithAPointInsideTheTrueVolumes) {
  const PieceDecision v = PieceDecider(p, mu, DecisionMode::fast_then_algebraic).decide(facing);
  ASSERT_EQ(v.status, PieceStatus::interior);
  EXPECT_EQ(v.path, PiecePath::fast);
  ASSERT_TRUE(v.point.has_value());
  EXPECT_EQ(volumes[bottom].locate(*v.point, Side::above), Location::inside);
  EXPECT_EQ(volumes[top].locate(*v.point, Side::above), Location::inside);
  EXPECT_GT(v.point->z, 0);
  EXPECT_LT(v.point->z, 1);
}

TEST_F(SlabCase, FacePlaneAloneTouches) {
  // The bottom face's two sides meet exactly in the face polygon: a touching piece, with a dual
  // certificate sum w_i·v = 0 (w = ±N).
  for (PyramidKind kind : {PyramidKind::inner, PyramidKind::outer}) {
    const FacetedUnionVolumes v(p, mu, 8, kind);
    const PieceSolution s = solve_piece({&v.volume(bottom, Side::above), &v.volume(bottom, Side::below)});
    EXPECT_EQ(s.status, PieceStatus::touching);
    EXPECT_EQ(s.t, 0);
    EXPECT_EQ(s.point.z, 0);
    const std::vector<PieceFace> piece{{bottom, Side::above}, {bottom, Side::below}};
    const DualCertificate c = dual_certificate({&v.volume(bottom, Side::above), &v.volume(bottom, Side::below)},
                                               s.multipliers);
    EXPECT_EQ(check_dual_certificate(p, mu, piece, c), DualCheck::proves_no_interior);
  }
}

}  // namespace
