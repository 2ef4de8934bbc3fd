#include "quadric/decision/pruning_regions.h"

#include "core/face_geometry.h"
#include "core/rational_math.h"

#include "quadric/faceted/halfspace_filter.h"
#include "quadric/faceted/piece_lp.h"

namespace regrasp {
namespace {

void add_bound(Region& r, const Quadric& l) {
  if (auto h = halfspace(l)) r.push_back(*h);
}
void add_equality(Region& r, const Quadric& l) {
  add_bound(r, l);
  add_bound(r, Rational(-1) * l);
}

}  // namespace

std::optional<HalfSpace> halfspace(const Quadric& l) {
  if (sgn(l.b.x) == 0 && sgn(l.b.y) == 0 && sgn(l.b.z) == 0) return std::nullopt;
  const Vec3q p = primitive_integer_vector(l.b);
  const Rational lambda = dot(l.b, p) / dot(p, p);  // b = λ p, λ > 0
  return HalfSpace{p, -l.c / lambda};
}

Region patch_region(const Patch& patch) {
  Region r;
  for (const Quadric& l : patch.bounds) add_bound(r, l);
  if (patch.surface.is_affine()) add_equality(r, patch.surface);
  return r;
}

Region strip_region(const PieceBoundary& b, std::size_t k) {
  Region r = patch_region(b.strips[k]);
  const std::size_t n = b.vertices.size();
  const Vec3q& v = b.vertices[k];
  const Vec3q e = b.vertices[(k + 1) % n] - v;
  const Vec3q m = cross(b.normal, e);
  const Rational s(static_cast<int>(b.side));
  const auto [lo, hi] = sqrt_bracket(dot(e, e), 40);
  add_bound(r, affine(m - b.mu * lo * s * b.normal, v));
  add_bound(r, affine(b.mu * hi * s * b.normal - m, v));
  return r;
}

Region curve_region(const BoundaryCurve& curve) {
  Region r;
  for (const Quadric& l : curve.bounds) add_bound(r, l);
  for (const Quadric& s : curve.surfaces)
    if (s.is_affine()) add_equality(r, s);
  return r;
}

bool disjoint(const std::vector<HalfSpace>& rows, const LpFrame& frame) {
  switch (filter_halfspaces(frame, rows)) {
    case HalfSpaceFilter::nonempty_likely: return false;
    case HalfSpaceFilter::empty: return true;
    case HalfSpaceFilter::unknown: break;
  }
  FacetedVolume v;
  v.halfspaces = rows;
  return solve_piece({&v}).status == PieceStatus::empty;
}

Rational outer_bound(const Vec3q& c, const std::vector<HalfSpace>& rows, const Rational& start, const LpFrame& frame) {
  auto empty_below = [&](const Rational& beta) {  // rows ∩ {c·x ≤ β} = ∅
    std::vector<HalfSpace> w = rows;
    w.push_back(*halfspace(affine(-1 * c, Vec3q{}) + Quadric{Mat3q{}, Vec3q{}, beta}));
    return disjoint(w, frame);
  };
  Rational step = 1, out = start - step;
  while (!empty_below(out)) {
    step *= 2;
    out = start - step;
  }
  Rational in = start;
  for (int k = 0; k < 40; ++k) {
    const Rational mid = (in + out) / 2;
    (empty_below(mid) ? out : in) = mid;
  }
  return out;
}

}  // namespace regrasp
