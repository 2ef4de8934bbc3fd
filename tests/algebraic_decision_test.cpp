// The algebraic piece decision against independently known answers: the truncated octahedron (every
// all-above piece holds the centre; the fast path's exact certificates where it settles a piece).
#include "core/combos.h"
#include "core/convex_hull.h"
#include "core/read_polyhedron.h"
#include "core/union_volume.h"
#include "quadric/algebraic_decision.h"
#include "quadric/boundary_patches.h"
#include "quadric/certificate_search.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {
using namespace regrasp;

Polyhedron object(const std::string& name) {
  return read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name);
}

std::vector<PieceFace> piece_of(const Combo& c, int pattern) {
  std::vector<PieceFace> piece;
  for (int i = 0; i < 4; ++i) piece.push_back({c[i], (pattern >> i & 1) ? Side::below : Side::above});
  return piece;
}

bool strictly_inside(const std::vector<UnionVolume>& volumes, const std::vector<PieceFace>& piece, const Vec3q& x) {
  for (const PieceFace& f : piece)
    if (volumes[f.face].locate(x, f.side) != Location::inside) return false;
  return true;
}

bool in_piece(const std::vector<UnionVolume>& volumes, const std::vector<PieceFace>& piece, const Vec3q& x) {
  for (const PieceFace& f : piece)
    if (volumes[f.face].locate(x, f.side) == Location::outside) return false;
  return true;
}

// Where the certificate fast path settles a piece (exactly verified), the algebraic path agrees, and its
// own certificates check.
TEST(AlgebraicDecision, AgreesWithTheFastPathOnTheTruncatedOctahedron) {
  const Polyhedron p = object("truncated-octahedron.off");
  const Rational mu(1, 5);
  const AlgebraicPieceDecider decider(p, mu);
  std::vector<UnionVolume> volumes;
  for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
  const FacetedLadder ladder(p, mu, {8, 16, 32, 64});
  const auto combos = enumerate_combos(face_normals(p), mu);
  ASSERT_GE(combos.size(), 2u);
  for (const Combo& c : {combos.front(), combos.back()})
    for (int pattern = 0; pattern < 16; ++pattern) {
      const auto piece = piece_of(c, pattern);
      SCOPED_TRACE(::testing::Message() << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << " pattern " << pattern);
      const PieceDecision d = decider.decide(piece);
      EXPECT_EQ(d.path, DecisionPath::algebraic);
      const PieceVerdict v = certify_piece(p, mu, volumes, ladder, piece);
      if (v.kind == PieceVerdict::Kind::interior) {
        EXPECT_EQ(d.status, PieceStatus::interior);
      }
      if (v.kind == PieceVerdict::Kind::empty) {
        EXPECT_EQ(d.status, PieceStatus::empty);
      }
      if (d.status == PieceStatus::interior) {
        ASSERT_TRUE(d.point);
        EXPECT_TRUE(strictly_inside(volumes, piece, *d.point));
      }
      if (d.status == PieceStatus::empty && d.certificate) {
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_empty);
      }
      if (d.status == PieceStatus::touching) {
        EXPECT_TRUE(d.point || d.algebraic_point);
        if (d.point) {
          EXPECT_TRUE(in_piece(volumes, piece, *d.point));
        }
        if (d.certificate) {
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
      }
      }
    }
}

Vec3q vq(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

std::size_t face_with_normal(const Polyhedron& p, const Vec3q& n) {
  for (std::size_t i = 0; i < p.faces.size(); ++i)
    if (p.faces[i].normal == n) return i;
  ADD_FAILURE() << "no face with that normal";
  return 0;
}

constexpr long S = 200000;  // B_y = 5S = 10^6

// A prism over the triangle A = (−10S, 0), O = (0, 0), B = (12S, 5S + delta), z ∈ [0, 10S]. At delta = 0
// the internal normals of the faces AO and OB make the angle 2θ (tan θ = 1/5: cos 2θ = 12/13), so the
// outward wedges P⁻ of the two faces, each of angle 90° + θ about the edge O, fill the exterior angle
// 180° + 2θ exactly: their edge strips lie on one plane. Less (delta < 0) they overlap; more, they meet
// only in the edge.
struct Prism {
  Polyhedron p;
  std::size_t a, b, bottom, top;
  explicit Prism(long delta) {
    std::vector<Vec3q> pts;
    for (long z : {0L, 10 * S})
      for (const auto& [x, y] : {std::pair{-10 * S, 0L}, {0L, 0L}, {12 * S, 5 * S + delta}}) pts.push_back(vq(x, y, z));
    p = convex_hull_polyhedron(pts);
    a = face_with_normal(p, vq(0, 1, 0));
    bottom = face_with_normal(p, vq(0, 0, 1));
    top = face_with_normal(p, vq(0, 0, -1));
    for (std::size_t i = 0; i < p.faces.size(); ++i)
      if (i != a && i != bottom && i != top && sgn(p.faces[i].normal.x) < 0) b = i;
  }
  // Below both side faces, between the bottom and top cones: a bounded piece.
  std::vector<PieceFace> piece() const {
    return {{a, Side::below}, {b, Side::below}, {bottom, Side::above}, {top, Side::above}};
  }
};

TEST(AlgebraicDecision, StripsOnOnePlaneAreTouchingAndOneUnitInAMillionDecidesEitherWay) {
  const Rational mu(1, 5);
  {
    const Prism prism(0);
    const PieceDecision d = AlgebraicPieceDecider(prism.p, mu).decide(prism.piece());
    EXPECT_EQ(d.status, PieceStatus::touching);
    // The proof of no interior: the two strips' tangent plane (or a checked dual certificate).
    EXPECT_TRUE(d.tangency || d.certificate);
    if (d.certificate) {
      EXPECT_EQ(check_dual_certificate(prism.p, mu, prism.piece(), *d.certificate), DualCheck::proves_no_interior);
    }
  }
  {
    const Prism prism(-1);  // the wedges overlap by an angle of about 10^-7
    const PieceDecision d = AlgebraicPieceDecider(prism.p, mu).decide(prism.piece());
    EXPECT_EQ(d.status, PieceStatus::interior);
    std::vector<UnionVolume> volumes;
    for (std::size_t i = 0; i < prism.p.faces.size(); ++i) volumes.emplace_back(prism.p, i, mu);
    ASSERT_TRUE(d.point);
    EXPECT_TRUE(strictly_inside(volumes, prism.piece(), *d.point));
  }
  {
    const Prism prism(1);  // apart: only the shared edge is left, no interior
    const PieceDecision d = AlgebraicPieceDecider(prism.p, mu).decide(prism.piece());
    EXPECT_EQ(d.status, PieceStatus::touching);
    ASSERT_TRUE(d.point);
    EXPECT_EQ(d.point->x, 0);
    EXPECT_EQ(d.point->y, 0);
  }
}

// The same boundary point in doubles: exactly on both strips (Q = 0), a plain double evaluation of the
// strip quadrics puts it strictly on one side, which is all a double predicate can say.
TEST(AlgebraicDecision, ADoublePredicateMisplacesThePointOfTangency) {
  const Prism prism(0);
  const Rational mu(1, 5);
  // On the common strip plane: spanned by the edge (z) and the direction (1, −5, 0).
  const Vec3q x{Rational(S, 3), Rational(-5 * S, 3), Rational(5 * S)};
  int wrong = 0;
  for (std::size_t f : {prism.a, prism.b}) {
    const PieceBoundary b = piece_boundary(prism.p, f, mu, Side::below);
    for (const Patch& strip : b.strips) {
      if (!patch_contains(strip, [&](const Quadric& q) { return sign_at(q, x); })) continue;
      // exactly on the patch; in doubles:
      double v = strip.surface.c.get_d();
      const double xs[3] = {x.x.get_d(), x.y.get_d(), x.z.get_d()};
      const double bs[3] = {strip.surface.b.x.get_d(), strip.surface.b.y.get_d(), strip.surface.b.z.get_d()};
      for (int i = 0; i < 3; ++i) {
        v += bs[i] * xs[i];
        for (int j = 0; j < 3; ++j) v += strip.surface.A[i][j].get_d() * xs[i] * xs[j];
      }
      EXPECT_EQ(sign_at(strip.surface, x), 0);
      if (v != 0) ++wrong;
    }
  }
  EXPECT_GE(wrong, 1);
}

// Three faces of a cube at the corner O, all below: the tangent cones at O meet only in O (|y| ≤ mu|x| ≤
// mu²|y| and cyclically), so the piece is {O}: touching. Cutting the corner off by x + y + z = 1 (one unit
// in 10^6) leaves the faces no common point and the piece is empty.
TEST(AlgebraicDecision, ACubeCornerIsTouchingAndEmptyOnceCutByOneUnitInAMillion) {
  const Rational mu(1, 5);
  for (bool cut : {false, true}) {
    SCOPED_TRACE(cut ? "cut" : "corner");
    std::vector<Vec3q> pts;
    for (long x : {0L, S})
      for (long y : {0L, S})
        for (long z : {0L, S})
          if (!cut || x + y + z > 0) pts.push_back(vq(x, y, z));
    if (cut)
      for (const Vec3q& v : {vq(1, 0, 0), vq(0, 1, 0), vq(0, 0, 1)}) pts.push_back(v);
    const Polyhedron p = convex_hull_polyhedron(pts);
    const std::vector<PieceFace> piece{{face_with_normal(p, vq(1, 0, 0)), Side::below},
                                       {face_with_normal(p, vq(0, 1, 0)), Side::below},
                                       {face_with_normal(p, vq(0, 0, 1)), Side::below}};
    const PieceDecision d = AlgebraicPieceDecider(p, mu).decide(piece);
    if (!cut) {
      EXPECT_EQ(d.status, PieceStatus::touching);
      ASSERT_TRUE(d.point);
      EXPECT_EQ(*d.point, vq(0, 0, 0));
    } else {
      EXPECT_EQ(d.status, PieceStatus::empty);
      if (d.certificate) {
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_empty);
      }
    }
  }
}

}  // namespace
