// A rational point in every factor of a piece (closed P_i^{s_i}), sought among the points where
// touching pieces meet: the corners the piece's faces share, then points of their shared edges.
#pragma once
//
// Faces sharing a polyhedron vertex all contain it, so every piece of them holds it (SPEC §3); two
// faces sharing an edge hold the whole edge. Each candidate is checked exactly with UnionVolume::locate.

#include "core/union_volume.h"
#include "quadric/certificates/certificate_check.h"

#include <optional>
#include <vector>

namespace regrasp {

// x in every factor (locate != outside).
bool in_every_factor(const std::vector<UnionVolume>& volumes, const std::vector<PieceFace>& piece, const Vec3q& x);

// The first of `first` (if given), the polyhedron vertices of the piece's faces (those on more factors
// first), and the midpoints of edges two factors' faces share, that is in every factor.
std::optional<Vec3q> touching_witness(const Polyhedron& polyhedron, const std::vector<UnionVolume>& volumes,
                                      const std::vector<PieceFace>& piece, const std::vector<Vec3q>& first);

}  // namespace regrasp
