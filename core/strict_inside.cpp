#include "core/strict_inside.h"

#include <cmath>

namespace regrasp {
namespace {

constexpr double kUnit = 0x1p-53;
constexpr double kMaxMagnitude = 0x1p500;  // products and sums stay far from overflow
constexpr double kTiny = 0x1p-900;         // covers the absolute error of underflowing operations

}  // namespace

HeightFilter::HeightFilter(const FacePolygon& polygon)
    : nx_(polygon.normal.x.get_d()),
      ny_(polygon.normal.y.get_d()),
      nz_(polygon.normal.z.get_d()),
      offset_(Rational(dot(polygon.normal, polygon.corners[0])).get_d()) {}

int HeightFilter::sign(const Vec3d& x) const {
  // Conversions (truncation) are within 2u relatively, each of the 3 products and 3 sums within 2u in
  // any rounding mode, so |h~ - h'| <= ((1+2u)^2 (1+2u)^3 - 1) S < 11u S with S = sum |n_k x_k| + |offset|;
  // S computed in doubles is within 5u of itself, so 16u S~ + kTiny is a bound.
  if (!(std::fabs(x.x) <= kMaxMagnitude && std::fabs(x.y) <= kMaxMagnitude && std::fabs(x.z) <= kMaxMagnitude))
    return 0;
  const double h = nx_ * x.x + ny_ * x.y + nz_ * x.z - offset_;
  const double s = std::fabs(nx_ * x.x) + std::fabs(ny_ * x.y) + std::fabs(nz_ * x.z) + std::fabs(offset_);
  const double bound = 16 * kUnit * s + kTiny;
  return h > bound ? 1 : h < -bound ? -1 : 0;
}

bool StrictInsideTest::operator()(const Vec3d& x, Side side) const {
  const int s = height_.sign(x) * static_cast<int>(side);
  if (s < 0) return false;
  if (s > 0) {
    const FilterVerdict v = volume_->filter()(x);
    if (v == FilterVerdict::inside) return true;
    if (v == FilterVerdict::outside) return false;
  }
  const Vec3q q{rational_from_double(x.x), rational_from_double(x.y), rational_from_double(x.z)};
  return volume_->locate(q, side) == Location::inside;
}

}  // namespace regrasp
