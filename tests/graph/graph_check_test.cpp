// regrasp check's verifier (graph/check/graph_check.h) on certificates whose validity is known by construction:
// a thin slab, a face with itself, a frustum whose side faces are exactly tangent to the union volume of its
// base (strip and cone tangencies at irrational points), PieceDecider's certificates assembled into a graph
// by hand (not by build_exact) on a bundled object, and each kind of corruption with its message.
#include "core/combos.h"
#include "core/convex_hull.h"
#include "core/geometry_hash.h"
#include "core/read_polyhedron.h"
#include "graph/check/graph_check.h"
#include "quadric/decision/piece_decision.h"

#include <gtest/gtest.h>

#include <functional>

using namespace regrasp;
using Factor = GraphChecker::Factor;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }

// The face whose internal normal points along `direction`.
std::size_t face_along(const Polyhedron& p, const Vec3q& direction) {
  for (std::size_t f = 0; f < p.faces.size(); ++f)
    if (cross(p.faces[f].normal, direction) == Vec3q{} && dot(p.faces[f].normal, direction) > 0) return f;
  ADD_FAILURE() << "no face along the direction";
  return 0;
}

PieceCertificate certificate(const std::string& sides, CellStatus status) {
  PieceCertificate c;
  c.sides = sides;
  c.status = status;
  c.path = PiecePath::fast;
  return c;
}

// The failure's text contains `fragment` (and there is a failure).
void expect_failure(const std::optional<std::string>& failure, const std::string& fragment) {
  ASSERT_TRUE(failure) << "accepted, expected: " << fragment;
  EXPECT_NE(failure->find(fragment), std::string::npos) << "message: " << *failure << "\nexpected: " << fragment;
}

// A 10 x 10 x 1/100 slab: bottom face z = 0 (internal normal +z), top z = 1/100 (internal normal -z).
struct Slab {
  Polyhedron p = convex_hull_polyhedron({{0, 0, 0},
                                         {10, 0, 0},
                                         {0, 10, 0},
                                         {10, 10, 0},
                                         {0, 0, q(1, 100)},
                                         {10, 0, q(1, 100)},
                                         {0, 10, q(1, 100)},
                                         {10, 10, q(1, 100)}});
  std::size_t bottom = face_along(p, {0, 0, 1});
  std::size_t top = face_along(p, {0, 0, -1});
  GraphChecker checker{p, q(1, 5)};
};

// The truncated "inverted pyramid" over the unit square at mu = 1/5: side faces x = 1 + z/5, y = -z/5, ...
// tilted by exactly theta, so each is tangent to the union volume P+ of the base along the edge strip; a
// chamfer at the corner (1, 1) is tangent to the base's corner cone along the generator of direction
// (3/25, 4/25, 1) (the tangent line of the circle of radius 1/5 at angle acos 3/5).
struct Frustum {
  Polyhedron p = convex_hull_polyhedron({{0, 0, 0},
                                         {1, 0, 0},
                                         {1, 1, 0},
                                         {0, 1, 0},
                                         {q(-1, 5), q(-1, 5), 1},
                                         {q(6, 5), q(-1, 5), 1},
                                         {q(6, 5), q(11, 10), 1},
                                         {q(16, 15), q(6, 5), 1},
                                         {q(-1, 5), q(6, 5), 1}});
  std::size_t base = face_along(p, {0, 0, 1});
  std::size_t side = face_along(p, {-5, 0, 1});      // x = 1 + z/5
  std::size_t chamfer = face_along(p, {-3, -4, 1});  // 3(x - 1) + 4(y - 1) = z
  GraphChecker checker{p, q(1, 5)};
};

// α = √2, the root of x^2 - 2 in (1, 2), and the point (numerators(α)) / denominator.
AlgebraicPointData at_sqrt2(std::array<std::vector<Integer>, 3> numerators, long denominator,
                            std::array<std::string, 3> decimals) {
  AlgebraicPointData a;
  a.polynomial = {Integer(-2), Integer(0), Integer(1)};
  a.lower = 1;
  a.upper = 2;
  a.numerators = std::move(numerators);
  a.denominator = {Integer(denominator)};
  a.decimals = std::move(decimals);
  return a;
}

std::vector<Integer> ints(std::initializer_list<long> c) { return {c.begin(), c.end()}; }

}  // namespace

TEST(GraphCheckPieces, ThinSlabFarSidesAreEmpty) {
  Slab s;
  const std::vector<Factor> far{{s.bottom, '-'}, {s.top, '-'}};  // z <= 0 and z >= 1/100
  PieceCertificate c = certificate("--", CellStatus::empty);
  c.dual = {Vec3q{0, 0, 1}, Vec3q{0, 0, -1}};  // sigma = 0 + (-1/100) < 0
  EXPECT_EQ(s.checker.piece_failure(far, c), std::nullopt);

  PieceCertificate moved = c;
  moved.dual[0].x = q(1, 1000);
  expect_failure(s.checker.piece_failure(far, moved), "dual certificate: sum of w is not 0");
  PieceCertificate tilted = c;  // still sums to 0, polar, but sigma = 10 - 1/100 > 0
  tilted.dual = {Vec3q{1, 0, 1}, Vec3q{-1, 0, -1}};
  expect_failure(s.checker.piece_failure(far, tilted), "dual certificate: sigma is not < 0");
  PieceCertificate wrong_side = c;
  wrong_side.dual = {Vec3q{0, 0, -1}, Vec3q{0, 0, 1}};
  expect_failure(s.checker.piece_failure(far, wrong_side), "w[0] is not in the polar cone of factor 0");
  PieceCertificate too_flat = c;  // (1 + 1/25)(1/10)^2 < (1/25)(1 + 1/100)
  too_flat.dual = {Vec3q{1, 0, q(1, 10)}, Vec3q{-1, 0, q(-1, 10)}};
  expect_failure(s.checker.piece_failure(far, too_flat), "((1+mu^2)(w·N)^2 < mu^2|w|^2|N|^2)");
  PieceCertificate short_dual = c;
  short_dual.dual.pop_back();
  expect_failure(s.checker.piece_failure(far, short_dual), "1 vectors for 2 factors");
  PieceCertificate relabelled = c;
  relabelled.status = CellStatus::touching;
  expect_failure(s.checker.piece_failure(far, relabelled), "a touching piece needs a point");
  relabelled.status = CellStatus::interior;
  expect_failure(s.checker.piece_failure(far, relabelled), "an interior piece needs a point");
  PieceCertificate other_sides = c;
  other_sides.sides = "-+";
  expect_failure(s.checker.piece_failure(far, other_sides), "do not match the factors --");
}

TEST(GraphCheckPieces, ThinSlabFacingSidesAreInterior) {
  Slab s;
  const std::vector<Factor> facing{{s.bottom, '+'}, {s.top, '+'}};
  PieceCertificate c = certificate("++", CellStatus::interior);
  c.point = Vec3q{5, 5, q(1, 200)};
  EXPECT_EQ(s.checker.piece_failure(facing, c), std::nullopt);
  c.point->z = q(1, 50);  // above the top face: not in its P+
  expect_failure(s.checker.piece_failure(facing, c),
                 "point is not strictly inside factor 1 (face " + std::to_string(s.top) + ", side +)");
  c.point->z = 0;  // on the bottom face: in P+ but not strictly
  expect_failure(s.checker.piece_failure(facing, c), "point is not strictly inside factor 0");
  // Beyond the slab's side x = 10 by less than mu h = 1/1000: still strictly inside both; by exactly mu h:
  // on the boundary of the bottom's P+.
  c.point = Vec3q{q(100005, 10000), 5, q(1, 200)};
  EXPECT_EQ(s.checker.piece_failure(facing, c), std::nullopt);
  c.point->x = q(10001, 1000);
  expect_failure(s.checker.piece_failure(facing, c), "point is not strictly inside factor 0");
}

TEST(GraphCheckPieces, AFaceWithItselfIsTouching) {
  Slab s;
  const std::vector<Factor> both{{s.bottom, '+'}, {s.bottom, '-'}};  // P+ ∩ P- = F
  PieceCertificate dual = certificate("+-", CellStatus::touching);
  dual.point = Vec3q{3, 4, 0};
  dual.dual = {Vec3q{0, 0, -7}, Vec3q{0, 0, 7}};  // sigma = 0 + 0
  EXPECT_EQ(s.checker.piece_failure(both, dual), std::nullopt);
  PieceCertificate tangent = certificate("+-", CellStatus::touching);
  tangent.point = Vec3q{3, 4, 0};
  tangent.tangency = std::array<std::size_t, 2>{0, 1};
  EXPECT_EQ(s.checker.piece_failure(both, tangent), std::nullopt);
  // An irrational point of the face: (√2, 4, 0).
  PieceCertificate algebraic = certificate("+-", CellStatus::touching);
  algebraic.algebraic_point =
      at_sqrt2({ints({0, 1}), ints({4}), ints({})}, 1, {"1.414213562373095048801688724210", "4", "0"});
  algebraic.tangency = std::array<std::size_t, 2>{1, 0};
  EXPECT_EQ(s.checker.piece_failure(both, algebraic), std::nullopt);

  PieceCertificate lifted = dual;  // in P+ (even strictly) but not in P-
  lifted.point->z = q(1, 1000);
  expect_failure(s.checker.piece_failure(both, lifted), "point is not in factor 1");
  PieceCertificate zero = dual;
  zero.dual = {Vec3q{}, Vec3q{}};
  expect_failure(s.checker.piece_failure(both, zero), "dual certificate: every w is 0");
  PieceCertificate unproven = dual;
  unproven.dual.clear();
  expect_failure(s.checker.piece_failure(both, unproven), "needs a dual certificate or a tangency");
  PieceCertificate far = algebraic;  // (√2 + 11, 4, 0) is off the face
  far.algebraic_point->numerators[0] = ints({11, 1});
  far.algebraic_point->decimals[0] = "12.414213562373095048801688724210";
  expect_failure(s.checker.piece_failure(both, far), "algebraic point is not in factor 0");
  PieceCertificate wrong_interval = algebraic;
  wrong_interval.algebraic_point->lower = 2;
  wrong_interval.algebraic_point->upper = 3;
  expect_failure(s.checker.piece_failure(both, wrong_interval),
                 "algebraic point: the polynomial has 0 roots in (lower, upper), not exactly one");
  PieceCertificate wrong_decimals = algebraic;
  wrong_decimals.algebraic_point->decimals[0] = "1.4142135623730950488016887242105";  // 8e-32 off: fine
  EXPECT_EQ(s.checker.piece_failure(both, wrong_decimals), std::nullopt);
  wrong_decimals.algebraic_point->decimals[0] = "1.414213562373095048801688724211";  // 1.003e-30 off
  expect_failure(s.checker.piece_failure(both, wrong_decimals),
                 "decimals[0] 1.414213562373095048801688724211 is not within 1e-30");
  PieceCertificate vanishing = algebraic;  // denominator x^2 - 2 vanishes at √2
  vanishing.algebraic_point->denominator = ints({-2, 0, 1});
  expect_failure(s.checker.piece_failure(both, vanishing), "the denominator vanishes at the root");
  // The slab's two faces on their inner sides do not touch: tangency at a point of the bottom fails,
  // since that point is interior to the top face's P+.
  const std::vector<Factor> facing{{s.bottom, '+'}, {s.top, '+'}};
  PieceCertificate not_tangent = certificate("++", CellStatus::touching);
  not_tangent.point = Vec3q{3, 4, 0};
  not_tangent.tangency = std::array<std::size_t, 2>{0, 1};
  expect_failure(s.checker.piece_failure(facing, not_tangent),
                 "tangency: the point of factor 1 (face " + std::to_string(s.top) + ", side +) is inside the factor");
}

TEST(GraphCheckPieces, StripTangentToAFacePlane) {
  Frustum f;
  const std::vector<Factor> piece{{f.base, '+'}, {f.side, '-'}};
  // (1 + t/5, 1/2, t) lies on the side face and on the base's edge strip; t = √2/2.
  PieceCertificate algebraic = certificate("+-", CellStatus::touching);
  algebraic.algebraic_point = at_sqrt2({ints({10, 1}), ints({5}), ints({0, 5})}, 10,
                                       {"1.141421356237309504880168872421", "0.5", "0.707106781186547524400844362105"});
  algebraic.tangency = std::array<std::size_t, 2>{0, 1};
  algebraic.path = PiecePath::algebraic;
  EXPECT_EQ(f.checker.piece_failure(piece, algebraic), std::nullopt);
  PieceCertificate rational = certificate("+-", CellStatus::touching);
  rational.point = Vec3q{q(11, 10), q(1, 2), q(1, 2)};
  rational.tangency = std::array<std::size_t, 2>{0, 1};
  EXPECT_EQ(f.checker.piece_failure(piece, rational), std::nullopt);
  // The same piece proven by the dual w = ±(1, 0, -1/5): sigma = 1 + (-1) = 0.
  PieceCertificate dual = rational;
  dual.tangency.reset();
  dual.dual = {Vec3q{1, 0, q(-1, 5)}, Vec3q{-1, 0, q(1, 5)}};
  EXPECT_EQ(f.checker.piece_failure(piece, dual), std::nullopt);

  // On the other side of the face its P+ has the same outward normal as the strip: not a tangency.
  const std::vector<Factor> same_side{{f.base, '+'}, {f.side, '+'}};
  PieceCertificate same = rational;
  same.sides = "++";
  expect_failure(f.checker.piece_failure(same_side, same),
                 "tangency: the outward normals of factors 0 and 1 are not opposite");
  // At the base's corner (1, 0, 0) both are face planes, at an angle.
  PieceCertificate corner = rational;
  corner.point = Vec3q{1, 0, 0};
  expect_failure(f.checker.piece_failure(piece, corner), "are not parallel");
}

TEST(GraphCheckPieces, CornerConeTangentToAFacePlane) {
  Frustum f;
  const std::vector<Factor> piece{{f.base, '+'}, {f.chamfer, '-'}};
  // (1 + 3t/25, 1 + 4t/25, t), t = √2/2, on the chamfer and on the base's corner cone at (1, 1, 0).
  PieceCertificate c = certificate("+-", CellStatus::touching);
  c.algebraic_point = at_sqrt2(
      {ints({50, 3}), ints({50, 4}), ints({0, 25})}, 50,
      {"1.084852813742385702928101323453", "1.113137084989847603904135097937", "0.707106781186547524400844362105"});
  c.tangency = std::array<std::size_t, 2>{0, 1};
  EXPECT_EQ(f.checker.piece_failure(piece, c), std::nullopt);
  // Off the generator by a rational step along the chamfer: off the cone, which the tangent plane supports,
  // so outside the base's P+.
  PieceCertificate off = c;
  off.algebraic_point->numerators[0] = ints({54, 3});  // x + 4/50, y - 3/50 stays on the chamfer plane
  off.algebraic_point->numerators[1] = ints({47, 4});
  off.algebraic_point->decimals = {"1.164852813742385702928101323453", "1.053137084989847603904135097937",
                                   "0.707106781186547524400844362105"};
  expect_failure(f.checker.piece_failure(piece, off),
                 "algebraic point is not in factor 0 (face " + std::to_string(f.base) + ", side +)");
  // One step back along the generator towards the apex stays on both: still a tangency, at a rational t.
  PieceCertificate rational = certificate("+-", CellStatus::touching);
  rational.point = Vec3q{1 + q(3, 50), 1 + q(4, 50), q(1, 2)};
  rational.tangency = std::array<std::size_t, 2>{1, 0};
  EXPECT_EQ(f.checker.piece_failure(piece, rational), std::nullopt);
  // The apex itself: the cone's gradient vanishes there, and the base's face plane is no tangency.
  rational.point = Vec3q{1, 1, 0};
  expect_failure(f.checker.piece_failure(piece, rational), "are not parallel");
}

// The corner tangency again, with z = α^3/4 = α/2: the point's equations (on the chamfer plane, on the
// cone) now hold at α = √2 only, not identically in α. With m = x^2 - 2 they are multiples of m; with the
// reducible m = (x^2 - 2)(x^2 + 2x - 15) they are not, and the checker's signs take the gcd/Sturm route
// (also on an interval from a rational 2^-150 below √2 to 2). The point moved off the cone still fails.
TEST(GraphCheckPieces, TangencyWhereTheEquationsHoldOnlyAtTheRoot) {
  Frustum f;
  const std::vector<Factor> piece{{f.base, '+'}, {f.chamfer, '-'}};
  for (const std::vector<Integer>& m : {ints({-2, 0, 1}), ints({30, -4, -17, 2, 1})}) {
    SCOPED_TRACE(m.size());
    PieceCertificate c = certificate("+-", CellStatus::touching);
    c.algebraic_point = at_sqrt2(
        {ints({100, 6}), ints({100, 8}), ints({0, 0, 0, 25})}, 100,
        {"1.084852813742385702928101323453", "1.113137084989847603904135097937", "0.707106781186547524400844362105"});
    c.algebraic_point->polynomial = m;
    c.tangency = std::array<std::size_t, 2>{0, 1};
    EXPECT_EQ(f.checker.piece_failure(piece, c), std::nullopt);
    PieceCertificate tight = c;
    Integer root = Integer(2) << 300;
    mpz_sqrt(root.get_mpz_t(), root.get_mpz_t());  // floor(√2 2^150)
    tight.algebraic_point->lower = Rational(root, Integer(1) << 150);
    tight.algebraic_point->lower.canonicalize();
    EXPECT_EQ(f.checker.piece_failure(piece, tight), std::nullopt);
    PieceCertificate off = c;
    off.algebraic_point->numerators[0] = ints({108, 6});  // x + 4/50, y - 3/50 stays on the chamfer plane
    off.algebraic_point->numerators[1] = ints({94, 8});
    off.algebraic_point->decimals = {"1.164852813742385702928101323453", "1.053137084989847603904135097937",
                                     "0.707106781186547524400844362105"};
    expect_failure(f.checker.piece_failure(piece, off),
                   "algebraic point is not in factor 0 (face " + std::to_string(f.base) + ", side +)");
  }
}

// ---------------------------------------------------------------- whole graphs

namespace {

// The graph of paper-a-14 at mu = 1/5 with PieceDecider's certificates: an interior cell
// keeps its interior piece's point as witness, an empty one lists all 16 pieces with their duals; empty
// links join empty cells sharing three faces, their 32 duals extend a cell piece's by w = 0.
struct CertifiedGraph {
  Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/paper-a-14.off");
  SwitchingGraph g;

  CertifiedGraph() {
    const Rational mu(1, 5);
    g.object = {"paper-a-14.off", p.faces.size(), geometry_hash(p)};
    g.mu = mu;
    g.method.name = "exact";
    g.combos = enumerate_combos(face_normals(p), mu);
    const PieceDecider decider(p, mu, DecisionMode::fast_then_algebraic);
    for (const Combo& combo : g.combos) {
      Cell cell;
      cell.status = CellStatus::empty;
      for (unsigned bits = 0; bits < 16 && cell.status == CellStatus::empty; ++bits) {
        std::vector<PieceFace> piece;
        std::string sides;
        for (unsigned k = 0; k < 4; ++k) {
          piece.push_back({combo[k], (bits >> k) & 1u ? Side::below : Side::above});
          sides += (bits >> k) & 1u ? '-' : '+';
        }
        const PieceDecision v = decider.decide(piece);
        if (v.status == PieceStatus::interior) {
          cell = Cell();
          cell.witness = v.point;
        } else {
          EXPECT_EQ(v.status, PieceStatus::empty);
          if (!v.certificate) {  // a constructor cannot ASSERT
            ADD_FAILURE() << "an empty piece without a certificate";
            continue;
          }
          PieceCertificate c{sides, CellStatus::empty, std::nullopt, std::nullopt, v.certificate->w, std::nullopt,
                             v.path};
          cell.pieces.push_back(c);
        }
      }
      g.cells[combo] = cell;
    }
    for (auto a = g.cells.begin(); a != g.cells.end(); ++a)
      for (auto b = std::next(a); b != g.cells.end(); ++b)
        if (a->second.status == CellStatus::empty && b->second.status == CellStatus::empty &&
            shares_three_faces(a->first, b->first))
          g.links[make_link_key(a->first, b->first)] = empty_link(a->first, b->first, a->second);
    update_counts(g);
  }

  // Each of the 32 pieces contains the piece of cell `a` with the same signs on a's faces.
  static Link empty_link(const Combo& a, const Combo& b, const Cell& cell_a) {
    const std::array<std::size_t, 5> faces = link_faces(make_link_key(a, b));
    Link link;
    link.status = CellStatus::empty;
    for (unsigned bits = 0; bits < 32; ++bits) {
      std::string sides, sub;
      for (unsigned k = 0; k < 5; ++k) {
        sides += (bits >> k) & 1u ? '-' : '+';
        if (std::find(a.begin(), a.end(), faces[k]) != a.end()) sub += sides.back();
      }
      const auto it = std::find_if(cell_a.pieces.begin(), cell_a.pieces.end(),
                                   [&](const PieceCertificate& c) { return c.sides == sub; });
      std::vector<Vec3q> w;
      for (unsigned k = 0, j = 0; k < 5; ++k)
        w.push_back(std::find(a.begin(), a.end(), faces[k]) != a.end() ? it->dual[j++] : Vec3q{});
      link.pieces.push_back({sides, CellStatus::empty, std::nullopt, std::nullopt, w, std::nullopt, PiecePath::fast});
    }
    return link;
  }

  Combo first(CellStatus status) const {
    for (const auto& [combo, cell] : g.cells)
      if (cell.status == status) return combo;
    ADD_FAILURE() << "no cell with status " << to_string(status);
    return {};
  }
};

const CertifiedGraph& certified() {
  static const CertifiedGraph graph;
  return graph;
}

// The check of the certified graph after one change.
std::optional<std::string> failure_after(const std::function<void(SwitchingGraph&)>& change,
                                         const GraphCheckOptions& options = {}) {
  SwitchingGraph g = certified().g;
  change(g);
  return check_switching_graph(certified().p, g, options).failure;
}

std::string combo_text(const Combo& c) {
  return "[" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + "," +
         std::to_string(c[3]) + "]";
}

std::size_t cell_index(const SwitchingGraph& g, const Combo& combo) {
  return static_cast<std::size_t>(std::distance(g.cells.begin(), g.cells.find(combo)));
}

}  // namespace

TEST(GraphCheck, CertifiedGraphPasses) {
  const CertifiedGraph& c = certified();
  const GraphCheckResult r = check_switching_graph(c.p, c.g, {true});
  EXPECT_EQ(r.failure, std::nullopt);
  EXPECT_EQ(r.cells, c.g.cells.size());
  EXPECT_EQ(r.links, c.g.links.size());
  EXPECT_GT(c.g.stats.at("cells_empty"), 0u);
  EXPECT_GT(c.g.stats.at("cells_interior"), 0u);
  EXPECT_GT(c.g.links.size(), 0u);
  EXPECT_EQ(r.certificates, 16 * c.g.stats.at("cells_empty") + 32 * c.g.links.size());
}

TEST(GraphCheck, CorruptionsFailWithTheirMessage) {
  const SwitchingGraph& g = certified().g;
  const Combo empty = certified().first(CellStatus::empty);
  const Combo interior = certified().first(CellStatus::interior);
  const std::string at_empty = "cells[" + std::to_string(cell_index(g, empty)) + "] " + combo_text(empty) + ": ";
  const std::string at_interior = "cells[" + std::to_string(cell_index(g, interior)) + "] " + combo_text(interior);

  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[empty].pieces[3].dual[1].x += 1; }),
                 at_empty + "piece " + g.cells.at(empty).pieces[3].sides + ": dual certificate: sum of w is not 0");
  expect_failure(
      failure_after([&](SwitchingGraph& h) { h.cells[empty].pieces.erase(h.cells[empty].pieces.begin() + 5); }),
      at_empty + "piece " + g.cells.at(empty).pieces[5].sides + " is missing (an empty cell lists all 16)");
  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[empty].pieces[0].status = CellStatus::touching; }),
                 at_empty + "piece " + g.cells.at(empty).pieces[0].sides + ": a touching piece needs a point");
  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[empty].status = CellStatus::interior; }),
                 at_empty + "an interior cell needs a witness");
  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[interior].status = CellStatus::empty; }),
                 at_interior + ": an empty cell has a witness");
  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[interior].witness->x += 100; }),
                 at_interior + ": the witness is not strictly inside the union volume of face ");
  expect_failure(failure_after([&](SwitchingGraph& h) { h.object.hash = "0000000000000000"; }),
                 "object.hash: 0000000000000000 is not the object's geometry hash " + geometry_hash(certified().p));
  const LinkKey link = g.links.begin()->first;
  const std::string at_link = "links[0] [" + combo_text(link.first) + "," + combo_text(link.second) + "]: ";
  expect_failure(failure_after([&](SwitchingGraph& h) { h.links.begin()->second.pieces.pop_back(); }),
                 at_link + "piece ----- is missing (an empty link lists all 32)");
  expect_failure(
      failure_after([&](SwitchingGraph& h) { h.links.begin()->second.pieces[7].dual[4].z = 1; }),
      at_link + "piece " + g.links.begin()->second.pieces[7].sides + ": dual certificate: sum of w is not 0");
  // A touching claim needs a non-empty piece; without certificates it passes only when not required.
  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[empty].status = CellStatus::touching; }),
                 at_empty + "a touching cell without a non-empty piece");
  EXPECT_EQ(failure_after([&](SwitchingGraph& h) { h.cells[empty].pieces.clear(); }), std::nullopt);
  expect_failure(failure_after([&](SwitchingGraph& h) { h.cells[empty].pieces.clear(); }, {true}),
                 at_empty + "an empty cell without certificates");
}

TEST(GraphCheck, TheComboListIsReDecided) {
  SwitchingGraph g = certified().g;
  GraphChecker checker(certified().p, g.mu);
  for (const Combo& c : g.combos) EXPECT_TRUE(checker.theta_positively_spans(c));
  // The first quadruple that is not a combo, slipped into the list.
  std::optional<Combo> other;
  for (std::size_t d = 3; d < certified().p.faces.size() && !other; ++d)
    if (!std::binary_search(g.combos.begin(), g.combos.end(), Combo{0, 1, 2, d})) other = Combo{0, 1, 2, d};
  ASSERT_TRUE(other);
  g.combos.insert(std::lower_bound(g.combos.begin(), g.combos.end(), *other), *other);
  const std::size_t index =
      static_cast<std::size_t>(std::find(g.combos.begin(), g.combos.end(), *other) - g.combos.begin());
  expect_failure(check_switching_graph(certified().p, g).failure,
                 "combos[" + std::to_string(index) + "] " + combo_text(*other) +
                     ": the normals do not theta-positively span R^3 at mu = 1/5");
}

// The checker's exact theta-spanning test (square-root sums) against core's enumeration (a different
// exact method) on every quadruple of bundled objects at several mu.
TEST(GraphCheck, ThetaSpanningAgreesWithTheEnumeration) {
  for (const char* name : {"paper-a-14", "truncated-octahedron", "rhombic-dodecahedron", "random-20"}) {
    const Polyhedron p = read_polyhedron(std::string(REGRASP_SOURCE_DIR) + "/data/objects/" + name + ".off");
    for (const Rational& mu : {q(1, 100), q(1, 5), q(3, 10), q(7, 20)}) {
      SCOPED_TRACE(std::string(name) + " mu = " + to_string(mu));
      const std::vector<Combo> combos = enumerate_combos(face_normals(p), mu, ComboMethod::brute_force);
      GraphChecker checker(p, mu);
      std::vector<Combo> found;
      const std::size_t n = p.faces.size();
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
          for (std::size_t c = b + 1; c < n; ++c)
            for (std::size_t d = c + 1; d < n; ++d)
              if (checker.theta_positively_spans({a, b, c, d})) found.push_back({a, b, c, d});
      EXPECT_EQ(found, combos);
    }
  }
}

TEST(GraphCheck, CellGeometry) {
  // A vertex list holding the witness as an algebraic point (coordinates w·D / D, α = √2) and a box
  // around it: valid. Then a box that misses it, a vertex far outside, and wrong decimals.
  SwitchingGraph g = certified().g;
  const Combo interior = certified().first(CellStatus::interior);
  Cell& cell = g.cells[interior];
  const Vec3q w = *cell.witness;
  const Integer d = w.x.get_den() * w.y.get_den() * w.z.get_den();
  AlgebraicPointData v;
  v.polynomial = {Integer(-2), Integer(0), Integer(1)};
  v.lower = 1;
  v.upper = 2;
  const std::array<const Rational*, 3> c{&w.x, &w.y, &w.z};
  CellGeometry geometry;
  for (std::size_t k = 0; k < 3; ++k) {
    v.numerators[k] = {Integer(*c[k] * d)};
    v.decimals[k] = to_string(*c[k]);  // exact rational text is within 1e-30
    geometry.box_min[k] = to_string(*c[k] - 1);
    geometry.box_max[k] = to_string(*c[k] + 1);
  }
  v.denominator = {d};
  geometry.vertices = {v};
  cell.geometry = geometry;
  const std::string at = "cells[" + std::to_string(cell_index(g, interior)) + "] " + combo_text(interior) + ": ";
  EXPECT_EQ(check_switching_graph(certified().p, g).failure, std::nullopt);

  SwitchingGraph small_box = g;
  small_box.cells[interior].geometry->box_max[1] = to_string(w.y - Rational(1, 1000));
  expect_failure(check_switching_graph(certified().p, small_box).failure, at + "geometry: the witness is outside the box");
  SwitchingGraph far = g;
  AlgebraicPointData& u = far.cells[interior].geometry->vertices[0];
  u.numerators[2] = {Integer((w.z + 1000) * d)};
  u.decimals[2] = to_string(w.z + 1000);
  expect_failure(check_switching_graph(certified().p, far).failure,
                 at + "geometry: vertex 0 is not in the union volume of face ");
  SwitchingGraph blurred = g;
  blurred.cells[interior].geometry->vertices[0].decimals[0] = to_string(w.x + Rational(1, 1000000));
  expect_failure(check_switching_graph(certified().p, blurred).failure,
                 at + "geometry: vertex 0: decimals[0] ");
}
