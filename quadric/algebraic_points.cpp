// Resultant elimination (CGAL Polynomial), root isolation and signs at algebraic reals
// (CGAL Algebraic_kernel_d_1 over GMP with MPFI): the only translation unit with these headers.
#include "quadric/algebraic_points.h"

#include "core/precondition.h"
#include "core/rational_math.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Polynomial.h>
#include <CGAL/Polynomial_traits_d.h>
#include <mpfi.h>

#include <algorithm>
#include <iterator>
#include <utility>
#include <vector>

namespace regrasp {
namespace {

using Z = CGAL::Gmpz;
using Poly1 = CGAL::Polynomial<Z>;      // in x
using Poly2 = CGAL::Polynomial<Poly1>;  // in x, y (outermost y)
using Poly3 = CGAL::Polynomial<Poly2>;  // in x, y, z (outermost z)
using AK = CGAL::Algebraic_kernel_d_1<Z>;
using Real = AK::Algebraic_real_1;

Z to_gmpz(const Integer& n) { return Z(n.get_mpz_t()); }

// The coefficients of q in one list: A (row-major), b, c.
std::vector<Rational> coefficients(const Quadric& q) {
  std::vector<Rational> v;
  for (const auto& row : q.A)
    for (const Rational& a : row) v.push_back(a);
  v.insert(v.end(), {q.b.x, q.b.y, q.b.z, q.c});
  return v;
}

// ---- Quadrics as integer polynomials in generic coordinates -------------------------------------------

// x = M x' with M = [[1,p,q],[0,1,r],[0,0,1]]: unimodular, so x' = M⁻¹x, and x' (the coordinate whose
// roots are isolated) is the generic linear form x − p y + (pr − q) z of the original coordinates.
struct Shear {
  int p, q, r;
  Mat3q matrix() const { return {{{1, p, q}, {0, 1, r}, {0, 0, 1}}}; }
};
// A fixed sequence keeps results deterministic; the next shear is tried when a projection is degenerate.
constexpr Shear kShears[] = {{3, -5, 2}, {-7, 4, 11}, {5, 13, -6}, {-11, -9, 7}, {17, 19, -23}, {29, -31, 37}};

Quadric transformed(const Quadric& q, const Mat3q& M) {
  Quadric r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) r.A[i][j] += M[k][i] * q.A[k][l] * M[l][j];
  r.b = {M[0][0] * q.b.x + M[1][0] * q.b.y + M[2][0] * q.b.z, M[0][1] * q.b.x + M[1][1] * q.b.y + M[2][1] * q.b.z,
         M[0][2] * q.b.x + M[1][2] * q.b.y + M[2][2] * q.b.z};
  r.c = q.c;
  return r;
}

bool is_constant(const Quadric& q) { return q.is_affine() && sgn(q.b.x) == 0 && sgn(q.b.y) == 0 && sgn(q.b.z) == 0; }

// The z-degree equals the total degree: the leading coefficient in z is a non-zero constant, so the
// resultant in z keeps every solution and adds none at infinity.
bool monic_in_z(const Quadric& q) { return q.is_affine() ? sgn(q.b.z) != 0 : sgn(q.A[2][2]) != 0; }

Poly3 to_poly3(const Quadric& q) {
  const Integer scale = common_denominator(coefficients(q));
  auto coef = [&](const Rational& a) {
    const Rational s = a * scale;
    return Poly3(Poly2(Poly1(to_gmpz(s.get_num()))));
  };
  const Poly3 v[3] = {Poly3(Poly2(Poly1(Z(0), Z(1)))), Poly3(Poly2(Poly1(0), Poly1(1))), Poly3(Poly2(0), Poly2(1))};
  const Rational b[3] = {q.b.x, q.b.y, q.b.z};
  Poly3 f = coef(q.c);
  for (int i = 0; i < 3; ++i) {
    f += coef(b[i]) * v[i];
    f += coef(q.A[i][i]) * v[i] * v[i];
    for (int j = i + 1; j < 3; ++j) f += coef(2 * q.A[i][j]) * v[i] * v[j];
  }
  return f;
}

// The y-leading coefficient of a bivariate polynomial is a non-zero constant.
bool monic_in_y(const Poly2& f) {
  return CGAL::Polynomial_traits_d<Poly2>::Total_degree()(f) == f.degree() && f[f.degree()].degree() == 0;
}

// ---- Interval evaluation (MPFI): a certified filter for signs, and enclosures of coordinates -----------

// An MPFI interval that frees itself.
class Interval {
 public:
  explicit Interval(mpfr_prec_t bits) { mpfi_init2(v_, bits); }
  ~Interval() { mpfi_clear(v_); }
  Interval(const Interval&) = delete;
  Interval& operator=(const Interval&) = delete;
  mpfi_ptr get() { return v_; }
  mpfi_srcptr get() const { return v_; }
  Rational left() const { return endpoint(mpfi_get_left); }
  Rational right() const { return endpoint(mpfi_get_right); }

 private:
  template <class Get>
  Rational endpoint(Get get) const {
    mpfr_t e;
    mpfr_init2(e, mpfi_get_prec(v_));
    get(e, v_);
    Rational q;
    mpfr_get_q(q.get_mpq_t(), e);
    mpfr_clear(e);
    return q;
  }
  mpfi_t v_;
};

// f(t) enclosed for every t in `t` (Horner's scheme, outward rounding).
void evaluate(const Poly1& f, const Interval& t, Interval& out) {
  Interval c(mpfi_get_prec(out.get()));
  mpfi_set_z(out.get(), f[f.degree()].mpz());
  for (int k = f.degree() - 1; k >= 0; --k) {
    mpfi_mul(out.get(), out.get(), t.get());
    mpfi_set_z(c.get(), f[k].mpz());
    mpfi_add(out.get(), out.get(), c.get());
  }
}

// α's isolating interval refined to width ≤ 2^-bits, as an MPFI interval of `bits` + 64 bits.
void enclose_root(const Real& alpha, int bits, Interval& t) {
  const auto [lo, hi] = AK().approximate_absolute_1_object()(alpha, bits);
  mpfi_interv_q(t.get(), lo.mpq(), hi.mpq());
}

// ---- Arithmetic modulo the square-free polynomial m of the roots ---------------------------------------

// Every polynomial used at a root α of m is replaced by a pseudo-remainder mod m. A family whose ratios
// matter (numerators and their denominator) is reduced jointly: all members are multiplied by one
// lc(m)^E, E even, and divided by one positive integer, so ratios and signs at α are unchanged.
class Modulus {
 public:
  explicit Modulus(Poly1 m) : m_(std::move(m)) {}
  const Poly1& polynomial() const { return m_; }

  void reduce_jointly(std::vector<Poly1*> family) const {
    std::vector<int> e(family.size(), 0);
    int E = 0;
    for (std::size_t i = 0; i < family.size(); ++i) {
      Poly1 q, r;
      Z d;
      Poly1::pseudo_division(*family[i], m_, q, r, d);  // d·f = q·m + r, d = lc(m)^e
      e[i] = family[i]->degree() >= m_.degree() ? family[i]->degree() - m_.degree() + 1 : 0;
      *family[i] = r;
      E = std::max(E, e[i]);
    }
    E += E % 2;
    Z g(0);
    for (std::size_t i = 0; i < family.size(); ++i) {
      if (E > e[i]) *family[i] *= CGAL::ipower(m_.lcoeff(), E - e[i]);
      if (!CGAL::is_zero(*family[i])) g = CGAL::gcd(g, family[i]->content());
    }
    if (g > 1)
      for (Poly1* p : family) *p /= g;
  }

  // sign(f(α)) for a root α of m: zero at once when m divides f, then an interval filter at growing
  // precision, then the kernel's exact test (a gcd with m) for the zeros the filter cannot see.
  CGAL::Sign sign_at(const Poly1& f, const Real& alpha) const {
    Poly1 q, r;
    Z d;
    Poly1::pseudo_division(f, m_, q, r, d);  // sign(r(α)) = sign(d)·sign(f(α))
    if (CGAL::is_zero(r)) return CGAL::ZERO;
    r /= r.content();
    for (int bits : {64, 256, 1024}) {
      Interval t(bits + 64), v(bits + 64);
      enclose_root(alpha, bits, t);
      evaluate(r, t, v);
      if (mpfi_is_strictly_pos(v.get())) return CGAL::sign(d);
      if (mpfi_is_strictly_neg(v.get())) return -CGAL::sign(d);
    }
    return CGAL::sign(d) * AK().sign_at_1_object()(r, alpha);
  }

  bool is_zero_at(const Poly1& f, const Real& alpha) const { return sign_at(f, alpha) == CGAL::ZERO; }

 private:
  Poly1 m_;
};

}  // namespace

// ---- The point -----------------------------------------------------------------------------------------

struct AlgebraicPoint::Rep {
  Real alpha;
  std::shared_ptr<const Modulus> modulus;  // m, with m(α) = 0, shared by the points of one solve
  std::array<Poly1, 3> numerator;          // coordinate i = numerator[i](α) / denominator(α)
  Poly1 denominator;                       // D(α) ≠ 0
};

AlgebraicPoint::AlgebraicPoint(std::shared_ptr<const Rep> rep) : rep_(std::move(rep)) {}

namespace {

// Encloses the coordinates N_i(α)/D(α) at `bits` of precision; false when D's enclosure holds 0.
bool enclose_coordinates(const AlgebraicPoint::Rep& rep, int bits, Interval* X[3]) {
  Interval t(bits + 64), d(bits + 64);
  enclose_root(rep.alpha, bits, t);
  evaluate(rep.denominator, t, d);
  if (mpfi_has_zero(d.get())) return false;
  for (int i = 0; i < 3; ++i) {
    evaluate(rep.numerator[i], t, *X[i]);
    mpfi_div(X[i]->get(), X[i]->get(), d.get());
  }
  return true;
}

// q over the box X.
void evaluate(const Quadric& q, Interval* X[3], Interval& out) {
  Interval term(mpfi_get_prec(out.get())), coef(mpfi_get_prec(out.get()));
  const Rational b[3] = {q.b.x, q.b.y, q.b.z};
  mpfi_set_q(out.get(), q.c.get_mpq_t());
  for (int i = 0; i < 3; ++i) {
    mpfi_set_q(coef.get(), b[i].get_mpq_t());
    for (int j = 0; j < 3; ++j) {
      mpfi_set_q(term.get(), q.A[i][j].get_mpq_t());
      mpfi_mul(term.get(), term.get(), X[j]->get());
      mpfi_add(coef.get(), coef.get(), term.get());
    }
    mpfi_mul(coef.get(), coef.get(), X[i]->get());
    mpfi_add(out.get(), out.get(), coef.get());
  }
}

}  // namespace

int AlgebraicPoint::sign(const Quadric& q) const {
  // Filter: q over an enclosure of the point, which settles every sign but zero in microseconds.
  for (int bits : {64, 192}) {
    Interval x0(bits + 64), x1(bits + 64), x2(bits + 64), v(bits + 64);
    Interval* X[3] = {&x0, &x1, &x2};
    if (!enclose_coordinates(*rep_, bits, X)) continue;
    evaluate(q, X, v);
    if (mpfi_is_strictly_pos(v.get())) return 1;
    if (mpfi_is_strictly_neg(v.get())) return -1;
  }
  // Exact: q(N/D)·D²·L = Σ A_ij N_i N_j + D Σ b_i N_i + c D² (times the positive scale L making them integers).
  const Integer L = common_denominator(coefficients(q));
  auto integer = [&](const Rational& a) {
    const Rational s = a * L;
    return Poly1(to_gmpz(s.get_num()));
  };
  const auto& N = rep_->numerator;
  const Poly1& D = rep_->denominator;
  const Rational b[3] = {q.b.x, q.b.y, q.b.z};
  Poly1 g = integer(q.c) * D * D;
  for (int i = 0; i < 3; ++i) {
    Poly1 row = integer(b[i]) * D;
    for (int j = 0; j < 3; ++j) row += integer(q.A[i][j]) * N[j];
    g += row * N[i];
  }
  return static_cast<int>(rep_->modulus->sign_at(g, rep_->alpha));
}

std::array<RationalInterval, 3> AlgebraicPoint::enclosure(int digits) const {
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const Rational width(Integer(1), scale);
  for (int bits = 4 * digits + 64;; bits *= 2) {
    Interval x0(bits + 64), x1(bits + 64), x2(bits + 64);
    Interval* X[3] = {&x0, &x1, &x2};
    if (!enclose_coordinates(*rep_, bits, X)) continue;  // a finer α separates D(α) ≠ 0 from 0
    std::array<RationalInterval, 3> box;
    bool fine = true;
    for (int i = 0; i < 3; ++i) {
      box[i] = {X[i]->left(), X[i]->right()};
      fine = fine && box[i].upper - box[i].lower <= width;
    }
    if (fine) return box;
  }
}

std::array<std::string, 3> AlgebraicPoint::decimals(int digits) const {
  // The midpoint of an enclosure ten times finer, rounded: off by < 10^-digits / 2 + 10^-(digits+1) / 2.
  const auto box = enclosure(digits + 1);
  std::array<std::string, 3> text;
  for (int i = 0; i < 3; ++i) text[i] = to_decimal((box[i].lower + box[i].upper) / 2, digits, Rounding::nearest);
  return text;
}

int AlgebraicPoint::degree() const { return rep_->alpha.polynomial().degree(); }

AlgebraicPoint AlgebraicPoint::detached() const {
  auto rep = std::make_shared<Rep>(*rep_);
  const Real& a = rep_->alpha;
  rep->alpha = a.is_rational() ? Real(a.rational()) : Real(a.polynomial(), a.low(), a.high());
  return AlgebraicPoint(std::move(rep));
}

std::size_t AlgebraicPoint::bytes() const {
  std::size_t n = 0;
  auto add = [&](const Poly1& f) {
    for (int k = 0; k <= f.degree(); ++k) n += 8 * mpz_size(f[k].mpz()) + 16;
  };
  for (const Poly1& f : rep_->numerator) add(f);
  add(rep_->denominator);
  return n;
}

// ---- Solving -------------------------------------------------------------------------------------------

namespace {

AlgebraicPoint make_point(const Real& alpha, const std::shared_ptr<const Modulus>& m, std::array<Poly1, 3> N,
                          Poly1 D) {
  auto rep = std::make_shared<AlgebraicPoint::Rep>();
  m->reduce_jointly({&N[0], &N[1], &N[2], &D});
  *rep = {alpha, m, std::move(N), std::move(D)};
  return AlgebraicPoint(std::move(rep));
}

std::vector<Real> real_roots(const Poly1& square_free) {
  std::vector<std::pair<Real, unsigned>> roots;
  AK().solve_1_object()(square_free, std::back_inserter(roots));
  std::vector<Real> r;
  for (auto& [root, multiplicity] : roots) r.push_back(root);
  return r;
}

// The one root −b/a of c_k w^k + … + c_0 at α, when that polynomial (its principal coefficient c_k(α) ≠ 0)
// is c_k (w − w0)^k: for k = 1 always, for k ≥ 2 iff c_j (k c_k)^{k−j} = C(k,j) c_k c_{k−1}^{k−j} for all j.
// Returns false when it has several distinct roots (a degenerate projection).
bool unique_root(const std::vector<Poly1>& c, const Modulus& m, const Real& alpha, Poly1& a, Poly1& b) {
  const int k = static_cast<int>(c.size()) - 1;
  a = Poly1(Z(k)) * c[k];
  b = c[k - 1];
  for (int j = 0; j <= k - 2; ++j) {
    Z choose(1);
    for (int i = 0; i < j; ++i) choose = choose * Z(k - i) / Z(i + 1);  // C(k, j)
    const Poly1 lhs = c[j] * CGAL::ipower(a, k - j);
    const Poly1 rhs = Poly1(choose) * c[k] * CGAL::ipower(b, k - j);
    if (!m.is_zero_at(lhs - rhs, alpha)) return false;
  }
  return true;
}

// The degree of gcd(f(α, ·), g(α, ·)) is the first k with a principal subresultant non-zero at α (the
// leading coefficients being constants); its coefficients are those of the k-th subresultant.
template <class Poly, class Specialise>
std::vector<Poly1> gcd_at(const std::vector<Poly>& sres, const Modulus& m, const Real& alpha, Specialise spec) {
  for (std::size_t k = 1; k < sres.size(); ++k) {
    if (sres[k].degree() < static_cast<int>(k)) continue;  // principal coefficient ≡ 0
    const Poly1 lead = spec(sres[k][k]);
    if (m.is_zero_at(lead, alpha)) continue;
    std::vector<Poly1> c;
    for (std::size_t j = 0; j <= k; ++j) c.push_back(spec(sres[k][j]));
    return c;
  }
  return {};
}

template <class Poly>
std::vector<Poly> subresultants(const Poly& f, const Poly& g) {
  std::vector<Poly> s;
  typename CGAL::Polynomial_traits_d<Poly>::Polynomial_subresultants()(f, g, std::back_inserter(s));
  if (s.size() <= static_cast<std::size_t>(std::min(f.degree(), g.degree())))
    s.push_back(f.degree() <= g.degree() ? f : g);  // the last subresultant is the lower-degree input
  return s;
}

// t(x, −b/a)·a^d, d ≥ deg_y t.
Poly1 substitute_y(const Poly2& t, const Poly1& a, const Poly1& b, int d) {
  Poly1 r(0);
  for (int k = 0; k <= t.degree(); ++k) r += t[k] * CGAL::ipower(-b, k) * CGAL::ipower(a, d - k);
  return r;
}

enum class Attempt { solved, degenerate_projection };

// One elimination in the coordinates of `shear`. Fills `out` and returns solved, or gives up on this
// projection (a spurious or true second solution over one point of a projection) so the caller tries the
// next shear. Sets `all_resultants_vanish` when every Res_y vanishes identically.
Attempt solve_in(const Shear& shear, const std::array<Quadric, 3>& q, std::vector<AlgebraicPoint>& out,
                 bool& all_resultants_vanish) {
  const Mat3q M = shear.matrix();
  std::array<Poly3, 3> F;
  for (int i = 0; i < 3; ++i) {
    const Quadric t = transformed(q[i], M);
    if (!monic_in_z(t)) return Attempt::degenerate_projection;
    F[i] = to_poly3(t);
  }
  using PT3 = CGAL::Polynomial_traits_d<Poly3>;
  using PT2 = CGAL::Polynomial_traits_d<Poly2>;
  using PT1 = CGAL::Polynomial_traits_d<Poly1>;
  const std::array<std::pair<int, int>, 3> pairs = {{{0, 1}, {0, 2}, {1, 2}}};
  std::array<Poly2, 3> R;  // R[k] = Res_z(F_i, F_j), (i, j) = pairs[k]
  for (int k = 0; k < 3; ++k) {
    R[k] = PT3::Resultant()(F[pairs[k].first], F[pairs[k].second]);
    // Leading coefficients in z are constants, so Res_z ≡ 0 iff F_i, F_j share a surface component.
    if (CGAL::is_zero(R[k])) throw PositiveDimensional("intersect: two of the surfaces share a component");
    if (R[k].degree() == 0 && R[k][0].degree() == 0) return Attempt::solved;  // constant ≠ 0: no solution
    if (!monic_in_y(R[k])) return Attempt::degenerate_projection;
  }
  // Each Res_y(R_a, R_b) vanishes at the x' of every solution; their gcd drops the spurious roots
  // (two points over one (x', y') with different z'), leaving degree ≤ 8 for three quadrics.
  Poly1 P(0);
  int y_pair = -1;  // the pair (R_a, R_b) = (R[pairs[y_pair].first], R[pairs[y_pair].second]) used for y
  for (int k = 0; k < 3; ++k) {
    const Poly1 r = PT2::Resultant()(R[pairs[k].first], R[pairs[k].second]);
    if (CGAL::is_zero(r)) continue;
    if (y_pair < 0) y_pair = k;
    P = CGAL::is_zero(P) ? r : PT1::Gcd_up_to_constant_factor()(P, r);
  }
  if (y_pair < 0) {
    all_resultants_vanish = true;
    return Attempt::degenerate_projection;
  }
  out.clear();
  if (P.degree() == 0) return Attempt::solved;
  const auto modulus = std::make_shared<const Modulus>(PT1::Make_square_free()(P));
  const Modulus& m = *modulus;
  const int ra = pairs[y_pair].first;
  const auto sres_y = subresultants(R[ra], R[pairs[y_pair].second]);
  const auto sres_z = subresultants(F[pairs[ra].first], F[pairs[ra].second]);  // z from the pair behind R_a
  const int third = 3 - pairs[ra].first - pairs[ra].second;

  for (const Real& alpha : real_roots(m.polynomial())) {
    // y: the common root of R_a(α, ·), R_b(α, ·); z: that of F_i(α, y, ·), F_j(α, y, ·).
    const auto cy = gcd_at(sres_y, m, alpha, [](const Poly1& p) { return p; });
    Poly1 ay, by, az, bz;
    if (cy.empty() || !unique_root(cy, m, alpha, ay, by)) return Attempt::degenerate_projection;
    m.reduce_jointly({&ay, &by});
    int d = 0;
    for (const Poly3& s : sres_z)
      for (int j = 0; j <= s.degree(); ++j) d = std::max(d, s[j].degree());
    const auto cz = gcd_at(sres_z, m, alpha, [&](const Poly2& t) { return substitute_y(t, ay, by, d); });
    if (cz.empty() || !unique_root(cz, m, alpha, az, bz)) return Attempt::degenerate_projection;
    m.reduce_jointly({&az, &bz});
    // New coordinates (α, −by/ay, −bz/az) over D = ay·az, then x = M x'.
    const Poly1 x(Z(0), Z(1));
    const Poly1 Xn[3] = {x * ay * az, -by * az, -bz * ay};
    std::array<Poly1, 3> N;
    for (int i = 0; i < 3; ++i) {
      N[i] = Poly1(0);
      for (int j = 0; j < 3; ++j) N[i] += Poly1(to_gmpz(M[i][j].get_num())) * Xn[j];
    }
    AlgebraicPoint point = make_point(alpha, modulus, N, ay * az);
    // F_i = F_j = 0 by construction; α may be a spurious root of the gcd, where the third fails.
    if (point.sign(q[third]) == 0) out.push_back(std::move(point));
  }
  return Attempt::solved;
}

}  // namespace

std::vector<AlgebraicPoint> intersect(const Quadric& q1, const Quadric& q2, const Quadric& q3) {
  const std::array<Quadric, 3> q = {q1, q2, q3};
  for (const Quadric& s : q)
    if (is_constant(s)) {
      if (sgn(s.c) != 0) return {};
      throw PositiveDimensional("intersect: a surface is the zero polynomial");
    }
  bool all_resultants_vanish = false;
  for (const Shear& shear : kShears) {
    std::vector<AlgebraicPoint> out;
    if (solve_in(shear, q, out, all_resultants_vanish) == Attempt::solved) return out;
  }
  // Every projection failed: in each coordinate system tried the solutions project onto curves.
  throw PositiveDimensional(all_resultants_vanish ? "intersect: the three surfaces share a curve"
                                                  : "intersect: no generic projection found");
}

std::vector<AlgebraicPoint> intersect(const Quadric& q, const Vec3q& p, const Vec3q& d) {
  const auto c = restrict_to_line(q, p, d);
  if (sgn(c[0]) == 0 && sgn(c[1]) == 0 && sgn(c[2]) == 0)
    throw PositiveDimensional("intersect: the line lies on the surface");
  if (sgn(c[1]) == 0 && sgn(c[2]) == 0) return {};
  auto integer = [](const Rational& a, const Integer& L) { const Rational s = a * L; return Z(s.get_num_mpz_t()); };
  const Integer Lg = common_denominator(c);
  const Poly1 g(integer(c[0], Lg), integer(c[1], Lg), integer(c[2], Lg));
  const Integer L = common_denominator(std::vector<Rational>{p.x, p.y, p.z, d.x, d.y, d.z});
  const std::array<Poly1, 3> N = {Poly1(integer(p.x, L), integer(d.x, L)), Poly1(integer(p.y, L), integer(d.y, L)),
                                  Poly1(integer(p.z, L), integer(d.z, L))};
  const auto modulus = std::make_shared<const Modulus>(CGAL::Polynomial_traits_d<Poly1>::Make_square_free()(g));
  std::vector<AlgebraicPoint> out;
  for (const Real& alpha : real_roots(modulus->polynomial())) out.push_back(make_point(alpha, modulus, N, Poly1(to_gmpz(L))));
  return out;
}

namespace {

// Rational univariate polynomials, lowest degree first, for the closed forms below.
using RationalPoly = std::vector<Rational>;

RationalPoly multiply(const RationalPoly& a, const RationalPoly& b) {
  RationalPoly c(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

RationalPoly add(RationalPoly a, const RationalPoly& b, const Rational& s = 1) {
  if (a.size() < b.size()) a.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += s * b[i];
  return a;
}

bool is_zero(const RationalPoly& a) {
  return std::all_of(a.begin(), a.end(), [](const Rational& c) { return sgn(c) == 0; });
}

// The polynomials scaled by one positive integer L (ratios and signs kept), as integer polynomials.
std::vector<Poly1> integer_polys(const std::vector<RationalPoly>& polys) {
  std::vector<Rational> all;
  for (const RationalPoly& p : polys) all.insert(all.end(), p.begin(), p.end());
  const Integer L = common_denominator(all);
  std::vector<Poly1> out;
  for (const RationalPoly& p : polys) {
    std::vector<Z> c;
    for (const Rational& a : p) c.push_back(to_gmpz(Rational(a * L).get_num()));
    out.push_back(Poly1(c.begin(), c.end()));
  }
  return out;
}

}  // namespace

std::optional<std::vector<AlgebraicPoint>> intersect_line_pair(const Quadric& q, const Vec3q& p, const Vec3q& u,
                                                               const Vec3q& d, const Rational& r) {
  // q(p + t(u + w d)) with w² = r is A(t) + w B(t): A = q(p) + t g·u + t²(uᵀAu + r dᵀAd),
  // B = t g·d + 2t² uᵀAd, g = ∇q(p). A point has A + wB = 0, so P = A² − r B² = 0 and, where B(t) ≠ 0,
  // w = −A/B: one point per real root t, x = p + t u − t (A/B) d.
  auto form = [&](const Vec3q& a, const Vec3q& b) {
    const Rational as[3] = {a.x, a.y, a.z}, bs[3] = {b.x, b.y, b.z};
    Rational v = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) v += as[i] * q.A[i][j] * bs[j];
    return v;
  };
  const Vec3q g = q.gradient(p);
  RationalPoly A = {q(p), dot(g, u), form(u, u) + r * form(d, d)}, B = {Rational(0), dot(g, d), 2 * form(u, d)};
  std::vector<AlgebraicPoint> out;
  if (sgn(A[0]) == 0) {
    // p is on q (B(0) = 0 always): a rational point of its own; t divides A and B.
    const std::vector<Poly1> n = integer_polys({{p.x}, {p.y}, {p.z}, {Rational(1)}});
    const auto modulus = std::make_shared<const Modulus>(Poly1(Z(0), Z(1)));
    out.push_back(make_point(real_roots(modulus->polynomial()).front(), modulus, {n[0], n[1], n[2]}, n[3]));
  }
  if (is_zero(A) && is_zero(B)) throw PositiveDimensional("intersect_line_pair: the lines lie on the surface");
  while (sgn(A[0]) == 0 && sgn(B[0]) == 0) {  // the root t = 0 (p) is listed already; w = −A/B is unchanged
    A.erase(A.begin());
    B.erase(B.begin());
  }
  const RationalPoly P = add(multiply(A, A), multiply(B, B), -r);
  if (is_zero(P)) throw PositiveDimensional("intersect_line_pair: a line lies on the surface");
  // x_i = (p_i B + t u_i B − t d_i A) / B.
  const RationalPoly t = {Rational(0), Rational(1)}, tB = multiply(t, B), tA = multiply(t, A);
  std::vector<RationalPoly> family = {P, B};
  const Rational ps[3] = {p.x, p.y, p.z}, us[3] = {u.x, u.y, u.z}, ds[3] = {d.x, d.y, d.z};
  for (int i = 0; i < 3; ++i) family.push_back(add(add(multiply({ps[i]}, B), multiply({us[i]}, tB)), tA, -ds[i]));
  const std::vector<Poly1> z = integer_polys(family);
  if (z[0].degree() == 0) return out;  // P a non-zero constant: no other point
  using PT1 = CGAL::Polynomial_traits_d<Poly1>;
  const Poly1 m = PT1::Make_square_free()(z[0]);
  // A root of B is one of A too: both lines meet q at that t, and t does not determine the point.
  if (PT1::Gcd_up_to_constant_factor()(m, z[1]).degree() > 0) return std::nullopt;
  const auto modulus = std::make_shared<const Modulus>(m);
  for (const Real& alpha : real_roots(m)) out.push_back(make_point(alpha, modulus, {z[2], z[3], z[4]}, z[1]));
  return out;
}

bool share_component(const Quadric& q1, const Quadric& q2) {
  // In generic coordinates with constant z-leading coefficients, Res_z ≡ 0 iff a common factor.
  for (const Shear& shear : kShears) {
    const Quadric t1 = transformed(q1, shear.matrix()), t2 = transformed(q2, shear.matrix());
    if (!monic_in_z(t1) || !monic_in_z(t2)) continue;
    return CGAL::is_zero(CGAL::Polynomial_traits_d<Poly3>::Resultant()(to_poly3(t1), to_poly3(t2)));
  }
  throw std::logic_error("share_component: no shear with constant z-leading coefficients");
}

std::vector<AlgebraicPoint> critical_points(const Vec3q& c, const Quadric& q1, const Quadric& q2) {
  return intersect(q1, q2, critical_quadric(c, q1, q2));
}


// ---- Values of linear forms, rationality, plain data --------------------------------------------------

namespace {

Rational to_rational(const CGAL::Gmpq& q) { return Rational(q.mpq()); }

Rational value_at(const Poly1& f, const Rational& t) {
  Rational v = 0;
  for (int k = f.degree(); k >= 0; --k) v = v * t + Rational(Integer(f[k].mpz()));
  return v;
}

// The value v = L(α)/D(α) of a point's linear form as an algebraic real of its own: a root of
// V(t) = Res_α(m'(α), t·D(α) − L(α)), m' = m / gcd(m, D) (α stays a root of m' since D(α) ≠ 0, and no
// root of m' is one of D, so V ≢ 0), picked out by refining an MPFI enclosure of v until it meets the
// isolating interval of exactly one root of V.
Real value_real(const AlgebraicPoint::Rep& rep, const Poly1& L) {
  using PT1 = CGAL::Polynomial_traits_d<Poly1>;
  using PT2 = CGAL::Polynomial_traits_d<Poly2>;
  const Poly1& m = rep.modulus->polynomial();
  const Poly1 g = PT1::Gcd_up_to_constant_factor()(m, rep.denominator);
  const Poly1 reduced = CGAL::integral_division(m, g);
  std::vector<Poly1> mc, gc;
  for (int k = 0; k <= reduced.degree(); ++k) mc.push_back(Poly1(reduced[k]));
  const int d = std::max(rep.denominator.degree(), L.degree());
  for (int k = 0; k <= d; ++k) {
    const Z dk = k <= rep.denominator.degree() ? rep.denominator[k] : Z(0);
    const Z lk = k <= L.degree() ? L[k] : Z(0);
    gc.push_back(Poly1(-lk, dk));
  }
  const Poly1 V = PT1::Make_square_free()(PT2::Resultant()(Poly2(mc.begin(), mc.end()), Poly2(gc.begin(), gc.end())));
  const std::vector<Real> roots = real_roots(V);
  for (int bits = 64;; bits *= 2) {
    Interval t(bits + 64), num(bits + 64), den(bits + 64);
    enclose_root(rep.alpha, bits, t);
    evaluate(rep.denominator, t, den);
    if (mpfi_has_zero(den.get())) continue;
    evaluate(L, t, num);
    mpfi_div(num.get(), num.get(), den.get());
    const Rational lo = num.left(), hi = num.right();
    const Real* hit = nullptr;
    int hits = 0;
    for (const Real& r : roots) {
      const auto [rl, rh] = AK().approximate_absolute_1_object()(r, bits);
      if (to_rational(rh) >= lo && to_rational(rl) <= hi) {
        hit = &r;
        ++hits;
      }
    }
    if (hits == 1) return *hit;
  }
}

// L = Σ K c_i N_i with K > 0 making K c integer: the numerator of K (c·x).
Poly1 linear_numerator(const AlgebraicPoint::Rep& rep, const Vec3q& c) {
  const Rational cs[3] = {c.x, c.y, c.z};
  const Integer K = common_denominator(std::vector<Rational>{c.x, c.y, c.z});
  Poly1 L(0);
  for (int i = 0; i < 3; ++i) L += Poly1(to_gmpz(Rational(cs[i] * K).get_num())) * rep.numerator[i];
  return L;
}

}  // namespace

int AlgebraicPoint::compare_along(const Vec3q& c, const AlgebraicPoint& other) const {
  // Cheap first: disjoint enclosures of the two values decide.
  for (int digits : {20, 60}) {
    const auto a = enclosure(digits), b = other.enclosure(digits);
    Rational alo = 0, ahi = 0, blo = 0, bhi = 0;
    const Rational cs[3] = {c.x, c.y, c.z};
    for (int i = 0; i < 3; ++i) {
      const bool pos = sgn(cs[i]) >= 0;
      alo += cs[i] * (pos ? a[i].lower : a[i].upper);
      ahi += cs[i] * (pos ? a[i].upper : a[i].lower);
      blo += cs[i] * (pos ? b[i].lower : b[i].upper);
      bhi += cs[i] * (pos ? b[i].upper : b[i].lower);
    }
    if (ahi < blo) return -1;
    if (bhi < alo) return 1;
  }
  const Real va = value_real(*rep_, linear_numerator(*rep_, c));
  const Real vb = value_real(*other.rep_, linear_numerator(*other.rep_, c));
  return static_cast<int>(AK().compare_1_object()(va, vb));
}

std::vector<Rational> rational_roots(const std::vector<Rational>& coefficients) {
  const Integer scale = common_denominator(coefficients);
  std::vector<Z> c;
  for (const Rational& a : coefficients) c.push_back(to_gmpz(Rational(a * scale).get_num()));
  const Poly1 f(c.begin(), c.end());
  REGRASP_PRECONDITION(!CGAL::is_zero(f), "not the zero polynomial");
  if (f.degree() == 0) return {};
  const Poly1 g = CGAL::Polynomial_traits_d<Poly1>::Make_square_free()(f);
  // A rational root p/q (lowest terms) of g has q | lc(g): the multiple of 1/lc(g) nearest to a
  // 2^-(bits of lc + 8) approximation is the only candidate, tested exactly.
  const Rational lc(Integer(abs(g.lcoeff()).mpz()));
  const int bits = static_cast<int>(mpz_sizeinbase(g.lcoeff().mpz(), 2)) + 8;
  std::vector<Rational> out;
  for (const Real& root : real_roots(g)) {
    if (root.is_rational()) {
      out.push_back(to_rational(root.rational()));
      continue;
    }
    const auto [lo, hi] = AK().approximate_absolute_1_object()(root, bits);
    const Rational scaled = (to_rational(lo) + to_rational(hi)) / 2 * lc + Rational(1, 2);
    Integer n;
    mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
    Rational t = Rational(n) / lc;
    t.canonicalize();
    if (sgn(value_at(g, t)) == 0) out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<Vec3q> AlgebraicPoint::rational() const {
  // A rational root p/q of the integer polynomial V of a coordinate has q | lc(V): round a fine enclosure
  // to that denominator and test the candidate exactly at α.
  Vec3q x;
  Rational* out[3] = {&x.x, &x.y, &x.z};
  for (int i = 0; i < 3; ++i) {
    const Real v = value_real(*rep_, rep_->numerator[i]);
    if (v.is_rational()) {
      *out[i] = to_rational(v.rational());
    } else {
      const Poly1& V = v.polynomial();
      const Rational lc(Integer(abs(V.lcoeff()).mpz()));
      const int bits = static_cast<int>(mpz_sizeinbase(V.lcoeff().mpz(), 2)) + 8;
      const auto [lo, hi] = AK().approximate_absolute_1_object()(v, bits);
      const Rational scaled = (to_rational(lo) + to_rational(hi)) / 2 * lc + Rational(1, 2);
      Integer n;
      mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
      *out[i] = Rational(n) / lc;
      out[i]->canonicalize();
    }
    // Exact: den·N_i − num·D vanishes at α.
    const Poly1 test = Poly1(to_gmpz(out[i]->get_den())) * rep_->numerator[i] - Poly1(to_gmpz(out[i]->get_num())) * rep_->denominator;
    if (!rep_->modulus->is_zero_at(test, rep_->alpha)) return std::nullopt;
  }
  return x;
}

AlgebraicPointData AlgebraicPoint::data() const {
  AlgebraicPointData out;
  out.decimals = decimals(30);
  auto integers = [](const Poly1& f) {
    std::vector<Integer> c;
    for (int k = 0; k <= f.degree(); ++k) c.push_back(Integer(f[k].mpz()));
    return c;
  };
  if (const auto x = rational()) {
    // x_i = (L x_i)(α) / L for the root α = 0 of t in (-1, 1).
    const Integer L = common_denominator(std::vector<Rational>{x->x, x->y, x->z});
    out.polynomial = {Integer(0), Integer(1)};
    out.lower = -1;
    out.upper = 1;
    const Rational xs[3] = {x->x, x->y, x->z};
    for (int i = 0; i < 3; ++i) out.numerators[i] = {Rational(xs[i] * L).get_num()};
    out.denominator = {L};
    return out;
  }
  const Poly1& m = rep_->modulus->polynomial();
  // An interval with rational ends holding α and no other root of m, m non-zero at both ends.
  for (int bits = 32;; bits *= 2) {
    const auto [lo, hi] = AK().approximate_absolute_1_object()(rep_->alpha, bits);
    if (!(lo < hi)) continue;
    std::vector<Real> inside;
    AK().solve_1_object()(m, true, lo, hi, std::back_inserter(inside));
    if (inside.size() != 1 || sgn(value_at(m, to_rational(lo))) == 0 || sgn(value_at(m, to_rational(hi))) == 0) continue;
    out.lower = to_rational(lo);
    out.upper = to_rational(hi);
    break;
  }
  out.polynomial = integers(m);
  for (int i = 0; i < 3; ++i) out.numerators[i] = integers(rep_->numerator[i]);
  out.denominator = integers(rep_->denominator);
  return out;
}

}  // namespace regrasp
