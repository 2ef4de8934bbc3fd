#include "graph/check/graph_check.h"

#include "core/geometry_hash.h"
#include "graph/check/integer_polynomial.h"
#include "graph/check/rational_polynomial.h"
#include "graph/check/square_root_sum.h"

#include <algorithm>
#include <array>
#include <set>
#include <sstream>

namespace regrasp {
namespace {

// The first failure, thrown to the top of the check (its message is one line).
struct Failure {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) { throw Failure{message}; }

// ---------------------------------------------------------------- numbers at an algebraic point

// The field Q(α) of one algebraic point: α isolated, and the common denominator D of its coordinates.
struct AlgebraicContext {
  IsolatedRoot root;
  IntegerPolynomial denominator;
  int denominator_sign = 0;
};

// p(α) / (s D(α)^e), s > 0 an integer: polynomial expressions in the coordinates of an algebraic point.
// Integer coefficients (no gcd per operation) and no reduction modulo m: the sign routine bounds p over
// α's interval, and tests divisibility by m only when the bound cannot decide.
// A value without context is a rational constant (e = 0).
class AlgebraicValue {
 public:
  AlgebraicValue() = default;
  AlgebraicValue(const Rational& c)  // NOLINT: implicit on purpose
      : p_(std::vector<Integer>{c.get_num()}), scale_(c.get_den()) {}
  AlgebraicValue(AlgebraicContext* context, IntegerPolynomial p, Integer scale, int e)
      : context_(context), p_(std::move(p)), scale_(std::move(scale)), e_(e) {}

  friend AlgebraicValue operator+(const AlgebraicValue& a, const AlgebraicValue& b) { return combine(a, b, 1); }
  friend AlgebraicValue operator-(const AlgebraicValue& a, const AlgebraicValue& b) { return combine(a, b, -1); }
  friend AlgebraicValue operator-(const AlgebraicValue& a) { return {a.context_, Integer(-1) * a.p_, a.scale_, a.e_}; }
  friend AlgebraicValue operator*(const AlgebraicValue& a, const AlgebraicValue& b) {
    return {a.context_ ? a.context_ : b.context_, a.p_ * b.p_, a.scale_ * b.scale_, a.e_ + b.e_};
  }

  int sign() const {
    if (!context_) return p_.is_zero() ? 0 : sgn(p_.coefficients()[0]);
    const int s = context_->root.sign(p_);
    return e_ % 2 == 1 ? s * context_->denominator_sign : s;
  }

 private:
  // p D^k.
  static IntegerPolynomial scaled(const AlgebraicContext* context, IntegerPolynomial p, int k) {
    for (int i = 0; i < k; ++i) p = p * context->denominator;
    return p;
  }
  // a ± b over the common s_a s_b D^max(e_a, e_b) (just s when both scales are s).
  static AlgebraicValue combine(const AlgebraicValue& a, const AlgebraicValue& b, int sign_of_b) {
    AlgebraicContext* context = a.context_ ? a.context_ : b.context_;
    const int e = std::max(a.e_, b.e_);
    IntegerPolynomial pa = scaled(context, a.p_, e - a.e_);
    IntegerPolynomial pb = scaled(context, b.p_, e - b.e_);
    Integer scale = a.scale_;
    if (a.scale_ != b.scale_) {
      pa = b.scale_ * pa;
      pb = a.scale_ * pb;
      scale *= b.scale_;
    }
    return {context, sign_of_b > 0 ? pa + pb : pa - pb, std::move(scale), e};
  }

  AlgebraicContext* context_ = nullptr;
  IntegerPolynomial p_;
  Integer scale_ = 1;
  int e_ = 0;
};

int sign_of(const Rational& q) { return sgn(q); }
int sign_of(const AlgebraicValue& v) { return v.sign(); }

template <class NT>
Vec3<NT> lift(const Vec3q& v) {
  return {NT(v.x), NT(v.y), NT(v.z)};
}

// An algebraic point verified to be what AlgebraicPointData says, with its coordinates in Q(α).
struct CheckedAlgebraicPoint {
  std::unique_ptr<AlgebraicContext> context;
  Vec3<AlgebraicValue> x;
};

CheckedAlgebraicPoint checked_point(const AlgebraicPointData& data, const std::string& what) {
  auto [root, why] = IsolatedRoot::make(RationalPolynomial::from_integers(data.polynomial), data.lower, data.upper);
  if (!root) fail(what + ": " + why);
  CheckedAlgebraicPoint p;
  p.context = std::make_unique<AlgebraicContext>(AlgebraicContext{std::move(*root), IntegerPolynomial(data.denominator), 0});
  AlgebraicContext* c = p.context.get();
  c->denominator_sign = c->root.sign(c->denominator);
  if (c->denominator_sign == 0) fail(what + ": the denominator vanishes at the root");
  const auto coordinate = [&](std::size_t k) { return AlgebraicValue(c, IntegerPolynomial(data.numerators[k]), 1, 1); };
  p.x = {coordinate(0), coordinate(1), coordinate(2)};
  // The decimals are for people, but the file claims them: each within 10^-30 of its coordinate.
  static const Rational kTolerance(Integer(1), Integer("1" + std::string(30, '0')));
  const std::array<const AlgebraicValue*, 3> xs{&p.x.x, &p.x.y, &p.x.z};
  for (std::size_t k = 0; k < 3; ++k) {
    const Rational d = *parse_rational(data.decimals[k]);  // the reader checked the text
    if (sign_of(*xs[k] - AlgebraicValue(d + kTolerance)) > 0 || sign_of(*xs[k] - AlgebraicValue(d - kTolerance)) < 0)
      fail(what + ": decimals[" + std::to_string(k) + "] " + data.decimals[k] +
           " is not within 1e-30 of the coordinate");
  }
  return p;
}

// ---------------------------------------------------------------- P+ and P- of a face (SPEC §3)

// A face as the checker needs it: corners, the internal normal N (minus Newell's vector, so it agrees
// with the corners' winding by construction), edges e_k = v_{k+1} - v_k and outward in-plane normals
// m_k = N x e_k.
struct FaceData {
  std::vector<Vec3q> corners, edges, outward;
  std::vector<Rational> edge_squared;
  Vec3q normal;
  Rational normal_squared;
};

FaceData face_data(const Polyhedron& p, std::size_t f) {
  FaceData d;
  for (std::size_t v : p.faces[f].vertices) d.corners.push_back(p.vertices[v]);
  const std::size_t n = d.corners.size();
  Vec3q newell;
  for (std::size_t k = 0; k < n; ++k) newell = newell + cross(d.corners[k], d.corners[(k + 1) % n]);
  d.normal = -newell;
  d.normal_squared = squared_length(d.normal);
  for (std::size_t k = 0; k < n; ++k) {
    d.edges.push_back(d.corners[(k + 1) % n] - d.corners[k]);
    d.edge_squared.push_back(squared_length(d.edges.back()));
    d.outward.push_back(cross(d.normal, d.edges.back()));
  }
  return d;
}

enum class Placement { inside, boundary, outside };  // interior, boundary, exterior of a closed set

// The nearest feature of edge segment k to pi(x): its start corner, its end corner or its interior.
enum class Feature { start, end, interior };

template <class NT>
Feature nearest_feature(const FaceData& f, std::size_t k, const Vec3<NT>& x) {
  if (sign_of(dot(x - lift<NT>(f.corners[k]), lift<NT>(f.edges[k]))) < 0) return Feature::start;
  if (sign_of(dot(lift<NT>(f.corners[(k + 1) % f.corners.size()]) - x, lift<NT>(f.edges[k]))) < 0) return Feature::end;
  return Feature::interior;
}

// With y = x - v (v the feature's corner or v_k), h' = y·N: a positive multiple of
// dist(pi(x), segment k)^2 - mu^2 h^2. Corner: |N|^2 |y|^2 - (1 + mu^2) h'^2 (as |pi(x) - v|^2 |N|^2 =
// |y|^2 |N|^2 - h'^2). Interior: (y·m_k)^2 - mu^2 |e_k|^2 h'^2 (the distance is y·m_k / |m_k|, and
// |m_k|^2 = |N|^2 |e_k|^2).
template <class NT>
NT segment_excess(const FaceData& f, std::size_t k, const Vec3<NT>& x, const NT& h, const Rational& mu2) {
  const Feature feature = nearest_feature(f, k, x);
  if (feature != Feature::interior) {
    const Vec3q& v = f.corners[feature == Feature::start ? k : (k + 1) % f.corners.size()];
    return NT(f.normal_squared) * squared_length(x - lift<NT>(v)) - NT(1 + mu2) * h * h;
  }
  const NT a = dot(x - lift<NT>(f.corners[k]), lift<NT>(f.outward[k]));
  return a * a - NT(mu2 * f.edge_squared[k]) * h * h;
}

template <class NT>
NT height(const FaceData& f, const Vec3<NT>& x) {
  return dot(x - lift<NT>(f.corners[0]), lift<NT>(f.normal));
}

// Whether pi(x) is in the closed polygon (strict: in its relative interior).
template <class NT>
bool projects_into_polygon(const FaceData& f, const Vec3<NT>& x, bool strict) {
  for (std::size_t k = 0; k < f.corners.size(); ++k) {
    const int s = sign_of(dot(x - lift<NT>(f.corners[k]), lift<NT>(f.outward[k])));
    if (s > 0 || (strict && s == 0)) return false;
  }
  return true;
}

// x against P^s = {s h >= 0, dist(pi(x), F)^2 |N|^2 <= mu^2 h'^2}. Its interior is where both hold
// strictly; for pi(x) outside F the distance is the least distance to an edge segment.
template <class NT>
Placement place(const FaceData& f, int s, const Vec3<NT>& x, const Rational& mu2) {
  const NT h = height(f, x);
  const int sh = s * sign_of(h);
  if (sh < 0) return Placement::outside;
  if (projects_into_polygon(f, x, false)) return sh == 0 ? Placement::boundary : Placement::inside;
  int least = 1;
  for (std::size_t k = 0; k < f.corners.size() && least >= 0; ++k)
    least = std::min(least, sign_of(segment_excess(f, k, x, h, mu2)));
  return least < 0 ? Placement::inside : least == 0 ? Placement::boundary : Placement::outside;
}

// The interior of U = P+ ∪ P-: the interiors of P± and the relative interior of F (on the plane every
// point near one of F's relative interior projects into F, so it is in U).
template <class NT>
bool strictly_inside_union(const FaceData& f, const Vec3<NT>& x, const Rational& mu2) {
  if (place(f, 1, x, mu2) == Placement::inside || place(f, -1, x, mu2) == Placement::inside) return true;
  return sign_of(height(f, x)) == 0 && projects_into_polygon(f, x, true);
}

template <class NT>
bool inside_closed_union(const FaceData& f, const Vec3<NT>& x, const Rational& mu2) {
  return place(f, 1, x, mu2) != Placement::outside || place(f, -1, x, mu2) != Placement::outside;
}

// An outward normal of P^s at x, a point on its boundary (the caller checked x in P^s): -sN on the face
// plane (P^s lies in s h >= 0); otherwise the gradient of the patch surface through x — the cone
// |N|^2|y|^2 - (1+mu^2)(y·N)^2 of the nearest corner, or the strip (y·m_k)^2 - mu^2|e_k|^2(y·N)^2 of
// the nearest edge. Both are positive multiples of the gradient of the convex dist(pi(x), F) - mu s h
// there, hence define supporting half-spaces of the convex P^s. Fails when x is interior.
template <class NT>
Vec3<NT> outward_normal(const FaceData& f, int s, const Vec3<NT>& x, const Rational& mu2, const std::string& what) {
  const Vec3<NT> n = lift<NT>(f.normal);
  const NT h = height(f, x);
  if (sign_of(h) == 0) return NT(Rational(-s)) * n;
  if (projects_into_polygon(f, x, false)) fail(what + " is inside the factor, not on its boundary");
  std::optional<std::size_t> on;
  for (std::size_t k = 0; k < f.corners.size(); ++k) {
    const int e = sign_of(segment_excess(f, k, x, h, mu2));
    if (e < 0) fail(what + " is inside the factor, not on its boundary");
    if (e == 0 && !on) on = k;
  }
  if (!on) fail(what + " is not in the factor");
  const std::size_t k = *on;
  const Feature feature = nearest_feature(f, k, x);
  if (feature != Feature::interior) {
    const Vec3q& v = f.corners[feature == Feature::start ? k : (k + 1) % f.corners.size()];
    return NT(f.normal_squared) * (x - lift<NT>(v)) - (NT(1 + mu2) * h) * n;
  }
  const NT a = dot(x - lift<NT>(f.corners[k]), lift<NT>(f.outward[k]));
  return a * lift<NT>(f.outward[k]) - (NT(mu2 * f.edge_squared[k]) * h) * n;
}

std::string combo_text(const Combo& c) {
  std::ostringstream s;
  s << '[' << c[0] << ',' << c[1] << ',' << c[2] << ',' << c[3] << ']';
  return s.str();
}

int side_sign(char side) { return side == '+' ? 1 : -1; }

}  // namespace

// ---------------------------------------------------------------- the checker of pieces

struct GraphChecker::Impl {
  Rational mu, mu2;
  std::vector<FaceData> faces;

  std::string factor_text(const std::vector<Factor>& factors, std::size_t i) const {
    return "factor " + std::to_string(i) + " (face " + std::to_string(factors[i].face) + ", side " + factors[i].side +
           ")";
  }

  // SPEC §3: sum w_i = 0, w_i in the polar cone of s_i K_i, sigma = sum_i max_{F_i} w_i·v.
  // Returns the sign of sigma; fails when a condition does not hold.
  int dual_sigma(const std::vector<Factor>& factors, const std::vector<Vec3q>& w, bool& some_nonzero) const {
    if (w.size() != factors.size())
      fail("dual certificate: " + std::to_string(w.size()) + " vectors for " + std::to_string(factors.size()) +
           " factors");
    Vec3q sum;
    for (const Vec3q& wi : w) sum = sum + wi;
    if (!(sum == Vec3q{})) fail("dual certificate: sum of w is not 0");
    Rational sigma = 0;
    some_nonzero = false;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const FaceData& f = faces[factors[i].face];
      const Rational wn = dot(w[i], f.normal);
      if (-side_sign(factors[i].side) * wn < 0)
        fail("dual certificate: w[" + std::to_string(i) + "] is not in the polar cone of " + factor_text(factors, i) +
             " (-s w·N < 0)");
      if ((1 + mu2) * wn * wn < mu2 * squared_length(w[i]) * f.normal_squared)
        fail("dual certificate: w[" + std::to_string(i) + "] is not in the polar cone of " + factor_text(factors, i) +
             " ((1+mu^2)(w·N)^2 < mu^2|w|^2|N|^2)");
      Rational best = dot(w[i], f.corners[0]);
      for (const Vec3q& v : f.corners) best = std::max(best, dot(w[i], v));
      sigma += best;
      some_nonzero = some_nonzero || !(w[i] == Vec3q{});
    }
    return sgn(sigma);
  }

  template <class NT>
  void point_in_every_factor(const std::vector<Factor>& factors, const Vec3<NT>& x, bool strict,
                             const std::string& what) const {
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const Placement p = place(faces[factors[i].face], side_sign(factors[i].side), x, mu2);
      if (p == Placement::outside || (strict && p != Placement::inside))
        fail(what + " is not " + (strict ? "strictly inside " : "in ") + factor_text(factors, i));
    }
  }

  // Two factors whose boundaries pass through x with opposite outward normals: their supporting
  // half-spaces at x meet in a plane, which therefore holds the piece (no interior).
  template <class NT>
  void tangency(const std::vector<Factor>& factors, const std::array<std::size_t, 2>& t, const Vec3<NT>& x) const {
    std::array<Vec3<NT>, 2> g;
    for (std::size_t k = 0; k < 2; ++k) {
      const Factor& f = factors[t[k]];
      g[k] = outward_normal(faces[f.face], side_sign(f.side), x, mu2,
                            "tangency: the point of " + factor_text(factors, t[k]));
    }
    const Vec3<NT> c = cross(g[0], g[1]);
    if (sign_of(c.x) != 0 || sign_of(c.y) != 0 || sign_of(c.z) != 0)
      fail("tangency: the outward normals of factors " + std::to_string(t[0]) + " and " + std::to_string(t[1]) +
           " are not parallel");
    if (sign_of(dot(g[0], g[1])) >= 0)
      fail("tangency: the outward normals of factors " + std::to_string(t[0]) + " and " + std::to_string(t[1]) +
           " are not opposite");
  }

  void piece(const std::vector<Factor>& factors, const PieceCertificate& c) const {
    std::string sides;
    for (const Factor& f : factors) sides += f.side;
    if (c.sides != sides) fail("sides '" + c.sides + "' do not match the factors " + sides);
    std::optional<CheckedAlgebraicPoint> algebraic;
    if (c.algebraic_point) algebraic = checked_point(*c.algebraic_point, "algebraic point");
    switch (c.status) {
      case CellStatus::interior: {
        if (!c.point) fail("an interior piece needs a point");
        if (c.algebraic_point || !c.dual.empty() || c.tangency)
          fail("an interior piece carries a proof of no interior or an algebraic point");
        point_in_every_factor(factors, *c.point, true, "point");
        return;
      }
      case CellStatus::empty: {
        if (c.point || c.algebraic_point || c.tangency) fail("an empty piece carries a point or a tangency");
        if (c.dual.empty()) fail("an empty piece needs a dual certificate");
        bool some_nonzero = false;
        if (dual_sigma(factors, c.dual, some_nonzero) >= 0) fail("dual certificate: sigma is not < 0");
        return;
      }
      case CellStatus::touching: {
        if (!c.point && !algebraic) fail("a touching piece needs a point or an algebraic point");
        if (c.point) point_in_every_factor(factors, *c.point, false, "point");
        if (algebraic) point_in_every_factor(factors, algebraic->x, false, "algebraic point");
        if (c.dual.empty() && !c.tangency) fail("a touching piece needs a dual certificate or a tangency");
        if (!c.dual.empty()) {
          bool some_nonzero = false;
          if (dual_sigma(factors, c.dual, some_nonzero) > 0) fail("dual certificate: sigma is > 0");
          if (!some_nonzero) fail("dual certificate: every w is 0");
        }
        if (c.tangency) {
          if (algebraic)
            tangency(factors, *c.tangency, algebraic->x);
          else
            tangency(factors, *c.tangency, *c.point);
        }
        return;
      }
    }
  }
};

GraphChecker::GraphChecker(const Polyhedron& polyhedron, const Rational& mu) : impl_(std::make_unique<Impl>()) {
  impl_->mu = mu;
  impl_->mu2 = mu * mu;
  for (std::size_t f = 0; f < polyhedron.faces.size(); ++f) impl_->faces.push_back(face_data(polyhedron, f));
}

GraphChecker::~GraphChecker() = default;

std::optional<std::string> GraphChecker::piece_failure(const std::vector<Factor>& factors,
                                                       const PieceCertificate& certificate) const {
  try {
    for (const Factor& f : factors)
      if (f.face >= impl_->faces.size() || (f.side != '+' && f.side != '-')) fail("a factor is not a face and side");
    impl_->piece(factors, certificate);
  } catch (const Failure& e) {
    return e.message;
  }
  return std::nullopt;
}

bool GraphChecker::strictly_inside_union(std::size_t face, const Vec3q& x) const {
  return regrasp::strictly_inside_union(impl_->faces.at(face), x, impl_->mu2);
}

bool GraphChecker::inside_closed_union(std::size_t face, const Vec3q& x) const {
  return regrasp::inside_closed_union(impl_->faces.at(face), x, impl_->mu2);
}

// SPEC §2 with unit normals u_j = N_j / L_j, L_j = sqrt(|N_j|^2): the N_j positively span (the
// cofactors of their one linear relation share a sign), and for every facet {a,b,c} the plane
// {x : g·x = 1} through u_a, u_b, u_c is at distance 1/|g| > sin theta = mu / sqrt(1 + mu^2), i.e.
// mu^2 |g|^2 < 1 + mu^2. With C_a = N_b x N_c (cyclically) and D = N_a·C_a, g = sum_j L_j C_j / D, so
// the test is mu^2 |sum_j L_j C_j|^2 - (1 + mu^2) D^2 < 0: a sum of products of square roots.
bool GraphChecker::theta_positively_spans(const Combo& combo) const {
  std::array<Vec3q, 4> n;
  for (std::size_t i = 0; i < 4; ++i) n[i] = impl_->faces.at(combo[i]).normal;
  const std::array<Rational, 4> lambda{determinant(n[1], n[2], n[3]), -determinant(n[0], n[2], n[3]),
                                       determinant(n[0], n[1], n[3]), -determinant(n[0], n[1], n[2])};
  for (const Rational& l : lambda)
    if (l == 0 || sgn(l) != sgn(lambda[0])) return false;
  const Rational& mu2 = impl_->mu2;
  for (std::size_t skip = 0; skip < 4; ++skip) {
    std::array<Vec3q, 3> m;
    for (std::size_t i = 0, j = 0; i < 4; ++i)
      if (i != skip) m[j++] = n[i];
    const std::array<Vec3q, 3> c{cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])};
    const Rational d = dot(m[0], c[0]);
    SquareRootSum s({squared_length(m[0]), squared_length(m[1]), squared_length(m[2])});
    Rational rational_part = -(1 + mu2) * d * d;
    for (unsigned j = 0; j < 3; ++j) {
      rational_part += mu2 * squared_length(m[j]) * squared_length(c[j]);
      for (unsigned k = j + 1; k < 3; ++k) s.add((1u << j) | (1u << k), 2 * mu2 * dot(c[j], c[k]));
    }
    s.add(0, rational_part);
    if (s.sign() >= 0) return false;
  }
  return true;
}

// ---------------------------------------------------------------- the whole graph

namespace {

class Run {
 public:
  Run(const Polyhedron& p, const SwitchingGraph& g, const GraphCheckOptions& options, GraphCheckResult& result)
      : p_(p), g_(g), options_(options), result_(result), checker_(p, g.mu) {
    auto side = g.method.parameters.find("side");
    // Outer faceted witnesses are inside the outer faceted volumes, a superset of the true ones.
    true_witnesses_ =
        !(g.method.name == "faceted" && side != g.method.parameters.end() &&
          std::holds_alternative<std::string>(side->second) && std::get<std::string>(side->second) == "outer");
  }

  void all() {
    object();
    for (std::size_t i = 0; i < g_.combos.size(); ++i)
      if (!checker_.theta_positively_spans(g_.combos[i]))
        fail("combos[" + std::to_string(i) + "] " + combo_text(g_.combos[i]) +
             ": the normals do not theta-positively span R^3 at mu = " + to_string(g_.mu));
    std::size_t i = 0;
    for (const auto& [combo, cell] : g_.cells) {
      const std::string where = "cells[" + std::to_string(i++) + "] " + combo_text(combo);
      std::vector<std::size_t> faces(combo.begin(), combo.end());
      item(where, faces, cell.status, cell.witness, cell.pieces);
      if (cell.geometry) geometry(where, faces, *cell.geometry, cell.witness);
      ++result_.cells;
    }
    i = 0;
    for (const auto& [key, link] : g_.links) {
      const std::string where =
          "links[" + std::to_string(i++) + "] [" + combo_text(key.first) + "," + combo_text(key.second) + "]";
      const std::array<std::size_t, 5> five = link_faces(key);
      item(where, std::vector<std::size_t>(five.begin(), five.end()), link.status, link.witness, link.pieces);
      ++result_.links;
    }
  }

 private:
  void object() {
    if (g_.object.faces != p_.faces.size())
      fail("object.faces: the graph is for " + std::to_string(g_.object.faces) + " faces, the object has " +
           std::to_string(p_.faces.size()));
    const std::string hash = geometry_hash(p_);
    if (g_.object.hash != hash)
      fail("object.hash: " + g_.object.hash + " is not the object's geometry hash " + hash +
           " (the graph belongs to another object)");
  }

  // A cell or link: its witness, then its pieces, complete as its status demands.
  void item(const std::string& where, const std::vector<std::size_t>& faces, CellStatus status,
            const std::optional<Vec3q>& witness, const std::vector<PieceCertificate>& pieces) {
    if (status == CellStatus::interior && !witness) fail(where + ": an interior " + noun(faces) + " needs a witness");
    if (status == CellStatus::empty && witness) fail(where + ": an empty " + noun(faces) + " has a witness");
    if (witness && true_witnesses_) {
      for (std::size_t f : faces) {
        const bool ok = status == CellStatus::interior ? checker_.strictly_inside_union(f, *witness)
                                                       : checker_.inside_closed_union(f, *witness);
        if (!ok)
          fail(where + ": the witness is not " + (status == CellStatus::interior ? "strictly inside" : "in") +
               " the union volume of face " + std::to_string(f));
      }
    }
    std::set<std::string> patterns;
    bool non_empty = false;
    for (const PieceCertificate& piece : pieces) {
      std::vector<GraphChecker::Factor> factors;
      for (std::size_t k = 0; k < faces.size(); ++k)
        factors.push_back({faces[k], k < piece.sides.size() ? piece.sides[k] : '?'});
      if (auto why = checker_.piece_failure(factors, piece)) fail(where + ": piece " + piece.sides + ": " + *why);
      patterns.insert(piece.sides);
      if (status != CellStatus::interior && piece.status == CellStatus::interior)
        fail(where + ": piece " + piece.sides + " is interior, but the " + noun(faces) + " is " + to_string(status));
      non_empty = non_empty || piece.status != CellStatus::empty;
      ++result_.certificates;
    }
    if (status == CellStatus::interior) return;
    if (pieces.empty()) {
      if (options_.require_certificates) fail(where + ": " + described(status, faces) + " without certificates");
      return;
    }
    // Every sign pattern must be proven: an empty or touching status is a claim about all of them.
    for (std::size_t bits = 0; bits < (std::size_t{1} << faces.size()); ++bits) {
      std::string sides;
      for (std::size_t k = 0; k < faces.size(); ++k) sides += (bits >> k) & 1u ? '-' : '+';
      if (!patterns.count(sides))
        fail(where + ": piece " + sides + " is missing (" + described(status, faces) + " lists all " +
             std::to_string(std::size_t{1} << faces.size()) + ")");
    }
    if (status == CellStatus::touching && !non_empty)
      fail(where + ": a touching " + noun(faces) + " without a non-empty piece");
    if (status == CellStatus::empty && non_empty) fail(where + ": an empty " + noun(faces) + " with a non-empty piece");
  }

  static std::string noun(const std::vector<std::size_t>& faces) { return faces.size() == 4 ? "cell" : "link"; }
  // "an empty cell", "a touching link", ...
  static std::string described(CellStatus status, const std::vector<std::size_t>& faces) {
    return std::string(status == CellStatus::touching ? "a " : "an ") + to_string(status) + " " + noun(faces);
  }

  // Every vertex lies in the closed cell and in the box; so does the witness.
  void geometry(const std::string& where, const std::vector<std::size_t>& faces, const CellGeometry& geometry,
                const std::optional<Vec3q>& witness) {
    std::array<Rational, 3> lo, hi;
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = *parse_rational(geometry.box_min[k]);
      hi[k] = *parse_rational(geometry.box_max[k]);
      if (lo[k] > hi[k]) fail(where + ": geometry: box_min[" + std::to_string(k) + "] > box_max");
    }
    const Rational mu2 = g_.mu * g_.mu;
    const auto in_box = [&](const auto& x) {
      const std::array<const std::decay_t<decltype(x.x)>*, 3> c{&x.x, &x.y, &x.z};
      for (std::size_t k = 0; k < 3; ++k)
        if (sign_of(*c[k] - lo[k]) < 0 || sign_of(*c[k] - hi[k]) > 0) return false;
      return true;
    };
    if (witness && !in_box(*witness)) fail(where + ": geometry: the witness is outside the box");
    std::vector<FaceData> data;
    for (std::size_t f : faces) data.push_back(face_data(p_, f));
    for (std::size_t v = 0; v < geometry.vertices.size(); ++v) {
      const std::string what = where + ": geometry: vertex " + std::to_string(v);
      CheckedAlgebraicPoint point = checked_point(geometry.vertices[v], what);
      for (std::size_t k = 0; k < faces.size(); ++k)
        if (!inside_closed_union(data[k], point.x, mu2))
          fail(what + " is not in the union volume of face " + std::to_string(faces[k]));
      if (!in_box(point.x)) fail(what + " is outside the box");
    }
  }

  const Polyhedron& p_;
  const SwitchingGraph& g_;
  const GraphCheckOptions& options_;
  GraphCheckResult& result_;
  GraphChecker checker_;
  bool true_witnesses_ = true;
};

}  // namespace

GraphCheckResult check_switching_graph(const Polyhedron& polyhedron, const SwitchingGraph& graph,
                                       const GraphCheckOptions& options) {
  GraphCheckResult result;
  try {
    Run(polyhedron, graph, options, result).all();
  } catch (const Failure& e) {
    result.failure = e.message;
  }
  return result;
}

}  // namespace regrasp
