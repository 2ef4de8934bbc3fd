// The fast path (papers/exact-method.md, "The fast path"): per facet count m = 8, 16, 32, 64, one double
// LP on the outer faceted piece and, if needed, one on the inner; every answer verified exactly. What it
// leaves open goes to the algebraic path.
#include "quadric/decision/piece_decision.h"

#include "core/strict_inside.h"
#include "quadric/certificates/basis_certificate.h"
#include "quadric/certificates/certificate_filter.h"
#include "quadric/certificates/dual_certificate.h"
#include "quadric/certificates/edge_certificate.h"
#include "quadric/certificates/no_interior_certificate.h"
#include "quadric/certificates/touching_witness.h"
#include "quadric/decision/algebraic_decision.h"
#include "quadric/faceted/faceted_rows.h"
#include "quadric/faceted/lp_frame.h"

#include <mutex>

namespace regrasp {
namespace {

constexpr std::size_t kFacetCounts[] = {8, 16, 32, 64, 256, 1024};
constexpr std::size_t kLevels = std::size(kFacetCounts);
// Routing thresholds on the LP's t' (object scaled into [-1, 1]^3): which certificate to try. They
// decide nothing: a wrong route only costs a failed verification.
constexpr double kInteriorRoute = 1e-9;
constexpr double kEmptyRoute = -1e-9;
// The outer LP stops once its dual bound shows t* < kEarlyStop: deep enough for a rounded certificate.
constexpr double kEarlyStop = -1e-6;

std::size_t slot(const PieceFace& p) { return 2 * p.face + (p.side == Side::above ? 0 : 1); }

// One facet count: per face, side and pyramid kind, the double rows and the exact faceted volume (for the
// exact LP), each built when first needed.
class Level {
 public:
  Level(const Polyhedron& polyhedron, const Rational& mu, std::size_t m, const LpFrame& frame)
      : polyhedron_(&polyhedron), frame_(&frame), mu_(mu), mu_d_(mu.get_d()), m_(m),
        size_(4 * polyhedron.faces.size()), once_(new std::once_flag[2 * size_]), rows_(size_), exact_(size_) {}
  const FacetedRows& rows(PyramidKind kind, const PieceFace& p) const {
    const std::size_t i = index(kind, p);
    std::call_once(once_[i], [&] { rows_[i] = faceted_rows(*frame_, *polyhedron_, p.face, p.side, mu_d_, m_, kind); });
    return rows_[i];
  }
  const FacetedVolume& exact(PyramidKind kind, const PieceFace& p) const {
    const std::size_t i = index(kind, p);
    std::call_once(once_[size_ + i], [&] {
      exact_[i] = faceted_volume(*polyhedron_, p.face, p.side,
                                 faceted_pyramid(polyhedron_->faces[p.face].normal, mu_, m_, kind));
    });
    return exact_[i];
  }

 private:
  static std::size_t index(PyramidKind kind, const PieceFace& p) {
    return 2 * slot(p) + (kind == PyramidKind::inner ? 0 : 1);
  }
  const Polyhedron* polyhedron_;
  const LpFrame* frame_;
  Rational mu_;
  double mu_d_;
  std::size_t m_, size_;
  std::unique_ptr<std::once_flag[]> once_;
  mutable std::vector<FacetedRows> rows_;
  mutable std::vector<FacetedVolume> exact_;
};

// The rows of a piece's faceted volumes, concatenated, and the factor of each.
struct PieceRows {
  std::vector<LpRow> rows;
  std::vector<RowOrigin> origins;
  void assign(const Level& level, PyramidKind kind, const std::vector<PieceFace>& piece) {
    rows.clear();
    origins.clear();
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const FacetedRows& r = level.rows(kind, piece[i]);
      rows.insert(rows.end(), r.rows.begin(), r.rows.end());
      for (const RowKind& k : r.kinds) origins.push_back({i, k});
    }
  }
};

PieceDecision interior(const Vec3q& x) { return {PieceStatus::interior, PiecePath::fast, x, {}, {}, {}}; }
PieceDecision empty(DualCertificate c) { return {PieceStatus::empty, PiecePath::fast, {}, {}, std::move(c), {}}; }
PieceDecision touching(const Vec3q& x, DualCertificate c) {
  return {PieceStatus::touching, PiecePath::fast, x, {}, std::move(c), {}};
}

Vec3q exact(const Vec3d& x) { return {rational_from_double(x.x), rational_from_double(x.y), rational_from_double(x.z)}; }

}  // namespace

struct PieceDecider::Impl {
  Polyhedron polyhedron;
  Rational mu;
  DecisionMode mode;
  std::vector<UnionVolume> volumes;
  std::vector<StrictInsideTest> strictly_inside;  // per face
  LpFrame frame;
  DualCertificateFilter certificate_filter;
  mutable std::array<std::once_flag, kLevels> level_once;
  mutable std::array<std::unique_ptr<Level>, kLevels> levels;
  // Pair cache: most empty pieces already have an empty two-factor sub-piece, shared by many pieces.
  struct Pair {
    std::once_flag once;
    bool empty = false;
    std::array<IntegerVector, 2> w;  // proves {first, second} empty, checked
  };
  mutable std::vector<Pair> pairs;  // index slot_a * 2n + slot_b, slot_a < slot_b
  mutable std::once_flag algebraic_once;
  mutable std::unique_ptr<AlgebraicPieceDecider> algebraic;

  Impl(const Polyhedron& p, const Rational& m, DecisionMode d)
      : polyhedron(p), mu(m), mode(d), frame(lp_frame(p)), certificate_filter(p, m) {
    for (std::size_t f = 0; f < p.faces.size(); ++f) volumes.emplace_back(polyhedron, f, mu);
    for (const UnionVolume& v : volumes) strictly_inside.emplace_back(v);
    pairs = std::vector<Pair>(4 * p.faces.size() * p.faces.size());
  }

  const Pair& pair(const PieceFace& a, const PieceFace& b) const;
  std::optional<PieceDecision> empty_by_pairs(const std::vector<PieceFace>& piece) const;

  const Level& level(std::size_t k) const {
    std::call_once(level_once[k], [&] { levels[k] = std::make_unique<Level>(polyhedron, mu, kFacetCounts[k], frame); });
    return *levels[k];
  }

  PieceDecision decide_algebraically(const std::vector<PieceFace>& piece) const {
    std::call_once(algebraic_once, [&] { algebraic = std::make_unique<AlgebraicPieceDecider>(polyhedron, mu); });
    PieceDecision d = algebraic->decide(piece);
    d.path = PiecePath::algebraic;
    return d;
  }

  bool strictly_in_piece(const Vec3d& x, const std::vector<PieceFace>& piece) const {
    for (const PieceFace& p : piece)
      if (!strictly_inside[p.face](x, p.side)) return false;
    return true;
  }

  std::optional<PieceDecision> decide_fast(const std::vector<PieceFace>& piece) const;
  std::optional<PieceDecision> settle_flat(const std::vector<PieceFace>& piece, const Level& level,
                                           const DualCertificate& flat, const std::vector<Vec3q>& candidates) const;
  std::optional<PieceDecision> settle_exactly(const std::vector<PieceFace>& piece, const Level& level,
                                              std::optional<DualCertificate>& flat) const;
};

// A certificate proving no interior is known: touching if a witness is found among `candidates`, the
// corners and shared edges (touching_witness), or the inner faceted piece's vertex when it has no
// interior either (inner ⊆ true piece, so that point is in every factor; checked anyway).
std::optional<PieceDecision> PieceDecider::Impl::settle_flat(const std::vector<PieceFace>& piece, const Level& level,
                                                             const DualCertificate& flat,
                                                             const std::vector<Vec3q>& candidates) const {
  if (const std::optional<Vec3q> x = touching_witness(polyhedron, volumes, piece, candidates)) return touching(*x, flat);
  thread_local PieceRows rows;
  rows.assign(level, PyramidKind::inner, piece);
  const DoubleLpSolution in = solve_piece_lp(rows.rows);
  if (in.solved && (in.t > kInteriorRoute || in.t < kEmptyRoute)) return std::nullopt;
  if (in.solved)
    if (const std::optional<ExactBasis> basis = exact_basis(in, rows.rows, rows.origins, polyhedron, piece))
      if (const std::optional<Vec3q> v = basis_vertex(*basis); v && in_every_factor(volumes, piece, *v))
        return touching(*v, flat);
  std::vector<const FacetedVolume*> inner;
  for (const PieceFace& p : piece) inner.push_back(&level.exact(PyramidKind::inner, p));
  const PieceSolution s = solve_piece(inner);
  if (s.status == PieceStatus::touching && in_every_factor(volumes, piece, s.point)) return touching(s.point, flat);
  return std::nullopt;
}

// The exact piece LP on the outer faceted piece (CGAL): for what the double LP's basis could not certify.
std::optional<PieceDecision> PieceDecider::Impl::settle_exactly(const std::vector<PieceFace>& piece, const Level& level,
                                                                std::optional<DualCertificate>& flat) const {
  std::vector<const FacetedVolume*> outer;
  for (const PieceFace& p : piece) outer.push_back(&level.exact(PyramidKind::outer, p));
  const PieceSolution s = solve_piece(outer);
  if (s.status == PieceStatus::interior) {
    bool strict = true;
    for (const PieceFace& p : piece) strict = strict && volumes[p.face].locate(s.point, p.side) == Location::inside;
    return strict ? std::optional(interior(s.point)) : std::nullopt;
  }
  DualCertificate c = dual_certificate(outer, s.multipliers);
  const DualCheck check = check_dual_certificate(polyhedron, mu, piece, c);
  if (check == DualCheck::proves_empty) return empty(std::move(c));
  if (check != DualCheck::proves_no_interior) return std::nullopt;
  if (!flat) flat = std::move(c);
  return settle_flat(piece, level, *flat, {s.point});
}

// The two-factor piece {a, b} (slot(a) < slot(b)), tried once for emptiness with the m = 8 outer LP.
const PieceDecider::Impl::Pair& PieceDecider::Impl::pair(const PieceFace& a, const PieceFace& b) const {
  Pair& entry = pairs[slot(a) * 2 * polyhedron.faces.size() + slot(b)];
  std::call_once(entry.once, [&] {
    const std::vector<PieceFace> piece{a, b};
    thread_local PieceRows rows;
    rows.assign(level(0), PyramidKind::outer, piece);
    const DoubleLpSolution out = solve_piece_lp(rows.rows, kEarlyStop);
    if (!out.solved || !(out.t < kEmptyRoute)) return;
    const auto w = rounded_certificate(out, rows.rows, rows.origins, 2);
    if (!w || !(certificate_filter.proves_empty(piece, *w) ||
                check_dual_certificate(polyhedron, mu, piece, dual_certificate(*w)) == DualCheck::proves_empty))
      return;
    entry.empty = true;
    entry.w = {(*w)[0], (*w)[1]};
  });
  return entry;
}

// Empty if an empty two-factor sub-piece is known: its certificate, zero on the other factors, is one
// for the piece (the zero vectors add nothing to sum w nor to sigma).
std::optional<PieceDecision> PieceDecider::Impl::empty_by_pairs(const std::vector<PieceFace>& piece) const {
  for (std::size_t i = 0; i < piece.size(); ++i)
    for (std::size_t j = i + 1; j < piece.size(); ++j) {
      if (piece[i].face == piece[j].face) continue;
      const bool ordered = slot(piece[i]) < slot(piece[j]);
      const Pair& p = ordered ? pair(piece[i], piece[j]) : pair(piece[j], piece[i]);
      if (!p.empty) continue;
      std::vector<IntegerVector> w(piece.size(), IntegerVector{0, 0, 0});
      w[i] = p.w[ordered ? 0 : 1];
      w[j] = p.w[ordered ? 1 : 0];
      return empty(dual_certificate(w));
    }
  return std::nullopt;
}

std::optional<PieceDecision> PieceDecider::Impl::decide_fast(const std::vector<PieceFace>& piece) const {
  if (piece.size() > 2)
    if (std::optional<PieceDecision> d = empty_by_pairs(piece)) return d;
  std::optional<DualCertificate> flat = same_face_certificate(polyhedron, piece);
  if (flat && check_dual_certificate(polyhedron, mu, piece, *flat) != DualCheck::proves_no_interior) flat.reset();
  thread_local PieceRows rows;
  for (std::size_t k = 0; k < kLevels; ++k) {
    const Level& lv = level(k);
    rows.assign(lv, PyramidKind::outer, piece);
    const DoubleLpSolution out = solve_piece_lp(rows.rows, kEarlyStop);
    if (!out.solved) {
      if (std::optional<PieceDecision> d = settle_exactly(piece, lv, flat)) return d;
      continue;
    }
    if (out.t > kInteriorRoute) {
      if (flat) continue;  // the outer piece is fatter than the flat true one: refine
      const Vec3d x = frame.to_world(out.x);
      if (strictly_in_piece(x, piece)) return interior(exact(x));
      rows.assign(lv, PyramidKind::inner, piece);
      const DoubleLpSolution in = solve_piece_lp(rows.rows);
      if (in.solved && in.t > kInteriorRoute) {
        const Vec3d xi = frame.to_world(in.x);
        if (strictly_in_piece(xi, piece)) return interior(exact(xi));
      }
      continue;
    }
    if (out.t < kEmptyRoute) {
      if (const auto w = rounded_certificate(out, rows.rows, rows.origins, piece.size())) {
        if (certificate_filter.proves_empty(piece, *w)) return empty(dual_certificate(*w));
        DualCertificate c = dual_certificate(*w);
        if (check_dual_certificate(polyhedron, mu, piece, c) == DualCheck::proves_empty) return empty(std::move(c));
      }
    }
    // t* ~ 0 (or a rounded certificate that failed): the basis's exact dual, a witness where its rows meet.
    if (const std::optional<ExactBasis> basis = exact_basis(out, rows.rows, rows.origins, polyhedron, piece))
      if (std::optional<DualCertificate> c = kernel_certificate(*basis, piece.size())) {
        const DualCheck check = check_dual_certificate(polyhedron, mu, piece, *c);
        if (check == DualCheck::proves_empty) return empty(std::move(*c));
        if (check == DualCheck::proves_no_interior) {
          if (!flat) flat = std::move(*c);
          std::vector<Vec3q> first;
          if (std::optional<Vec3q> v = basis_vertex(*basis)) first.push_back(*v);
          if (std::optional<PieceDecision> d = settle_flat(piece, lv, *flat, first)) return d;
          continue;
        }
      }
    if (std::optional<PieceDecision> d = settle_exactly(piece, lv, flat)) return d;
  }
  // Left open by every facet count: an exact tangency along a shared edge has a rational certificate
  // when its direction is rational, and the edge's corners are then witnesses.
  if (!flat) flat = edge_certificate(polyhedron, mu, piece);
  if (flat)
    if (const std::optional<Vec3q> x = touching_witness(polyhedron, volumes, piece, {})) return touching(*x, *flat);
  return std::nullopt;
}

PieceDecider::PieceDecider(const Polyhedron& polyhedron, const Rational& mu, DecisionMode mode)
    : impl_(std::make_unique<Impl>(polyhedron, mu, mode)) {}

PieceDecider::~PieceDecider() = default;

PieceDecision PieceDecider::decide(const std::vector<PieceFace>& piece) const {
  if (impl_->mode == DecisionMode::fast_then_algebraic)
    if (std::optional<PieceDecision> d = impl_->decide_fast(piece)) return std::move(*d);
  return impl_->decide_algebraically(piece);
}

}  // namespace regrasp
