// The independent checker of SPEC §3's dual certificates for a convex piece S = ∩ P_i^{s_i} of the
// TRUE (quadric) union volumes: plain rational arithmetic, nothing shared with the solvers.
//
// w_i with sum w_i = 0, each in the polar cone of s_i K_i (-s_i w_i·N_i >= 0 and
// (1 + mu^2)(w_i·N_i)^2 >= mu^2 |w_i|^2 |N_i|^2), and sigma = sum_i max_{v in F_i} w_i·v:
// sigma < 0 proves S empty; sigma = 0 with some w_i != 0 puts S in a plane (no interior).
#pragma once

#include "core/piece.h"
#include "core/polyhedron.h"
#include "core/union_volume.h"

#include <cstddef>
#include <vector>

namespace regrasp {

struct DualCertificate {
  std::vector<Vec3q> w;  // one per piece face, in the piece's order
};

enum class DualCheck { proves_empty, proves_no_interior, invalid };

const char* to_string(DualCheck check);

// Inputs: the polyhedron, mu > 0, the piece's faces and sides, a certificate of the same length.
DualCheck check_dual_certificate(const Polyhedron& polyhedron, const Rational& mu, const std::vector<PieceFace>& piece,
                                 const DualCertificate& certificate);

}  // namespace regrasp
