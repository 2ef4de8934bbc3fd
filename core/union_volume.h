// The union volume U of a face (paper Definition 2, SPEC §3): every x whose inverted double
// friction cone meets the face, U = P+ ∪ P-, P± = F ⊕ (±K). Membership is decided exactly.
//
// With h' = (x - v_0)·N the scaled height: x in U iff dist(pi(x), F)^2 |N|^2 <= mu^2 h'^2, and
// P± = U ∩ {±h' >= 0}. Derivation, boundary cases and the filter's proof: papers/union-volume.md.
#pragma once

#include "core/face_regions.h"
#include "core/location.h"
#include "core/union_volume_filter.h"

#include <cstddef>
#include <vector>

namespace regrasp {

enum class Side { above = 1, below = -1 };  // P+ (h >= 0, inside the object's side) and P- (h <= 0)

class UnionVolume {
 public:
  // mu >= 0 (InputError otherwise); the face must be convex with its internal normal.
  UnionVolume(const Polyhedron& polyhedron, std::size_t face, const Rational& mu);

  // x in U. `boundary` iff x is on the boundary of the closed set U: the inequality is an equality
  // and pi(x) is not inside the open polygon (on the plane, U holds exactly F, whose relative
  // interior is interior to U).
  Location locate(const Vec3q& x) const;
  // x in P± = U ∩ {±h >= 0}. On the plane P± holds exactly F, all of it boundary.
  Location locate(const Vec3q& x, Side side) const;
  // Fast membership for points given exactly as doubles (the sampling hot path): the certified
  // filter, with the exact test behind it. Closed set: boundary counts as inside.
  bool contains(const Vec3d& x) const {
    const FilterVerdict v = filter_(x);
    return v == FilterVerdict::uncertain ? contains_exactly(x) : v == FilterVerdict::inside;
  }

  std::size_t face() const { return face_; }
  const Rational& mu() const { return mu_; }
  const FacePolygon& polygon() const { return polygon_; }
  const UnionVolumeFilter& filter() const { return filter_; }

 private:
  bool contains_exactly(const Vec3d& x) const;

  // Integer weights turning mu^2 h'^2 - dist^2 |N|^2 into sign(w_h H^2 - w_a A^2 [- w_t T^2]) in the
  // integer form values H, A = inward_i, T = along_i at an IntegerPoint (papers/union-volume.md §1).
  struct CornerWeights {
    Integer strip_h, strip_a, cone_h, cone_a, cone_t;
  };

  std::size_t face_;
  Rational mu_;
  FacePolygon polygon_;
  std::vector<CornerWeights> weights_;
  UnionVolumeFilter filter_;
};

}  // namespace regrasp
