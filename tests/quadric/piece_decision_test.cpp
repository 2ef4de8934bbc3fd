// PieceDecider against independently known facts: interior points re-checked by a membership test written
// here (distance to the polygon by brute force), empty certificates re-checked, sampled interior points
// never in a piece called empty, the centre of a truncated octahedron, a face with itself, faces sharing an
// edge (dihedral angles decide), and invariance under exact rigid motions.
#include "core/combos.h"
#include "core/convex_hull.h"
#include "core/random_polyhedron.h"
#include "core/read_polyhedron.h"
#include "quadric/certificates/certificate_check.h"
#include "quadric/decision/piece_decision.h"
#include "quadric/faceted/faceted_rows.h"

#include "tests/support/piece_support.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace regrasp;

Rational clamp01(const Rational& t) { return t < 0 ? Rational(0) : t > 1 ? Rational(1) : t; }

// x strictly inside P^s, from SPEC §3 directly: s h'(x) > 0 and dist(pi(x), F)^2 |N|^2 < mu^2 h'(x)^2.
bool strictly_inside(const Polyhedron& p, std::size_t face, Side side, const Rational& mu, const Vec3q& x) {
  const Face& f = p.faces[face];
  const Vec3q& n = f.normal;
  const Rational n2 = squared_length(n);
  const Rational h = dot(x - face_vertex(p, face, 0), n);
  if (sgn(h) * static_cast<int>(side) <= 0) return false;
  const Vec3q pi = x - Rational(h / n2) * n;
  bool inside_polygon = true;
  Rational best = -1;
  for (std::size_t k = 0; k < f.vertices.size(); ++k) {
    const Vec3q& a = face_vertex(p, face, k);
    const Vec3q e = face_vertex(p, face, k + 1) - a;
    // CCW seen from outside, i.e. about -N: pi is left of edge k iff (e x (pi - a))·(-N) > 0.
    if (sgn(dot(cross(e, pi - a), n)) >= 0) inside_polygon = false;
    const Rational t = clamp01(dot(pi - a, e) / squared_length(e));
    const Rational d = squared_length(pi - a - t * e);
    if (best < 0 || d < best) best = d;
  }
  return inside_polygon || best * n2 < mu * mu * h * h;
}

bool strictly_in_piece(const Polyhedron& p, const Rational& mu, const std::vector<PieceFace>& piece, const Vec3q& x) {
  for (const PieceFace& f : piece)
    if (!strictly_inside(p, f.face, f.side, mu, x)) return false;
  return true;
}

// x in the closed face polygon F.
bool in_face_polygon(const Polyhedron& p, std::size_t face, const Vec3q& x) {
  const Face& f = p.faces[face];
  if (sgn(dot(x - face_vertex(p, face, 0), f.normal)) != 0) return false;
  for (std::size_t k = 0; k < f.vertices.size(); ++k) {
    const Vec3q& a = face_vertex(p, face, k);
    if (sgn(dot(cross(face_vertex(p, face, k + 1) - a, x - a), f.normal)) > 0) return false;
  }
  return true;
}

// Every piece of every combo, with what must hold of each decision.
void check_all_pieces(const Polyhedron& p, const Rational& mu, const PieceDecider& decider,
                      std::map<PieceStatus, int>* counts = nullptr) {
  for (const Combo& c : enumerate_combos(face_normals(p), mu))
    for (unsigned s = 0; s < 16; ++s) {
      const std::vector<PieceFace> piece = regrasp::testing::combo_piece(c, s);
      SCOPED_TRACE(::testing::Message() << "combo " << c[0] << " " << c[1] << " " << c[2] << " " << c[3] << " pattern " << s);
      const PieceDecision d = decider.decide(piece);
      if (counts) ++(*counts)[d.status];
      switch (d.status) {
        case PieceStatus::interior:
          ASSERT_TRUE(d.point);
          EXPECT_TRUE(strictly_in_piece(p, mu, piece, *d.point));
          break;
        case PieceStatus::empty:
          ASSERT_TRUE(d.certificate);
          EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_empty);
          break;
        case PieceStatus::touching:
          if (d.certificate) {
            EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
          }
          if (d.point) {
            EXPECT_FALSE(strictly_in_piece(p, mu, piece, *d.point));
          }
          break;
      }
    }
}

TEST(PieceDecision, EveryPieceOfEveryComboCarriesAValidProof) {
  const Rational mu(1, 5);
  for (const char* name : {"octahedron.off", "truncated-octahedron.off", "paper-a-14.off", "random-20.off"}) {
    SCOPED_TRACE(name);
    const Polyhedron p = regrasp::testing::bundled_object(name);
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    std::map<PieceStatus, int> counts;
    check_all_pieces(p, mu, decider, &counts);
    EXPECT_GT(counts[PieceStatus::interior] + counts[PieceStatus::empty], 0);
  }
}

// Random rational points: each one strictly inside some pieces of combos (found by the test's own check),
// which therefore must be decided interior.
TEST(PieceDecision, SampledInteriorPointsAreNeverInAPieceCalledEmpty) {
  const Rational mu(1, 5);
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Polyhedron p = random_convex_polyhedron(seed, 10, 100);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
    ASSERT_FALSE(combos.empty());
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    std::mt19937_64 engine(seed);
    std::set<std::pair<std::size_t, unsigned>> seen;
    int hits = 0;
    for (int sample = 0; sample < 400; ++sample) {
      const Vec3q x{random_rational(engine, 130, 5), random_rational(engine, 130, 5), random_rational(engine, 130, 5)};
      for (std::size_t ci = 0; ci < combos.size(); ++ci)
        for (unsigned s = 0; s < 16; ++s) {
          const std::vector<PieceFace> piece = regrasp::testing::combo_piece(combos[ci], s);
          if (seen.count({ci, s}) || !strictly_in_piece(p, mu, piece, x)) continue;
          seen.insert({ci, s});
          ++hits;
          EXPECT_EQ(decider.decide(piece).status, PieceStatus::interior);
        }
    }
    EXPECT_GT(hits, 0);
  }
}

TEST(PieceDecision, TruncatedOctahedronAllAbovePiecesHoldTheCentre) {
  const Polyhedron p = regrasp::testing::bundled_object("truncated-octahedron.off");
  const Rational mu(1, 5);
  Vec3q centre{};
  for (const Vec3q& v : p.vertices) centre = centre + v;
  centre = Rational(1, static_cast<long>(p.vertices.size())) * centre;
  const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  ASSERT_FALSE(combos.empty());
  for (const Combo& c : combos) {
    const std::vector<PieceFace> piece = regrasp::testing::combo_piece(c, 0);
    ASSERT_TRUE(strictly_in_piece(p, mu, piece, centre));  // the centre projects into every face
    const PieceDecision d = decider.decide(piece);
    EXPECT_EQ(d.status, PieceStatus::interior);
    EXPECT_EQ(d.path, PiecePath::fast);
  }
}

TEST(PieceDecision, AFaceWithItselfIsItsPolygonAndTouching) {
  const Rational mu(1, 5);
  for (const char* name : {"cube.off", "truncated-octahedron.off"}) {
    const Polyhedron p = regrasp::testing::bundled_object(name);
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      SCOPED_TRACE(::testing::Message() << name << " face " << f);
      const std::vector<PieceFace> piece{{f, Side::above}, {f, Side::below}};
      const PieceDecision d = decider.decide(piece);
      EXPECT_EQ(d.status, PieceStatus::touching);
      ASSERT_TRUE(d.point);
      EXPECT_TRUE(in_face_polygon(p, f, *d.point));
      ASSERT_TRUE(d.certificate);
      EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
    }
  }
}

// Cross-section of two faces with interior dihedral angle phi along their edge: P_a^+ spans the angles
// [0, 90° + theta] from F_a, P_b^- spans [phi, phi + 90° + theta]; the far sides' wedges meet only at the
// edge. So: (+,+) interior; (-,-) touching; mixed interior iff phi < 90° + theta (cube: 90°) and touching
// for the truncated octahedron (109.47° and 125.26° > 101.3° at mu = 1/5), with the witness on the edge.
TEST(PieceDecision, FacesSharingAnEdgeAsTheDihedralAngleSays) {
  const Rational mu(1, 5);
  for (const char* name : {"cube.off", "truncated-octahedron.off"}) {
    const Polyhedron p = regrasp::testing::bundled_object(name);
    const bool right_angles = std::string(name) == "cube.off";
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    int pairs = 0;
    for (std::size_t a = 0; a < p.faces.size(); ++a)
      for (std::size_t b = a + 1; b < p.faces.size(); ++b) {
        std::set<std::size_t> va(p.faces[a].vertices.begin(), p.faces[a].vertices.end()), common;
        for (std::size_t v : p.faces[b].vertices)
          if (va.count(v)) common.insert(v);
        if (common.size() != 2) continue;
        ++pairs;
        for (Side sa : {Side::above, Side::below})
          for (Side sb : {Side::above, Side::below}) {
            SCOPED_TRACE(::testing::Message() << name << " faces " << a << " " << b << " sides "
                                              << static_cast<int>(sa) << " " << static_cast<int>(sb));
            const std::vector<PieceFace> piece{{a, sa}, {b, sb}};
            const PieceDecision d = decider.decide(piece);
            const bool interior = (sa == Side::above && sb == Side::above) || (sa != sb && right_angles);
            EXPECT_EQ(d.status, interior ? PieceStatus::interior : PieceStatus::touching);
            ASSERT_TRUE(d.point);
            if (interior) {
              EXPECT_TRUE(strictly_in_piece(p, mu, piece, *d.point));
            } else {
              EXPECT_TRUE(in_face_polygon(p, a, *d.point) && in_face_polygon(p, b, *d.point));
              ASSERT_TRUE(d.certificate);
              EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
            }
          }
      }
    EXPECT_EQ(pairs, right_angles ? 12 : 36);
  }
}

TEST(PieceDecision, StatusIsInvariantUnderExactRigidMotions) {
  const Rational mu(1, 5);
  std::mt19937_64 engine(7);
  for (unsigned seed : {11u, 12u}) {
    const Polyhedron p = random_convex_polyhedron(seed, 9, 100);
    const RigidMotion motion = random_rigid_motion(engine);
    const Polyhedron q = moved(p, motion);
    const PieceDecider dp(p, mu, DecisionMode::fast_then_algebraic), dq(q, mu, DecisionMode::fast_then_algebraic);
    const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
    ASSERT_FALSE(combos.empty());
    for (const Combo& c : combos)
      for (unsigned s = 0; s < 16; ++s) {
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " pattern " << s);
        const std::vector<PieceFace> piece = regrasp::testing::combo_piece(c, s);
        const PieceDecision a = dp.decide(piece), b = dq.decide(piece);
        EXPECT_EQ(a.status, b.status);
        if (b.status == PieceStatus::interior) {
          EXPECT_TRUE(strictly_in_piece(q, mu, piece, *b.point));
        }
      }
  }
}

// decide() from TBB tasks on one decider (lazy levels and the pair cache filled concurrently) gives what
// a fresh decider gives sequentially.
TEST(PieceDecision, ConcurrentDecisionsEqualSequentialOnes) {
  const Rational mu(1, 10);
  const Polyhedron p = regrasp::testing::bundled_object("paper-c-40.off");
  std::vector<std::vector<PieceFace>> pieces;
  const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu);
  for (std::size_t c = 0; c < combos.size(); c += 3)
    for (unsigned s = 0; s < 16; ++s) pieces.push_back(regrasp::testing::combo_piece(combos[c], s));
  ASSERT_GT(pieces.size(), 1000u);
  std::vector<PieceDecision> parallel(pieces.size());
  const PieceDecider shared(p, mu, DecisionMode::fast_then_algebraic);
  tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t i) { parallel[i] = shared.decide(pieces[i]); });
  const PieceDecider fresh(p, mu, DecisionMode::fast_then_algebraic);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "piece " << i);
    const PieceDecision d = fresh.decide(pieces[i]);
    EXPECT_EQ(d.status, parallel[i].status);
    EXPECT_EQ(d.point, parallel[i].point);
    EXPECT_EQ(d.certificate.has_value(), parallel[i].certificate.has_value());
    if (d.certificate && parallel[i].certificate) EXPECT_EQ(d.certificate->w, parallel[i].certificate->w);
  }
}

// A prism whose faces a (z = 0) and b (through the x-axis, inward normal (0, 4, 3)/5) meet at the
// interior dihedral angle phi = 180° - acos(3/5) = 90° + atan(3/4): at mu = 3/4 exactly the limit of the
// mixed-sides cross-section rule above, so P_a^+ ∩ P_b^- and P_a^- ∩ P_b^+ touch along a plane region
// (an exact tangency). Lifting b's far edge by dz = 10^-6 makes phi smaller (interior), lowering it
// larger (touching along the edge only).
Polyhedron tangent_prism(const Rational& dz) {
  std::vector<Vec3q> pts{{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {10, 10, 0}, {0, -6, 8}, {10, -6, 8}};
  pts[4].z += dz;
  pts[5].z += dz;
  return convex_hull_polyhedron(pts);
}

std::array<std::size_t, 2> prism_faces(const Polyhedron& p) {
  std::array<std::size_t, 2> ab{p.faces.size(), p.faces.size()};
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const Vec3q& n = p.faces[f].normal;
    if (n == Vec3q{0, 0, 1}) ab[0] = f;
    if (n.x == 0 && n.y > 0 && n.z > 0) ab[1] = f;
  }
  return ab;
}

TEST(PieceDecision, ExactTangencyAlongAnEdgeAndItsPerturbations) {
  const Rational mu(3, 4);
  for (const Rational dz : {Rational(0), Rational(1, 1000000), Rational(-1, 1000000)}) {
    const Polyhedron p = tangent_prism(dz);
    const auto [a, b] = prism_faces(p);
    ASSERT_LT(b, p.faces.size());
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    for (const auto& [sa, sb] : {std::pair{Side::above, Side::below}, std::pair{Side::below, Side::above}}) {
      SCOPED_TRACE(::testing::Message() << "dz " << dz.get_str() << " side of a " << static_cast<int>(sa));
      const std::vector<PieceFace> piece{{a, sa}, {b, sb}};
      const PieceDecision d = decider.decide(piece);
      ASSERT_TRUE(d.point);
      if (dz > 0) {
        EXPECT_EQ(d.status, PieceStatus::interior);
        EXPECT_TRUE(strictly_in_piece(p, mu, piece, *d.point));
      } else {
        EXPECT_EQ(d.status, PieceStatus::touching);
        EXPECT_EQ(d.path, PiecePath::fast);
        ASSERT_TRUE(d.certificate);
        EXPECT_EQ(check_dual_certificate(p, mu, piece, *d.certificate), DualCheck::proves_no_interior);
        EXPECT_TRUE(in_face_polygon(p, a, *d.point) && in_face_polygon(p, b, *d.point));
      }
    }
  }
}

// The double LP on the faceted pieces cannot tell dz = +10^-6 (interior) from dz = -10^-6 (touching):
// at every facet count its outer optimum is positive and its inner one is not, for both.
TEST(PieceDecision, DoublesAloneCannotTellThePerturbedTangenciesApart) {
  const Rational mu(3, 4);
  for (const Rational dz : {Rational(1, 1000000), Rational(-1, 1000000)}) {
    const Polyhedron p = tangent_prism(dz);
    const auto [a, b] = prism_faces(p);
    const LpFrame frame = lp_frame(p);
    for (std::size_t m : {8, 64, 1024}) {
      SCOPED_TRACE(::testing::Message() << "dz " << dz.get_str() << " m " << m);
      for (PyramidKind kind : {PyramidKind::outer, PyramidKind::inner}) {
        std::vector<LpRow> rows = faceted_rows(frame, p, a, Side::above, mu.get_d(), m, kind).rows;
        const std::vector<LpRow> rb = faceted_rows(frame, p, b, Side::below, mu.get_d(), m, kind).rows;
        rows.insert(rows.end(), rb.begin(), rb.end());
        const DoubleLpSolution s = solve_piece_lp(rows);
        ASSERT_TRUE(s.solved);
        if (kind == PyramidKind::outer) {
          EXPECT_GT(s.t, 0);
        } else {
          EXPECT_LE(s.t, 1e-9);
        }
      }
    }
  }
}

}  // namespace
