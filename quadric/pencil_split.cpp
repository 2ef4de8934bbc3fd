// Plane pairs in the pencil of two rational quadrics: the quartic det(M1 − λ M2), its rational roots, and
// the exact factorisation of a member of rank ≤ 2 into two rational planes.
#include "quadric/pencil_split.h"

#include "core/rational_math.h"
#include "quadric/algebraic_points.h"

#include <algorithm>
#include <utility>

namespace regrasp {
namespace {

using Mat4q = std::array<std::array<Rational, 4>, 4>;

// The symmetric matrix of q in homogeneous coordinates (x, 1): q(x) = (x, 1)ᵀ M (x, 1).
Mat4q matrix(const Quadric& q) {
  Mat4q m;
  const Rational b[3] = {q.b.x / 2, q.b.y / 2, q.b.z / 2};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = q.A[i][j];
    m[i][3] = m[3][i] = b[i];
  }
  m[3][3] = q.c;
  return m;
}

// The affine function of a linear form on (x, 1).
Quadric affine_form(const std::array<Rational, 4>& l) { return Quadric{Mat3q{}, Vec3q{l[0], l[1], l[2]}, l[3]}; }

// Rank and determinant by exact elimination.
int rank(Mat4q m) {
  int r = 0;
  for (int col = 0; col < 4 && r < 4; ++col) {
    int pivot = r;
    while (pivot < 4 && sgn(m[pivot][col]) == 0) ++pivot;
    if (pivot == 4) continue;
    std::swap(m[pivot], m[r]);
    for (int i = r + 1; i < 4; ++i) {
      const Rational f = m[i][col] / m[r][col];
      for (int j = col; j < 4; ++j) m[i][j] -= f * m[r][j];
    }
    ++r;
  }
  return r;
}
Rational determinant(Mat4q m) {
  Rational d = 1;
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    while (pivot < 4 && sgn(m[pivot][col]) == 0) ++pivot;
    if (pivot == 4) return 0;
    if (pivot != col) {
      std::swap(m[pivot], m[col]);
      d = -d;
    }
    d *= m[col][col];
    for (int i = col + 1; i < 4; ++i) {
      const Rational f = m[i][col] / m[col][col];
      for (int j = col; j < 4; ++j) m[i][j] -= f * m[col][j];
    }
  }
  return d;
}

Mat4q member(const Mat4q& a, const Mat4q& b, const Rational& lambda) {
  Mat4q m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[i][j] = a[i][j] - lambda * b[i][j];
  return m;
}

// The coefficients of det(a − λ b) (degree ≤ 4) from its values at λ = 0..4 (Newton interpolation).
std::vector<Rational> pencil_determinant(const Mat4q& a, const Mat4q& b) {
  std::vector<Rational> d(5);
  for (int k = 0; k < 5; ++k) d[k] = determinant(member(a, b, Rational(k)));
  for (int level = 1; level < 5; ++level)  // divided differences, in place
    for (int k = 4; k >= level; --k) d[k] = (d[k] - d[k - 1]) / level;
  std::vector<Rational> p(5);  // Horner on the Newton form: p = d0 + (λ)(d1 + (λ − 1)(d2 + …))
  for (int k = 4; k >= 0; --k) {
    // p ← p·(λ − k) + d_k
    std::vector<Rational> q(5);
    for (int j = 0; j < 4; ++j) {
      q[j + 1] += p[j];
      q[j] -= Rational(k) * p[j];
    }
    q[0] += d[k];
    p = std::move(q);
  }
  return p;
}

bool is_constant(const Quadric& l) { return sgn(l.b.x) == 0 && sgn(l.b.y) == 0 && sgn(l.b.z) == 0; }

// Two affine functions with the same zero plane (proportional).
bool same_plane(const Quadric& l1, const Quadric& l2) {
  const Rational a[4] = {l1.b.x, l1.b.y, l1.b.z, l1.c}, b[4] = {l2.b.x, l2.b.y, l2.b.z, l2.c};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (a[i] * b[j] != a[j] * b[i]) return false;
  return true;
}

}  // namespace

std::optional<std::array<Quadric, 2>> split_planes(const Quadric& q) {
  const Mat4q m = matrix(q);
  const int r = rank(m);
  if (r == 0 || r > 2) return std::nullopt;
  std::array<std::array<Rational, 4>, 2> l;
  if (r == 1) {  // m = κ a aᵀ: row i over m_ii times row i
    int i = 0;
    while (sgn(m[i][i]) == 0) ++i;
    for (int j = 0; j < 4; ++j) {
      l[0][j] = m[i][j] / m[i][i];
      l[1][j] = m[i][j];
    }
  } else {
    // A non-zero principal 2×2 minor {i, j} (one exists at rank 2): span(e_i, e_j) misses ker m, so each
    // factor is fixed by its values there and vanishing on ker m, i.e. a combination of rows i and j.
    int i = 0, j = 1;
    Rational delta;
    [&] {
      for (i = 0; i < 4; ++i)
        for (j = i + 1; j < 4; ++j) {
          delta = m[i][i] * m[j][j] - m[i][j] * m[i][j];
          if (sgn(delta) != 0) return;
        }
    }();
    const std::optional<Rational> r = i == 4 ? std::nullopt : rational_sqrt(-delta);
    if (!r) return std::nullopt;  // complex conjugate or irrational planes
    const Rational& root = *r;
    // m_ii s² + 2 m_ij s t + m_jj t² = (α1 s + β1 t)(α2 s + β2 t)
    std::array<std::pair<Rational, Rational>, 2> f;
    if (sgn(m[i][i]) != 0)
      f = {{{m[i][i], m[i][j] - root}, {Rational(1), (m[i][j] + root) / m[i][i]}}};
    else
      f = {{{Rational(0), Rational(1)}, {2 * m[i][j], m[j][j]}}};
    for (int k = 0; k < 2; ++k) {
      // x m_i + y m_j takes the values (α, β) at e_i, e_j
      const auto& [alpha, beta] = f[k];
      const Rational x = (alpha * m[j][j] - beta * m[i][j]) / delta, y = (beta * m[i][i] - alpha * m[i][j]) / delta;
      for (int c = 0; c < 4; ++c) l[k][c] = x * m[i][c] + y * m[j][c];
    }
  }
  std::array<Quadric, 2> out{affine_form(l[0]), affine_form(l[1])};
  if (!(product(out[0], out[1]) == q)) return std::nullopt;  // never expected: the check makes it exact
  return out;
}

std::optional<PencilSplit> pencil_split(const Quadric& q1, const Quadric& q2) {
  auto make = [](std::optional<Rational> lambda, const std::array<Quadric, 2>& f, std::size_t residual) {
    PencilSplit s{std::move(lambda), {}, residual};
    for (const Quadric& l : f)
      if (!is_constant(l) && (s.planes.empty() || !same_plane(l, s.planes[0]))) s.planes.push_back(l);
    return s;
  };
  // The members q2 (λ = ∞) and q1 (λ = 0) themselves, then the rational roots of the quartic.
  if (auto f = split_planes(q2)) return make(std::nullopt, *f, 0);
  if (auto f = split_planes(q1)) return make(Rational(0), *f, 1);
  const Mat4q a = matrix(q1), b = matrix(q2);
  const std::vector<Rational> det = pencil_determinant(a, b);
  if (std::all_of(det.begin(), det.end(), [](const Rational& c) { return sgn(c) == 0; })) return std::nullopt;
  for (const Rational& lambda : rational_roots(det))
    if (auto f = split_planes(q1 + Rational(-lambda) * q2)) return make(lambda, *f, 1);
  return std::nullopt;
}

}  // namespace regrasp
