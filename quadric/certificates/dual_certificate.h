// SPEC §3's dual certificate read off an exact piece LP on faceted volumes: the Farkas multipliers of
// each volume's half-spaces combined into one vector w_i per factor.
#pragma once

#include "quadric/certificates/certificate_check.h"
#include "quadric/faceted/faceted_volume.h"

#include <vector>

namespace regrasp {

// Inputs: the piece's faceted volumes and the multipliers y ≥ 0 of solve_piece (t* < 1).
// Output: w_i = −Σ_h y_h g_h over the half-spaces g·x ≥ b of the i-th volume. It is a candidate only:
// check_dual_certificate decides what it proves for the true piece.
DualCertificate dual_certificate(const std::vector<const FacetedVolume*>& volumes,
                                 const std::vector<std::vector<Rational>>& multipliers);

}  // namespace regrasp
