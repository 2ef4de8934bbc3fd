// The boundary of a convex piece P^s = F ⊕ (sK) (SPEC §3) as exact patches: the face polygon, one edge
// strip per polygon edge, one cone sector per vertex, and the curves where patches meet.
#pragma once
//
// Every surface is a rational quadric oriented so that P^s lies on its side Q ≤ 0 near the patch; every
// patch, curve and plane region is cut out by affine forms ℓ ≥ 0 (quadrics with A = 0). Derivations, and
// why a strip is kept as a rational plane pair: papers/exact-method.md §1.
// Inputs: a polyhedron, a face id, mu > 0, a side. Output: PieceBoundary.

#include "core/location.h"
#include "core/polyhedron.h"
#include "core/union_volume.h"
#include "quadric/quadric.h"

#include <array>
#include <cstddef>
#include <vector>

namespace regrasp {

enum class PatchKind { face, edge_strip, vertex_cone };

// {surface = 0} ∩ {ℓ ≥ 0 for every ℓ in bounds}.
struct Patch {
  PatchKind kind;
  std::size_t index;            // edge k (v_k → v_{k+1}) or vertex k; 0 for the face polygon
  Quadric surface;
  std::vector<Quadric> bounds;  // affine
};

enum class CurveKind { face_edge, generator_ray };

// {surfaces[0] = 0} ∩ {surfaces[1] = 0} ∩ {ℓ ≥ 0}: a segment or a ray, as two rational surfaces that meet
// transversally along it (never the tangent pair strip/cone), which is what the algebra needs.
struct BoundaryCurve {
  CurveKind kind;
  std::size_t index;            // face edge k; generator ray at vertex k
  std::size_t strip;            // the edge whose strip the curve bounds (k for a face edge)
  std::array<Quadric, 2> surfaces;
  std::vector<Quadric> bounds;  // affine
};

struct PieceBoundary {
  std::size_t face;
  Side side;
  Rational mu;
  Vec3q normal;                     // N, the face's internal normal
  std::vector<Vec3q> vertices;      // v_k in the face's order (CCW seen from outside)
  Quadric height;                   // s (x − v_0)·N, ≥ 0 on P^s
  // Plane regions, per edge k (e_k = v_{k+1} − v_k, m_k = N × e_k the outward in-plane edge normal):
  std::vector<Quadric> outward;     // (x − v_k)·m_k:  > 0 beyond the line of edge k
  std::vector<Quadric> from_start;  // (x − v_k)·e_k
  std::vector<Quadric> to_end;      // (v_{k+1} − x)·e_k
  Patch face_patch;                 // the polygon F at h = 0
  std::vector<Patch> strips;        // strip k on ((x−v_k)·m_k)² − mu²|e_k|²((x−v_k)·N)² = 0
  std::vector<Patch> cones;         // cone k on |N|²|x−v_k|² − (1+mu²)((x−v_k)·N)² = 0
  std::vector<BoundaryCurve> curves;  // face edge k, then the rays at v_k before and after: per k, 3 curves
};

// Inputs: face `face` of `p` (convex, vertices CCW from outside, N its internal normal), mu > 0, side.
PieceBoundary piece_boundary(const Polyhedron& p, std::size_t face, const Rational& mu, Side side);

// The containment predicates below work for any exactly known point through `sign_of(q)`, the sign
// (-1, 0, +1) of the quadric q there: rational points (sign_at) and AlgebraicPoint::sign alike.

// The patch (or curve) contains the point: its surfaces vanish and every bound is ≥ 0.
template <class SignOf>
bool patch_contains(const Patch& patch, SignOf&& sign_of) {
  if (sign_of(patch.surface) != 0) return false;
  for (const Quadric& l : patch.bounds)
    if (sign_of(l) < 0) return false;
  return true;
}

template <class SignOf>
bool curve_contains(const BoundaryCurve& curve, SignOf&& sign_of) {
  if (sign_of(curve.surfaces[0]) != 0 || sign_of(curve.surfaces[1]) != 0) return false;
  for (const Quadric& l : curve.bounds)
    if (sign_of(l) < 0) return false;
  return true;
}

// The point's place in P^s, decided from the patches alone: the nearest point of F to π(x) lies in F,
// in an edge region (then the strip decides) or in a vertex region (then the cone decides).
template <class SignOf>
Location locate_in_piece(const PieceBoundary& piece, SignOf&& sign_of) {
  const int h = sign_of(piece.height);
  if (h < 0) return Location::outside;
  const std::size_t n = piece.vertices.size();
  auto decide = [](int q) { return q < 0 ? Location::inside : q == 0 ? Location::boundary : Location::outside; };
  auto in_vertex_region = [&](std::size_t k) {
    return sign_of(piece.to_end[(k + n - 1) % n]) <= 0 && sign_of(piece.from_start[k]) <= 0;
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (sign_of(piece.outward[k]) <= 0) continue;
    if (h == 0) return Location::outside;  // in the plane of F but not in F
    if (sign_of(piece.from_start[k]) < 0) {
      if (in_vertex_region(k)) return decide(sign_of(piece.cones[k].surface));
    } else if (sign_of(piece.to_end[k]) < 0) {
      if (in_vertex_region((k + 1) % n)) return decide(sign_of(piece.cones[(k + 1) % n].surface));
    } else {
      return decide(sign_of(piece.strips[k].surface));
    }
    // Beyond edge k's line but in no region of edge k: a later edge's region holds π(x).
  }
  return h == 0 ? Location::boundary : Location::inside;  // π(x) ∈ F
}

}  // namespace regrasp
