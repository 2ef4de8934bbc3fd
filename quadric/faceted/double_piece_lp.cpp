// The dual simplex method for max t, a_h·x - t >= b_h, t <= 1 in R^4 = (x, t).
//
// A basis is four rows B with matrix M (row k = (a_k, -1), the row t <= 1 being (0, 0, 0, -1) with
// right-hand side -1). It is dual feasible when y = M^-T (0, 0, 0, -1) >= 0; its vertex z = M^-1 b is
// then an upper bound on t*. Each step brings in the most violated row r and drops the basis row that
// keeps y >= 0 (ratio test on alpha = M^-T A_r); t decreases until every row holds. The start is the
// row t <= 1 with three rows of independent a: y = (1, 0, 0, 0), feasible. The inverse is updated in
// product form and recomputed every kRefactor steps and before any answer.
#include "quadric/faceted/double_piece_lp.h"

#include <cmath>
#include <cstddef>

namespace regrasp {
namespace {

using Vec4 = std::array<double, 4>;
using Mat4 = std::array<Vec4, 4>;

constexpr double kFeasibility = 1e-12;  // a row counts as satisfied at slack >= -kFeasibility
constexpr double kPivot = 1e-11;        // smallest usable alpha_k in the ratio test
constexpr double kSingular = 1e-13;     // smallest pivot in the basis inverse
constexpr int kMaxSteps = 500;
constexpr int kRefactor = 8;  // basis updates between fresh inversions

// M^-1 by Gauss-Jordan with partial pivoting; false if M is (numerically) singular.
bool invert(Mat4 m, Mat4& inv) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) inv[i][j] = i == j ? 1.0 : 0.0;
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[p][c])) p = r;
    if (std::fabs(m[p][c]) < kSingular) return false;
    std::swap(m[p], m[c]);
    std::swap(inv[p], inv[c]);
    const double d = 1.0 / m[c][c];
    for (int j = 0; j < 4; ++j) m[c][j] *= d, inv[c][j] *= d;
    for (int r = 0; r < 4; ++r) {
      if (r == c || m[r][c] == 0) continue;
      const double f = m[r][c];
      for (int j = 0; j < 4; ++j) m[r][j] -= f * m[c][j], inv[r][j] -= f * inv[c][j];
    }
  }
  return true;
}

double det3(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

Vec4 row_vector(std::span<const LpRow> rows, int k) {
  if (k < 0) return {0, 0, 0, -1};
  const LpRow& r = rows[static_cast<std::size_t>(k)];
  return {r.a[0], r.a[1], r.a[2], -1};
}

double rhs(std::span<const LpRow> rows, int k) { return k < 0 ? -1.0 : rows[static_cast<std::size_t>(k)].b; }

// Three rows with the most independent a, greedily (the first row, the one most orthogonal to it, the
// one farthest from their plane).
bool start_basis(std::span<const LpRow> rows, std::array<int, 4>& basis) {
  const int n = static_cast<int>(rows.size());
  if (n < 3) return false;
  auto cross_norm = [&](int i, int j) {
    const auto &a = rows[i].a, &b = rows[j].a;
    const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    return x * x + y * y + z * z;
  };
  int second = -1, third = -1;
  double best = 0;
  for (int j = 1; j < n; ++j)
    if (const double c = cross_norm(0, j); c > best) best = c, second = j;
  if (second < 0) return false;
  best = 0;
  for (int j = 1; j < n; ++j)
    if (const double d = std::fabs(det3(rows[0].a, rows[second].a, rows[j].a)); d > best) best = d, third = j;
  if (third < 0 || best < 1e-9) return false;
  basis = {-1, 0, second, third};
  return true;
}

}  // namespace

DoubleLpSolution solve_piece_lp(std::span<const LpRow> rows, double stop_below) {
  DoubleLpSolution out;
  std::array<int, 4> basis;
  if (!start_basis(rows, basis)) return out;
  const int n = static_cast<int>(rows.size());
  Mat4 inv;
  int updates = kRefactor;  // product-form updates since the last inversion; forces one now
  for (int step = 0; step < kMaxSteps; ++step) {
    if (updates >= kRefactor) {
      Mat4 m;
      for (int k = 0; k < 4; ++k) m[k] = row_vector(rows, basis[k]);
      if (!invert(m, inv)) return out;
      updates = 0;
    }
    // z = M^-1 b and y = M^-T (0, 0, 0, -1), i.e. y_k = -(M^-1)_{3k}.
    Vec4 z{};
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k) z[i] += inv[i][k] * rhs(rows, basis[k]);
    Vec4 y;
    for (int k = 0; k < 4; ++k) y[k] = -inv[3][k];
    // The most violated row.
    int entering = -1;
    double worst = -kFeasibility;
    for (int h = 0; h < n; ++h) {
      const LpRow& r = rows[h];
      const double slack = r.a[0] * z[0] + r.a[1] * z[1] + r.a[2] * z[2] - z[3] - r.b;
      if (slack < worst) worst = slack, entering = h;
    }
    const bool stop = z[3] < stop_below;
    if (entering < 0 || stop) {
      if (updates > 0) {  // answer from a fresh inverse only
        updates = kRefactor;
        continue;
      }
      return {true, stop && entering >= 0, z[3], {z[0], z[1], z[2]}, basis, y};
    }
    // alpha = M^-T A_r: A_r = sum_k alpha_k A_{B_k}.
    const Vec4 ar = row_vector(rows, entering);
    Vec4 alpha{};
    int leaving = -1;
    double ratio = 0;
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < 4; ++i) alpha[k] += inv[i][k] * ar[i];
      if (alpha[k] <= kPivot) continue;
      const double q = std::fmax(y[k], 0.0) / alpha[k];
      if (leaving < 0 || q < ratio) ratio = q, leaving = k;
    }
    if (leaving < 0) return out;  // the LP is always feasible: only rounding gets here
    basis[leaving] = entering;
    // Row `leaving` of M becomes A_r: (M')^-1 = M^-1 - (M^-1 e_l)(alpha - e_l)^T / alpha_l (Sherman-Morrison).
    const double pivot = alpha[leaving];
    for (int i = 0; i < 4; ++i) {
      const double f = inv[i][leaving] / pivot;
      for (int k = 0; k < 4; ++k) inv[i][k] -= f * (alpha[k] - (k == leaving ? 1.0 : 0.0));
    }
    ++updates;
  }
  return out;
}

}  // namespace regrasp
