// Internal to quadric/decision: what the algebraic decider and the focus cell geometry share — per-face
// boundaries, outer faceted volumes and the LP frame of one object at one mu, and candidate points.
#pragma once
//
// Not a public header: algebraic_decision.cpp and cell_geometry.cpp build on it (papers/exact-method.md
// §2 for pieces, §6.5 for cells).

#include "core/piece.h"
#include "core/polyhedron.h"
#include "quadric/algebraic_points.h"
#include "quadric/boundary_patches.h"
#include "quadric/decision/pruning_regions.h"
#include "quadric/faceted/faceted_volume.h"
#include "quadric/faceted/lp_frame.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

// The exact description of one object at one mu that both algebraic users read.
struct AlgebraicContext {
  Polyhedron polyhedron;
  Rational mu;
  std::vector<std::array<PieceBoundary, 2>> boundaries;  // per face, [above, below]
  std::vector<FacetedUnionVolumes> outer;                // 8, 16, 32, 64 facets
  LpFrame frame;                                         // for the pruning LPs' double filter

  AlgebraicContext(const Polyhedron& p, const Rational& m);
  const PieceBoundary& boundary(std::size_t face, Side s) const { return boundaries[face][s == Side::above ? 0 : 1]; }
  const PieceBoundary& boundary(const PieceFace& f) const { return boundary(f.face, f.side); }
};

// A candidate point: rational (corners, a rational line meeting a plane) or algebraic.
struct Candidate {
  std::optional<Vec3q> rational;
  std::optional<AlgebraicPoint> algebraic;

  int sign(const Quadric& q) const { return rational ? sign_at(q, *rational) : algebraic->sign(q); }
  // Exact sign of c·this − c·other.
  int compare_along(const Vec3q& c, const Candidate& other) const;
  // The coordinates to `digits` decimals (midpoints of enclosures).
  Vec3q approximation(int digits) const;
};

Candidate rational_candidate(const Vec3q& x);
// Degree-1 points are rational; others are tested for rationality only when chosen as a witness.
Candidate algebraic_candidate(AlgebraicPoint p);
// The same point, exactly.
bool same_point(const Candidate& a, const Candidate& b);
// The witness reported among points found in a piece: the first rational one, else the first.
// Precondition: `points` is not empty.
const Candidate& preferred_witness(const std::vector<Candidate>& points);

// A surface carrying patches of a piece or cell, identical ones merged.
struct Surface {
  Quadric q;
  std::string key;              // quadric_key(q), names the systems formed with it
  std::size_t face;             // surfaces of one face are never combined with each other
  std::vector<Region> regions;  // one per patch carried (both sides of a face listed twice)
};

// The structure the faces `bounds` give pairs of surfaces (papers/exact-method.md §4): systems that are
// positive-dimensional, or have only known points, by construction.
//
// Both surfaces contain a face edge and are cylinders along it meeting exactly in its line.
bool structural_pair(const std::vector<const PieceBoundary*>& bounds, const Quadric& a, const Quadric& b);
// A vertex of the faces about which both surfaces are homogeneous: their common curve is a union of
// lines through it (shared apexes).
std::optional<Vec3q> common_apex(const std::vector<const PieceBoundary*>& bounds, const Quadric& a, const Quadric& b);
bool common_apex(const std::vector<const PieceBoundary*>& bounds, const Quadric& a, const Quadric& b, const Quadric& c);

}  // namespace regrasp
