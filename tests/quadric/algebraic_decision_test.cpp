// The algebraic piece decision against independently known answers: the truncated octahedron (every
// all-above piece holds the centre; the fast path's exact certificates where it settles a piece).
#include "core/combos.h"
#include "core/convex_hull.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "core/rigid_motion.h"
#include "core/union_volume.h"
#include "quadric/boundary_patches.h"
#include "quadric/certificates/inner_interior_point.h"
#include "quadric/decision/algebraic_decision.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/piece_lp.h"

#include "tests/support/piece_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <string>
#include <vector>

namespace {
using namespace regrasp;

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

// Where PieceDecider's fast path settles a piece (exactly verified), the algebraic path agrees, and its
// own certificates check.
TEST(AlgebraicDecision, AgreesWithTheFastPathOnTheTruncatedOctahedron) {
  const Polyhedron p = regrasp::testing::bundled_object("truncated-octahedron.off");
  const Rational mu(1, 5);
  const AlgebraicPieceDecider decider(p, mu);
  std::vector<UnionVolume> volumes;
  for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
  const PieceDecider fast(p, mu, DecisionMode::fast_then_algebraic);
  const auto combos = enumerate_combos(face_normals(p), mu);
  ASSERT_GE(combos.size(), 2u);
  for (const Combo& c : {combos.front(), combos.back()})
    for (int pattern = 0; pattern < 16; ++pattern) {
      const auto piece = regrasp::testing::combo_piece(c, pattern);
      SCOPED_TRACE(::testing::Message() << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << " pattern " << pattern);
      const PieceDecision d = decider.decide(piece);
      EXPECT_EQ(d.path, PiecePath::algebraic);
      const PieceDecision v = fast.decide(piece);
      if (v.path == PiecePath::fast) {
        EXPECT_EQ(d.status, v.status);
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

// The inner faceted ladder alone on the prism, as built and moved by an exact rational rotation (then no
// ring generator happens to lie on a strip): the interior wedge of angle ~10^-7 (delta = −1) is found at
// the smallest ring, because the inner volumes' walls at the edge O are the true strip planes (its length
// is rational); ring generators alone would need thousands. The touching pieces (delta = 0: a plane
// region; delta = 1: the edge) give nothing (tried up to ring 256: inner ⊆ true at every ring, and the
// full ladder costs seconds, bench_inner_interior_point).
TEST(AlgebraicDecision, InnerLadderFindsTheThinWedgeAndNothingWhereThePrismTouches) {
  const Rational mu(1, 5);
  RigidMotion turn;
  turn.rotation = quaternion_rotation(1, 2, 3, 4);
  turn.translation = {Rational(1, 3), Rational(-7), Rational(5, 2)};
  for (const RigidMotion& motion : {RigidMotion{}, turn}) {
    SCOPED_TRACE(motion.translation.y == 0 ? "as built" : "rotated");
    const Prism lifted(-1);
    const Polyhedron p = moved(lifted.p, motion);
    const auto x = inner_interior_point(p, mu, lifted.piece());
    ASSERT_TRUE(x.has_value());
    std::vector<UnionVolume> volumes;
    for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
    EXPECT_TRUE(strictly_inside(volumes, lifted.piece(), x->point));
    EXPECT_EQ(x->ring, 8u);
    for (long delta : {0L, 1L}) {
      const Prism prism(delta);
      EXPECT_FALSE(inner_interior_point(moved(prism.p, motion), mu, prism.piece(), 256).has_value())
          << "delta " << delta;
    }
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

// The box of the object's vertices, grown by `grow` of its extent on every side.
std::pair<Vec3q, Vec3q> grown_box(const Polyhedron& p, const Rational& grow) {
  Vec3q lo = p.vertices.front(), hi = lo;
  for (const Vec3q& v : p.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3q d = grow * (hi - lo);
  return {lo - d, hi + d};
}

Vec3q random_point(std::mt19937_64& engine, const std::pair<Vec3q, Vec3q>& box, long grid) {
  auto coordinate = [&](const Rational& lo, const Rational& hi) -> Rational {
    Rational t(uniform_integer(engine, 0, grid), grid);
    t.canonicalize();
    return lo + (hi - lo) * t;
  };
  return {coordinate(box.first.x, box.second.x), coordinate(box.first.y, box.second.y),
          coordinate(box.first.z, box.second.z)};
}

// Independent decisions on every piece of a combo of small random hulls: a sampled point strictly inside
// proves interior; the inner faceted piece's exact LP with interior proves interior; the outer one empty
// proves empty. Witnesses and certificates are re-checked with UnionVolume and the dual checker.
TEST(AlgebraicDecision, AgreesWithSamplingAndFacetedLpsOnRandomHulls) {
  const Rational mu(1, 4);
  int hulls = 0;
  for (unsigned seed = 1; hulls < 4; ++seed) {
    const Polyhedron p = random_convex_polyhedron(seed, 10, 40);
    const auto combos = enumerate_combos(face_normals(p), mu);
    if (combos.empty()) continue;
    ++hulls;
    std::vector<UnionVolume> volumes;
    for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
    const FacetedUnionVolumes inner(p, mu, 16, PyramidKind::inner), outer(p, mu, 16, PyramidKind::outer);
    const AlgebraicPieceDecider decider(p, mu);
    std::mt19937_64 engine(seed);
    const Combo& c = combos[uniform_integer(engine, 0, static_cast<long>(combos.size()) - 1)];
    const auto box = grown_box(p, Rational(1, 2));
    std::vector<Vec3q> samples;
    for (int k = 0; k < 20000; ++k) samples.push_back(random_point(engine, box, 1 << 20));
    for (int pattern = 0; pattern < 16; ++pattern) {
      const auto piece = regrasp::testing::combo_piece(c, pattern);
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " pattern " << pattern);
      const PieceDecision d = decider.decide(piece);
      std::vector<const FacetedVolume*> in, out;
      for (const PieceFace& f : piece) {
        in.push_back(&inner.volume(f.face, f.side));
        out.push_back(&outer.volume(f.face, f.side));
      }
      const bool sampled = std::any_of(samples.begin(), samples.end(),
                                       [&](const Vec3q& x) { return strictly_inside(volumes, piece, x); });
      if (sampled || solve_piece(in).status == PieceStatus::interior) {
        EXPECT_EQ(d.status, PieceStatus::interior);
      }
      if (solve_piece(out).status == PieceStatus::empty) {
        EXPECT_EQ(d.status, PieceStatus::empty);
      }
      if (d.status == PieceStatus::interior) {
        ASSERT_TRUE(d.point);
        EXPECT_TRUE(strictly_inside(volumes, piece, *d.point));
      }
      if (d.status == PieceStatus::touching && d.point) {
        EXPECT_TRUE(in_piece(volumes, piece, *d.point));
      }
      if (d.certificate) {
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate),
                  d.status == PieceStatus::empty ? DualCheck::proves_empty : DualCheck::proves_no_interior);
      }
    }
  }
}

// Mixed sides (the fast path's test object, here on the algebraic path alone): faces z = 0 and b with
// inward normal (0, 4, 3)/5 meet at 90° + θ for mu = 3/4, so P_a^± ∩ P_b^∓ touch along a plane region;
// lifting b's far edge by 10^-6 gives interior, lowering it touching along the edge only.
TEST(AlgebraicDecision, MixedSidesTangencyAndItsPerturbationsOnTheAlgebraicPath) {
  const Rational mu(3, 4);
  for (const Rational& dz : {Rational(0), Rational(1, 1000000), Rational(-1, 1000000)}) {
    std::vector<Vec3q> pts{vq(0, 0, 0), vq(10, 0, 0), vq(0, 10, 0), vq(10, 10, 0), vq(0, -6, 8), vq(10, -6, 8)};
    pts[4].z += dz;
    pts[5].z += dz;
    const Polyhedron p = convex_hull_polyhedron(pts);
    const std::size_t a = face_with_normal(p, vq(0, 0, 1));
    std::size_t b = p.faces.size();
    for (std::size_t f = 0; f < p.faces.size(); ++f)
      if (p.faces[f].normal.x == 0 && p.faces[f].normal.y > 0 && p.faces[f].normal.z > 0) b = f;
    ASSERT_LT(b, p.faces.size());
    std::vector<UnionVolume> volumes;
    for (std::size_t i = 0; i < p.faces.size(); ++i) volumes.emplace_back(p, i, mu);
    const AlgebraicPieceDecider decider(p, mu);
    for (const auto& [sa, sb] : {std::pair{Side::above, Side::below}, std::pair{Side::below, Side::above}}) {
      SCOPED_TRACE(::testing::Message() << "dz " << dz.get_str() << " side of a " << static_cast<int>(sa));
      const std::vector<PieceFace> piece{{a, sa}, {b, sb}};
      const PieceDecision d = decider.decide(piece);
      ASSERT_TRUE(d.point);
      if (dz > 0) {
        EXPECT_EQ(d.status, PieceStatus::interior);
        EXPECT_TRUE(strictly_inside(volumes, piece, *d.point));
      } else {
        EXPECT_EQ(d.status, PieceStatus::touching);
        EXPECT_TRUE(in_piece(volumes, piece, *d.point));
        ASSERT_TRUE(d.certificate || d.tangency);
        if (d.certificate) {
          EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
        }
      }
    }
  }
}

}  // namespace
