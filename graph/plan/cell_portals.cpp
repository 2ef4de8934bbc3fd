#include "graph/plan/cell_portals.h"

#include "core/face_regions.h"
#include "quadric/faceted/faceted_rows.h"

#include <algorithm>
#include <cmath>

namespace regrasp {
namespace {

// The proposer's room: an LP slack below this (in the frame's units) is not worth an exact check.
constexpr double kRoom = 1e-9;
constexpr int kMaxHalvings = 200;

Vec3d to_double(const Vec3q& v) { return {v.x.get_d(), v.y.get_d(), v.z.get_d()}; }
Vec3d unit(const Vec3d& v) { return (1 / std::sqrt(dot(v, v))) * v; }

LpRow plane_row(const Vec3d& a, double b, const Vec3d& origin, const Vec3d& e1, const Vec3d& e2) {
  return {{dot(a, e1), dot(a, e2), 0}, b - dot(a, origin)};
}

}  // namespace

std::optional<PiecePattern> strict_piece_pattern(const GraspVolumes& volumes, const Vec3q& x) {
  PiecePattern pattern = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    if (volumes[j]->locate(x) != Location::inside) return std::nullopt;
    const int s = sgn(scaled_height(volumes[j]->polygon(), x));
    if (s == 0) return std::nullopt;
    if (s < 0) pattern |= PiecePattern{1} << j;
  }
  return pattern;
}

std::optional<Portal> portal_at(const GraspVolumes& volumes, std::size_t slot, const Vec3q& x,
                                std::optional<Rational> reach) {
  const FacePolygon& face = volumes[slot]->polygon();
  if (sgn(scaled_height(face, x)) != 0) return std::nullopt;
  if (plane_region(face, integer_point(x)).kind != PlaneRegion::Kind::interior) return std::nullopt;
  const PiecePattern bit = PiecePattern{1} << slot;
  PiecePattern pattern = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    if (j == slot) continue;
    if (volumes[j]->locate(x) != Location::inside) return std::nullopt;
    const int s = sgn(scaled_height(volumes[j]->polygon(), x));
    if (s == 0) return std::nullopt;
    if (s < 0) pattern |= PiecePattern{1} << j;
  }
  // Start from a step of about `reach` (default: the polygon's first edge) and halve: x is interior to the
  // open sets int P_j^{s_j}, so some 2^-k puts both nudges inside.
  if (!reach || sgn(*reach) <= 0) {
    const Vec3q& e = face.edges[0];
    reach = abs(e.x) + abs(e.y) + abs(e.z);
  }
  const Vec3q& n = face.normal;
  const Rational n1 = abs(n.x) + abs(n.y) + abs(n.z);
  Rational eps(1);
  while (eps * n1 > *reach) eps /= 2;
  while (eps * n1 * 2 <= *reach) eps *= 2;
  for (int k = 0; k < kMaxHalvings; ++k, eps /= 2) {
    const Vec3q above = x + eps * n, below = x - eps * n;
    if (strict_piece_pattern(volumes, above) == pattern && strict_piece_pattern(volumes, below) == (pattern | bit))
      return Portal{slot, x, above, below, pattern};
  }
  return std::nullopt;
}

PortalFinder::PortalFinder(const Polyhedron& polyhedron, const Rational& mu, std::size_t facets)
    : polyhedron_(polyhedron), mu_(mu.get_d()), facets_(facets), frame_(lp_frame(polyhedron)) {}

const std::vector<LpRow>& PortalFinder::rows(std::size_t face, Side side) {
  auto [it, fresh] = rows_.try_emplace({face, static_cast<int>(side)});
  if (fresh) it->second = faceted_rows(frame_, polyhedron_, face, side, mu_, facets_, PyramidKind::inner).rows;
  return it->second;
}

bool PortalFinder::reaches(const UnionVolume& face, const UnionVolume& other, Side side) {
  auto [it, fresh] = reaches_.try_emplace({face.face(), other.face(), static_cast<int>(side)}, false);
  if (fresh)
    for (const Vec3q& c : face.polygon().corners)
      it->second = it->second || sgn(scaled_height(other.polygon(), c)) == static_cast<int>(side);
  return it->second;
}

std::optional<Portal> PortalFinder::find(const GraspVolumes& volumes, PiecePattern pattern, std::size_t slot) {
  const PiecePattern bit = PiecePattern{1} << slot;
  pattern &= ~bit;
  const FacePolygon& face = volumes[slot]->polygon();
  // Exact pruning: x* in F_slot with s_j h_j(x*) > 0 needs a corner of F_slot strictly on that side of
  // plane j (on a convex object, only s_j = + can hold).
  for (std::size_t j = 0; j < 4; ++j)
    if (j != slot && !reaches(*volumes[slot], *volumes[j], side_of(pattern, j)))
      return std::nullopt;
  // The plane of F_slot in frame coordinates: x' = origin + u e1 + v e2; w is a dummy third variable.
  std::vector<Vec3d> corners;
  for (const Vec3q& c : face.corners) corners.push_back((1 / frame_.scale_d) * (to_double(c) - frame_.centre_d));
  Vec3d origin{0, 0, 0};
  for (const Vec3d& c : corners) origin = origin + (1.0 / static_cast<double>(corners.size())) * c;
  const Vec3d n = unit(to_double(face.normal));
  const Vec3d e1 = unit(corners[1] - corners[0]), e2 = cross(n, e1);
  // The dummy rows first: the solver's start basis grows from row 0, which must not be a zero row (a face
  // parallel to F_slot gives one).
  std::vector<LpRow> lp{{{0, 0, 1}, -1}, {{0, 0, -1}, -1}};
  for (std::size_t k = 0; k < corners.size(); ++k) {  // the open polygon: m_k·(x - v_k) > 0, m_k = e_k × N
    Vec3d m = cross(corners[(k + 1) % corners.size()] - corners[k], n);
    m = (1 / (std::fabs(m.x) + std::fabs(m.y) + std::fabs(m.z))) * m;
    lp.push_back(plane_row(m, dot(m, corners[k]), origin, e1, e2));
  }
  for (std::size_t j = 0; j < 4; ++j) {
    if (j == slot) continue;
    const Side side = side_of(pattern, j);
    for (const LpRow& r : rows(volumes[j]->face(), side))
      lp.push_back(plane_row({r.a[0], r.a[1], r.a[2]}, r.b, origin, e1, e2));
  }
  const DoubleLpSolution s = solve_piece_lp(lp, kRoom);
  if (!s.solved || s.early || !(s.t > kRoom)) return std::nullopt;
  const Vec3d world = frame_.to_world({origin.x + s.x[0] * e1.x + s.x[1] * e2.x, origin.y + s.x[0] * e1.y + s.x[1] * e2.y,
                                       origin.z + s.x[0] * e1.z + s.x[1] * e2.z});
  const Vec3q y{rational_from_double(world.x), rational_from_double(world.y), rational_from_double(world.z)};
  // Exactly onto the plane: y - h'(y) N / |N|^2.
  const Vec3q x = y - Rational(scaled_height(face, y) / face.normal_sq) * face.normal;
  // The slack bounds the room around x in the frame's units (rows have |g|_1 = 1): start the nudges there.
  std::optional<Portal> portal = portal_at(volumes, slot, x, rational_from_double(s.t * frame_.scale_d / 2));
  if (!portal || portal->above_pattern != pattern) return std::nullopt;
  return portal;
}

std::vector<Portal> PortalFinder::portals(const GraspVolumes& volumes) {
  std::vector<Portal> out;
  for (std::size_t slot = 0; slot < 4; ++slot)
    for (PiecePattern pattern = 0; pattern < 16; ++pattern) {
      if (side_of(pattern, slot) == Side::below) continue;
      if (std::optional<Portal> p = find(volumes, pattern, slot)) out.push_back(std::move(*p));
    }
  return out;
}

}  // namespace regrasp
