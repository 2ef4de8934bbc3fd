#include "core/union_volume_filter.h"

#include <algorithm>
#include <cmath>

namespace regrasp {
namespace {

// The proof in papers/union-volume.md: u bounds the relative error of one operation in any
// rounding mode; inputs and data stay within these magnitudes, so nothing overflows and the
// absolute errors of underflow vanish in the slack of the constants.
constexpr double kUnit = 0x1p-52;
constexpr double kMaxMagnitude = 0x1p400;
constexpr double kMinMagnitude = 0x1p-400;
constexpr double kFormBound = 32 * kUnit;  // |form~(x) - form(x)| <= 32u (X + V)

bool in_range(double m) { return m >= kMinMagnitude && m <= kMaxMagnitude; }

struct UnitVector {
  Vec3d v;
  bool ok;
};

// r/|r| rounded: each component within 4u of the exact irrational one, relatively.
UnitVector unit_vector(const Vec3q& r) {
  const double length = std::sqrt(squared_length(r).get_d());
  const Vec3d v{r.x.get_d() / length, r.y.get_d() / length, r.z.get_d() / length};
  return {v, in_range(length)};
}

// The direction of an integer form (a positive multiple of the rational one).
Vec3q direction(const IntegerForm& f) { return {Rational(f.cx), Rational(f.cy), Rational(f.cz)}; }

}  // namespace

UnionVolumeFilter::UnionVolumeFilter(const FacePolygon& f, const Rational& mu) {
  mu_ = mu.get_d();
  bool ok = mu_ == 0 || (mu_ >= 0x1p-100 && mu_ <= 0x1p100);
  std::vector<Vec3d> corners;
  for (const Vec3q& v : f.corners) {
    corners.push_back({v.x.get_d(), v.y.get_d(), v.z.get_d()});
    vertex_bound_ = std::max({vertex_bound_, std::fabs(corners.back().x), std::fabs(corners.back().y),
                              std::fabs(corners.back().z)});
  }
  ok = ok && in_range(vertex_bound_);
  auto form = [&ok](const Vec3q& direction, const Vec3d& origin) {
    const UnitVector c = unit_vector(direction);
    ok = ok && c.ok;
    return Form{c.v.x, c.v.y, c.v.z, dot(c.v, origin)};
  };
  const std::size_t k = f.corners.size();
  height_ = form(f.normal, corners[0]);
  for (std::size_t i = 0; i < k; ++i)
    corners_.push_back({form(direction(f.inward[i]), corners[i]), form(f.edges[i], corners[i]),
                        form(f.edges[(i + k - 1) % k], corners[i])});
  // The disk's centre: the corners' mean rounded, kept in [-V, V]^3 so Lemma 1 covers its forms.
  Vec3d centre{};
  for (const Vec3d& v : corners) centre = centre + v;
  auto clamp = [this](double c) { return std::clamp(c, -vertex_bound_, vertex_bound_); };
  centre = {clamp(centre.x / k), clamp(centre.y / k), clamp(centre.z / k)};
  disk_u_ = form(f.edges[0], centre);
  disk_w_ = form(direction(f.inward[0]), centre);
  // R: the largest computed distance, plus the forms' error at the corners (Lemma 1 with X <= V,
  // in two coordinates) and the corners' own rounding, inflated past the rounding of this sum.
  double largest = 0;
  for (const Vec3d& v : corners) {
    const double du = disk_u_(v), dw = disk_w_(v);
    largest = std::max(largest, std::sqrt(du * du + dw * dw));  // basic operations: any rounding mode
  }
  disk_radius_ = (largest + 0x1p-45 * vertex_bound_) * (1 + 0x1p-48);
  sum_bound_ = 48 * kUnit * (1 + mu_);
  cone_bound_ = (320 + 192 * mu_ * mu_) * kUnit;
  disk_bound_ = (384 + 384 * mu_ + 192 * mu_ * mu_) * kUnit;
  enabled_ = ok;
}

FilterVerdict UnionVolumeFilter::operator()(const Vec3d& x) const {
  const double ax = std::fabs(x.x), ay = std::fabs(x.y), az = std::fabs(x.z);
  // Written so that NaN fails too.
  if (!(enabled_ && ax <= kMaxMagnitude && ay <= kMaxMagnitude && az <= kMaxMagnitude))
    return FilterVerdict::uncertain;
  const double scale = std::max({ax, ay, az}) + vertex_bound_;
  const double eps = kFormBound * scale;
  const double sum_eps = sum_bound_ * scale;
  const double r = mu_ * std::fabs(height_(x));  // radius of the disk the cone cuts from the plane
  // Bounding cone: x in U needs |pi(x) - centre| <= R + r. Rejects most of the paper's region.
  const double du = disk_u_(x), dw = disk_w_(x), reach = disk_radius_ + r;
  if (du * du + dw * dw - reach * reach > disk_bound_ * scale * scale) return FilterVerdict::outside;
  // x in U iff every edge clause a_i + r >= 0 holds and, for every corner i, pi(x) is outside the
  // corner's wedge (along > 0 or back < 0) or within r of the corner. Each atom is certified or
  // uncertain; a clause is decided when one atom certifies it or all certify against it.
  bool certain = true;
  const std::size_t k = corners_.size();
  double a_prev = corners_[k - 1].inward(x);
  for (std::size_t i = 0; i < k; ++i) {
    const Corner& c = corners_[i];
    const double a = c.inward(x);
    const double g = a + r;
    if (g < -sum_eps) return FilterVerdict::outside;
    certain = certain && g > sum_eps;
    const double a_before = a_prev;  // edge i-1, the other edge at corner i
    a_prev = a;
    // A wedge point other than the corner lies beyond edge i-1 or edge i (papers/union-volume.md).
    if (a_before > eps && a > eps) continue;
    const double t = c.along(x);
    if (t > eps) continue;
    const double b = c.back(x);
    if (b < -eps) continue;
    const double cone = r * r - a * a - t * t;
    const double cone_eps = cone_bound_ * scale * scale;
    if (cone > cone_eps) continue;
    if (cone < -cone_eps && t < -eps && b > eps)
      return FilterVerdict::outside;
    certain = false;
  }
  return certain ? FilterVerdict::inside : FilterVerdict::uncertain;
}

}  // namespace regrasp
