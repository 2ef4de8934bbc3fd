// A faceted union-volume piece P^s(faceted) = F ⊕ s C, C an inner or outer pyramid of the friction cone,
// as the half-spaces of its facets (H-representation; derivation and proof: papers/faceted.md §2).
//
// Facets of F ⊕ sC: the face plane (s h >= 0), one per pyramid facet f (s f·x >= min_F s f·v), and one
// per generator r and polygon edge e where g = ±(r × e) supports both (g in (sC)*, e minimises g on F).
#pragma once

#include "core/polyhedron.h"
#include "core/union_volume.h"
#include "quadric/faceted/faceted_pyramid.h"

#include <cstddef>
#include <vector>

namespace regrasp {

// {x : normal·x >= offset}, normal a primitive integer vector.
struct HalfSpace {
  Vec3q normal;
  Rational offset;
};

struct FacetedVolume {
  std::size_t face = 0;
  Side side = Side::above;
  std::vector<HalfSpace> halfspaces;  // every facet once (no redundant ones)
};

// Inputs: polyhedron (face convex, internal normal), face, side, a pyramid about the face's normal.
FacetedVolume faceted_volume(const Polyhedron& polyhedron, std::size_t face, Side side,
                             const FacetedPyramid& pyramid);

// Exact membership: inside iff every inequality is strict, boundary iff all hold and one is tight.
Location locate(const FacetedVolume& volume, const Vec3q& x);

// The faceted volumes of every face and side of an object for one pyramid kind and facet count.
class FacetedUnionVolumes {
 public:
  FacetedUnionVolumes(const Polyhedron& polyhedron, const Rational& mu, std::size_t facets, PyramidKind kind);
  const FacetedVolume& volume(std::size_t face, Side side) const {
    return volumes_[2 * face + (side == Side::above ? 0 : 1)];
  }
  std::size_t facets() const { return facets_; }
  PyramidKind kind() const { return kind_; }

 private:
  std::size_t facets_;
  PyramidKind kind_;
  std::vector<FacetedVolume> volumes_;
};

}  // namespace regrasp
