#include "quadric/certificates/basis_certificate.h"

#include <cmath>
#include <cstdint>

namespace regrasp {

std::optional<std::vector<IntegerVector>> rounded_certificate(const DoubleLpSolution& solution,
                                                             std::span<const LpRow> rows,
                                                             const std::vector<RowOrigin>& origins,
                                                             std::size_t factors) {
  std::vector<std::array<double, 3>> w(factors, {0, 0, 0});
  for (int k = 0; k < 4; ++k) {
    const int r = solution.basis[k];
    if (r < 0 || !(solution.y[k] > 0)) continue;
    const LpRow& row = rows[static_cast<std::size_t>(r)];
    auto& wi = w[origins[static_cast<std::size_t>(r)].factor];
    for (int c = 0; c < 3; ++c) wi[c] -= solution.y[k] * row.a[c];
  }
  double largest = 0;
  for (const auto& wi : w)
    for (double c : wi) largest = std::fmax(largest, std::fabs(c));
  if (!(largest > 0) || !std::isfinite(largest)) return std::nullopt;
  int exponent;
  std::frexp(largest, &exponent);  // largest < 2^exponent
  std::vector<IntegerVector> q(factors);
  std::size_t biggest = 0;
  std::int64_t biggest_norm = -1;
  for (std::size_t i = 0; i < factors; ++i) {
    std::int64_t norm = 0;
    for (int c = 0; c < 3; ++c) {
      q[i][c] = static_cast<std::int64_t>(std::llround(std::ldexp(w[i][c], 40 - exponent)));
      norm += q[i][c] < 0 ? -q[i][c] : q[i][c];
    }
    if (norm > biggest_norm) biggest_norm = norm, biggest = i;
  }
  q[biggest] = {0, 0, 0};
  for (std::size_t i = 0; i < factors; ++i)
    if (i != biggest)
      for (int c = 0; c < 3; ++c) q[biggest][c] -= q[i][c];
  return q;
}

std::optional<ExactBasis> exact_basis(const DoubleLpSolution& solution, std::span<const LpRow> rows,
                                      const std::vector<RowOrigin>& origins, const Polyhedron& polyhedron,
                                      const std::vector<PieceFace>& piece) {
  ExactBasis out;
  for (int k = 0; k < 4; ++k) {
    const int r = solution.basis[k];
    if (r < 0) return std::nullopt;
    out.factors[k] = origins[static_cast<std::size_t>(r)].factor;
    const RowOrigin& o = origins[static_cast<std::size_t>(r)];
    out.rows[k] = exact_row(rows[static_cast<std::size_t>(r)], o.kind, polyhedron, piece[o.factor].face,
                            piece[o.factor].side);
  }
  return out;
}

std::optional<DualCertificate> kernel_certificate(const ExactBasis& basis, std::size_t factors) {
  const Vec3q &g0 = basis.rows[0].normal, &g1 = basis.rows[1].normal, &g2 = basis.rows[2].normal,
              &g3 = basis.rows[3].normal;
  // sum_k (-1)^k det(g without k) g_k = 0 (expansion of a 4x4 determinant with a repeated row).
  const std::array<Rational, 4> y{determinant(g1, g2, g3), -determinant(g0, g2, g3), determinant(g0, g1, g3),
                                  -determinant(g0, g1, g2)};
  int sign = 0;
  for (const Rational& yk : y) {
    const int s = sgn(yk);
    if (s == 0) continue;
    if (sign != 0 && s != sign) return std::nullopt;
    sign = s;
  }
  if (sign == 0) return std::nullopt;
  DualCertificate out;
  out.w.assign(factors, Vec3q{});
  for (int k = 0; k < 4; ++k)
    if (sgn(y[k]) != 0) out.w[basis.factors[k]] = out.w[basis.factors[k]] - Rational(sign * y[k]) * basis.rows[k].normal;
  return out;
}

std::optional<Vec3q> basis_vertex(const ExactBasis& basis) {
  for (int skip = 3; skip >= 0; --skip) {
    std::array<const HalfSpace*, 3> h;
    for (int k = 0, j = 0; k < 4; ++k)
      if (k != skip) h[j++] = &basis.rows[k];
    const Vec3q &a = h[0]->normal, &b = h[1]->normal, &c = h[2]->normal;
    const Rational d = determinant(a, b, c);
    if (sgn(d) == 0) continue;
    // Cramer: x = (b_a (b x c) + b_b (c x a) + b_c (a x b)) / det.
    const Vec3q x = h[0]->offset * cross(b, c) + h[1]->offset * cross(c, a) + h[2]->offset * cross(a, b);
    return Rational(1 / d) * x;
  }
  return std::nullopt;
}

}  // namespace regrasp
