// theta-positive spanning: analytic cases, exact boundary cases, the filter against the exact path,
// the exact path against MPFR at 4000 bits, and the certified bounds of core/spanning_margin.h.
#include "core/theta_spanning.h"

#include "core/errors.h"
#include "core/random_polyhedron.h"
#include "core/rigid_motion.h"
#include "core/spanning_margin.h"
#include "tests/support/spanning_test_support.h"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <optional>

namespace regrasp {
namespace {

using testing::boundary_at_one_third;
using testing::boundary_at_seven_twentyfourths;
using testing::random_normals;
using testing::regular_tetrahedron;

using Quad = std::array<Vec3q, 4>;

bool filtered(const Quad& n, const Rational& mu) {
  return ThetaSpanning(std::vector<Vec3q>(n.begin(), n.end()), mu)(0, 1, 2, 3);
}

// Both paths must give `expected`, also for every positive rescaling and permutation of the normals.
void expect_spans(const Quad& n, const Rational& mu, bool expected) {
  EXPECT_EQ(theta_positively_spans(n, mu), expected);
  EXPECT_EQ(filtered(n, mu), expected);
  Quad shuffled{Rational(3) * n[2], n[0], Rational(7, 2) * n[3], Rational(11) * n[1]};
  EXPECT_EQ(theta_positively_spans(shuffled, mu), expected);
  EXPECT_EQ(filtered(shuffled, mu), expected);
}

TEST(PositivelySpans, AnalyticCases) {
  EXPECT_TRUE(positively_spans({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, -1}));
  EXPECT_FALSE(positively_spans({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, -1, 0}));  // all in z >= 0
  EXPECT_FALSE(positively_spans({1, 0, 0}, {0, 1, 0}, {-1, -1, 0}, {0, 0, -1}));  // three coplanar
  EXPECT_FALSE(positively_spans({1, 0, 0}, {1, 0, 0}, {0, 1, 1}, {-1, -1, -1}));  // repeated
  auto t = regular_tetrahedron();
  EXPECT_TRUE(positively_spans(t[0], t[1], t[2], t[3]));
  EXPECT_FALSE(positively_spans(t[0], t[1], t[2], -t[3]));
}

// Facet distance 1/3: spans iff sin theta < 1/3 iff mu^2 < 1/8; (35/99)^2 < 1/8 < (99/280)^2.
TEST(ThetaSpanning, RegularTetrahedronSpansIffMuBelowOneOverTwoRootTwo) {
  expect_spans(regular_tetrahedron(), Rational(35, 99), true);
  expect_spans(regular_tetrahedron(), Rational(99, 280), false);
  expect_spans(regular_tetrahedron(), Rational(1, 5), true);
  expect_spans(regular_tetrahedron(), Rational(0), true);
}

void expect_boundary(const Quad& n, const Rational& mu_star) {
  expect_spans(n, mu_star, false);  // exactly on the boundary: not spanning
  expect_spans(n, mu_star * Rational(999999, 1000000), true);
  expect_spans(n, mu_star * Rational(1000001, 1000000), false);
  expect_spans(n, mu_star - Rational(1, 1000000), true);
  expect_spans(n, mu_star + Rational(1, 1000000), false);
}

TEST(ThetaSpanning, ExactBoundaryIsNotSpanning) {
  {
    SCOPED_TRACE("sigma = 7/25");
    expect_boundary(boundary_at_seven_twentyfourths(), Rational(7, 24));
  }
  {
    SCOPED_TRACE("sigma = 1/sqrt(10)");
    expect_boundary(boundary_at_one_third(), Rational(1, 3));
  }
}

// An exact rotation keeps rational unit vectors rational, so the boundary cases stay exact ties
// in general position (no normal on an axis any more).
TEST(ThetaSpanning, ExactBoundaryIsNotSpanningAfterRotations) {
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 20; ++trial) {
    Matrix3q r = random_rotation(engine);
    SCOPED_TRACE(trial);
    Quad a = boundary_at_seven_twentyfourths(), b = boundary_at_one_third();
    for (auto& v : a) v = r * v;
    for (auto& v : b) v = r * v;
    expect_boundary(a, Rational(7, 24));
    expect_boundary(b, Rational(1, 3));
  }
}

TEST(ThetaSpanning, NothingSpansFromOneOverTwoRootTwo) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    auto n = random_normals(rng, 4, 6);
    Quad q{n[0], n[1], n[2], n[3]};
    SCOPED_TRACE(trial);
    EXPECT_FALSE(theta_positively_spans(q, Rational(99, 280)));
    EXPECT_FALSE(filtered(q, Rational(99, 280)));
    EXPECT_FALSE(filtered(q, Rational(1, 2)));
  }
}

TEST(ThetaSpanning, BadInputIsAnError) {
  EXPECT_THROW(ThetaSpanning({{1, 0, 0}, {0, 0, 0}}, Rational(1, 5)), InputError);
  EXPECT_THROW(ThetaSpanning({{1, 0, 0}}, Rational(-1, 5)), InputError);
}

// A real number in MPFR at the default precision set by the test.
struct Real {
  mpfr_t x;
  Real() { mpfr_init(x); }
  explicit Real(const Rational& q) : Real() { mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN); }
  Real(const Real&) = delete;
  ~Real() { mpfr_clear(x); }
};

constexpr mpfr_prec_t kBits = 4000;

// Sign of S = mu^2 |sum_j L_j C_j|^2 - (1 + mu^2) D^2 (negative iff the facet is farther than
// sin theta) from MPFR's square roots; nullopt when |S| is too small for kBits to be sure.
std::optional<int> mpfr_facet_sign(const Vec3q& a, const Vec3q& b, const Vec3q& c, const Rational& mu) {
  std::array<Vec3q, 3> cof{cross(b, c), cross(c, a), cross(a, b)};
  std::array<const Vec3q*, 3> n{&a, &b, &c};
  Rational d = dot(a, cof[0]);
  Real w2, term, length, scale;
  mpfr_set_zero(w2.x, 1);
  for (Rational Vec3q::*coord : {&Vec3q::x, &Vec3q::y, &Vec3q::z}) {
    Real w;
    mpfr_set_zero(w.x, 1);
    for (int j = 0; j < 3; ++j) {
      Real p(squared_length(*n[j]));
      mpfr_sqrt(length.x, p.x, MPFR_RNDN);
      Real cj(cof[j].*coord);
      mpfr_mul(term.x, length.x, cj.x, MPFR_RNDN);
      mpfr_add(w.x, w.x, term.x, MPFR_RNDN);
    }
    mpfr_mul(term.x, w.x, w.x, MPFR_RNDN);
    mpfr_add(w2.x, w2.x, term.x, MPFR_RNDN);
  }
  Real mu2(mu * mu), rhs(Rational((1 + mu * mu) * d * d)), s;
  mpfr_mul(s.x, mu2.x, w2.x, MPFR_RNDN);
  mpfr_add(scale.x, s.x, rhs.x, MPFR_RNDN);
  mpfr_sub(s.x, s.x, rhs.x, MPFR_RNDN);
  // The rounding errors are a few units in 2^-kBits of the terms; demand a margin far above them.
  mpfr_mul_2si(scale.x, scale.x, -static_cast<long>(kBits) + 100, MPFR_RNDN);
  if (mpfr_cmpabs(s.x, scale.x) <= 0) return std::nullopt;
  return mpfr_sgn(s.x);
}

std::optional<bool> mpfr_theta_spans(const Quad& n, const Rational& mu) {
  if (!positively_spans(n[0], n[1], n[2], n[3])) return false;
  bool undecided = false;
  for (auto [a, b, c] : {std::array{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}) {
    auto s = mpfr_facet_sign(n[a], n[b], n[c], mu);
    if (!s) undecided = true;
    else if (*s >= 0) return false;
  }
  if (undecided) return std::nullopt;
  return true;
}

// mu* = tan(asin sigma) of a spanning quadruple rounded to `bits` bits (MPFR at kBits), as a rational.
Rational near_boundary_mu(const Quad& n, mpfr_prec_t bits) {
  Real sigma, facet, t, w2, length;
  mpfr_set_inf(sigma.x, 1);
  for (auto [a, b, c] : {std::array{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}) {
    const Vec3q *pa = &n[a], *pb = &n[b], *pc = &n[c];
    std::array<Vec3q, 3> cof{cross(*pb, *pc), cross(*pc, *pa), cross(*pa, *pb)};
    std::array<const Vec3q*, 3> nn{pa, pb, pc};
    mpfr_set_zero(w2.x, 1);
    for (Rational Vec3q::*coord : {&Vec3q::x, &Vec3q::y, &Vec3q::z}) {
      Real w;
      mpfr_set_zero(w.x, 1);
      for (int j = 0; j < 3; ++j) {
        Real p(squared_length(*nn[j])), cj(cof[j].*coord);
        mpfr_sqrt(length.x, p.x, MPFR_RNDN);
        mpfr_fma(w.x, length.x, cj.x, w.x, MPFR_RNDN);
      }
      mpfr_fma(w2.x, w.x, w.x, w2.x, MPFR_RNDN);
    }
    Real d(Rational(abs(dot(*pa, cof[0]))));
    mpfr_sqrt(t.x, w2.x, MPFR_RNDN);
    mpfr_div(facet.x, d.x, t.x, MPFR_RNDN);
    mpfr_min(sigma.x, sigma.x, facet.x, MPFR_RNDN);
  }
  // mu* = sigma / sqrt(1 - sigma^2)
  mpfr_sqr(t.x, sigma.x, MPFR_RNDN);
  mpfr_ui_sub(t.x, 1, t.x, MPFR_RNDN);
  mpfr_sqrt(t.x, t.x, MPFR_RNDN);
  mpfr_div(t.x, sigma.x, t.x, MPFR_RNDN);
  mpfr_prec_round(t.x, bits, MPFR_RNDN);
  Rational mu;
  mpfr_get_q(mu.get_mpq_t(), t.x);
  return mu;
}

// Random integer quadruples with mu within 2^-1000 of their boundary: the filter cannot decide,
// the exact algebraic path must, and MPFR at 4000 bits says what is true.
TEST(ThetaSpanning, ExactPathAgreesWithMpfrNearTheBoundary) {
  mpfr_set_default_prec(kBits);
  std::mt19937 rng(5);
  int checked = 0;
  for (int trial = 0; checked < 300 && trial < 100000; ++trial) {
    auto v = random_normals(rng, 4, 40);
    Quad n{v[0], v[1], v[2], v[3]};
    if (!positively_spans(n[0], n[1], n[2], n[3])) continue;
    Rational mu = near_boundary_mu(n, 1000);
    const Rational step = Rational(1) >> 900;
    for (const Rational& m : {mu, Rational(mu - step), Rational(mu + step)}) {
      SCOPED_TRACE(trial);
      std::optional<bool> truth = mpfr_theta_spans(n, m);
      ASSERT_TRUE(truth.has_value());
      EXPECT_EQ(theta_positively_spans(n, m), *truth);
      EXPECT_EQ(filtered(n, m), *truth);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(ThetaSpanning, ExactPathAgreesWithMpfrOnRandomInput) {
  mpfr_set_default_prec(kBits);
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> numerator(0, 400);
  for (int trial = 0; trial < 500; ++trial) {
    auto v = random_normals(rng, 4, 1000);
    Quad n{v[0], v[1], v[2], v[3]};
    Rational mu(numerator(rng), 1000);
    mu.canonicalize();
    SCOPED_TRACE(trial);
    std::optional<bool> truth = mpfr_theta_spans(n, mu);
    if (!truth) continue;  // a coincidental tie: the constructed ones are tested above
    EXPECT_EQ(theta_positively_spans(n, mu), *truth);
  }
}

// The same body for the filter and the exact path, on thousands of random quadruples, with mu
// both random and placed at the quadruple's own boundary (where the filter must defer).
TEST(ThetaSpanning, FilterAgreesWithExactPath) {
  mpfr_set_default_prec(kBits);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> numerator(0, 360);
  int near_boundary = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    auto v = random_normals(rng, 4, trial % 2 ? 3 : 100000);
    Quad n{v[0], v[1], v[2], v[3]};
    std::vector<Rational> mus{Rational(numerator(rng), 1000)};
    mus[0].canonicalize();
    if (positively_spans(n[0], n[1], n[2], n[3])) {
      mus.push_back(near_boundary_mu(n, 60));  // within 2^-60 of the boundary: the filter defers
      ++near_boundary;
    }
    for (const Rational& mu : mus) {
      SCOPED_TRACE(trial);
      EXPECT_EQ(filtered(n, mu), theta_positively_spans(n, mu));
    }
  }
  EXPECT_GT(near_boundary, 500);  // about 1 in 25 random quadruples spans
}

TEST(SpanningMargin, FacetDistanceBoundsContainTheKnownValue) {
  RationalBounds t = facet_distance_bounds(regular_tetrahedron());
  EXPECT_LE(t.lo, Rational(1, 3));
  EXPECT_GE(t.hi, Rational(1, 3));
  EXPECT_LT(t.hi - t.lo, Rational(1, 1000000000000));
  RationalBounds b = facet_distance_bounds(boundary_at_seven_twentyfourths());
  EXPECT_LE(b.lo, Rational(7, 25));
  EXPECT_GE(b.hi, Rational(7, 25));
  EXPECT_LT(b.hi - b.lo, Rational(1, 1000000000000));
  // sigma = 1/sqrt(10): lo^2 <= 1/10 <= hi^2.
  RationalBounds c = facet_distance_bounds(boundary_at_one_third());
  EXPECT_LE(c.lo * c.lo, Rational(1, 10));
  EXPECT_GE(c.hi * c.hi, Rational(1, 10));
  EXPECT_THROW(facet_distance_bounds({{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}}),
               std::invalid_argument);
}

// sigma - sin theta > 0 exactly when theta-spanning: the bounds must be consistent with the predicate.
TEST(SpanningMargin, BoundsAreConsistentWithThePredicate) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 1000; ++trial) {
    auto v = random_normals(rng, 4, 50);
    Quad n{v[0], v[1], v[2], v[3]};
    if (!positively_spans(n[0], n[1], n[2], n[3])) continue;
    RationalBounds s = facet_distance_bounds(n);
    SCOPED_TRACE(trial);
    ASSERT_GT(s.lo, 0);
    ASSERT_LT(s.hi, Rational(1, 3) + Rational(1, 1000000000));
    // sin(atan x) < x, so mu = lo gives sin theta < sigma; and for h <= 1/3,
    // (1 + h^2)^2 (1 - h^2) >= 1 gives sin(atan(h (1 + h^2))) >= h >= sigma.
    EXPECT_TRUE(theta_positively_spans(n, s.lo));
    EXPECT_FALSE(theta_positively_spans(n, Rational(s.hi * (1 + s.hi * s.hi))));
  }
}

TEST(SpanningMargin, LargestMu) {
  // The octahedron's normals contain two regular tetrahedra: mu* = 1/(2 sqrt 2), mu*^2 = 1/8.
  std::vector<Vec3q> octahedron;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) octahedron.push_back({x, y, z});
  auto m = largest_mu_bounds(octahedron);
  ASSERT_TRUE(m.has_value());
  EXPECT_LE(m->lo * m->lo, Rational(1, 8));
  EXPECT_GE(m->hi * m->hi, Rational(1, 8));
  EXPECT_LT(m->hi - m->lo, Rational(1, 1000000000000));
  // The boundary quadruple alone: mu* = 7/24.
  Quad b = boundary_at_seven_twentyfourths();
  auto mb = largest_mu_bounds({b.begin(), b.end()});
  ASSERT_TRUE(mb.has_value());
  EXPECT_LE(mb->lo, Rational(7, 24));
  EXPECT_GE(mb->hi, Rational(7, 24));
  // A cube's six normals never positively span (any four leave a coordinate sign unused).
  std::vector<Vec3q> cube{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  EXPECT_FALSE(largest_mu_bounds(cube).has_value());
}

}  // namespace
}  // namespace regrasp
