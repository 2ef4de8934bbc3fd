// SPEC §3 dual certificates built from the double piece LP's optimal basis: rounded from its double
// multipliers (for sigma < 0), or exact from the basis rows' integer normals (for sigma = 0).
#pragma once
//
// Neither is trusted: the caller accepts a certificate only after checking it. A basis row of factor i
// stands for the exact half-space exact_row(row, its kind, polyhedron, factor i) (faceted_rows.h).

#include "quadric/certificates/certificate_check.h"
#include "quadric/certificates/certificate_filter.h"
#include "quadric/faceted/double_piece_lp.h"
#include "quadric/faceted/faceted_rows.h"

#include <optional>
#include <vector>

namespace regrasp {

// Where a row of the piece LP comes from: the factor of the piece whose faceted volume it belongs to.
struct RowOrigin {
  std::size_t factor;
  RowKind kind;
};

// w_i = -sum_k y_k a_k over the basis rows of factor i (a_k = g/|g|_1 in doubles), scaled and rounded to
// integers below 2^41 and made to sum exactly to 0 by setting the largest w from the others.
// nullopt if the multipliers vanish.
std::optional<std::vector<IntegerVector>> rounded_certificate(const DoubleLpSolution& solution, std::span<const LpRow> rows,
                                                             const std::vector<RowOrigin>& origins,
                                                             std::size_t factors);

// The basis rows as exact half-spaces, with the factor each belongs to; nullopt if the basis holds the
// row t <= 1.
struct ExactBasis {
  std::array<HalfSpace, 4> rows;
  std::array<std::size_t, 4> factors;
};
std::optional<ExactBasis> exact_basis(const DoubleLpSolution& solution, std::span<const LpRow> rows,
                                      const std::vector<RowOrigin>& origins, const Polyhedron& polyhedron,
                                      const std::vector<PieceFace>& piece);

// The exact kernel y of the 3x4 matrix of the basis normals g (cofactors), signed y >= 0, and
// w_i = -sum_k y_k g_k. nullopt if the kernel is not one-dimensional or has mixed signs.
std::optional<DualCertificate> kernel_certificate(const ExactBasis& basis, std::size_t factors);

// The point where three independent basis rows are tight (t = 0): a touching witness candidate.
std::optional<Vec3q> basis_vertex(const ExactBasis& basis);

}  // namespace regrasp
