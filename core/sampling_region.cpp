// The regions where sampling looks for focus cells. The guaranteed boxes follow the two theorems of
// papers/sampling-region.md; every bound is exact rational arithmetic, doubles only choose certificates.
#include "core/sampling_region.h"

#include "core/errors.h"
#include "core/rational_math.h"
#include "core/spanning_margin.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace regrasp {

bool contains(const Box& box, const Vec3q& x) {
  return box.lo.x <= x.x && x.x <= box.hi.x && box.lo.y <= x.y && x.y <= box.hi.y && box.lo.z <= x.z &&
         x.z <= box.hi.z;
}

bool contains(const Box& outer, const Box& inner) { return contains(outer, inner.lo) && contains(outer, inner.hi); }

Vec3q centre(const Box& box) { return Rational(1, 2) * (box.lo + box.hi); }

Rational largest_extent(const Box& box) {
  const Rational dx = box.hi.x - box.lo.x, dy = box.hi.y - box.lo.y, dz = box.hi.z - box.lo.z;
  return std::max({dx, dy, dz});
}

namespace {

Vec3q componentwise_min(const Vec3q& a, const Vec3q& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3q componentwise_max(const Vec3q& a, const Vec3q& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
Box hull(const Box& a, const Box& b) { return {componentwise_min(a.lo, b.lo), componentwise_max(a.hi, b.hi)}; }

Rational& coordinate(Vec3q& v, int k) { return k == 0 ? v.x : k == 1 ? v.y : v.z; }
const Rational& coordinate(const Vec3q& v, int k) { return k == 0 ? v.x : k == 1 ? v.y : v.z; }

}  // namespace

Box bounding_box(const Polyhedron& polyhedron) {
  if (polyhedron.faces.empty()) throw InputError("bounding box: the polyhedron has no faces");
  const Vec3q& first = polyhedron.vertices[polyhedron.faces.front().vertices.front()];
  Box box{first, first};
  for (const Face& face : polyhedron.faces)
    for (std::size_t v : face.vertices) box = hull(box, {polyhedron.vertices[v], polyhedron.vertices[v]});
  return box;
}

Box paper_sampling_region(const Polyhedron& polyhedron, const Rational& factor) {
  if (sgn(factor) <= 0) throw InputError("sampling region: the factor must be positive, got " + to_string(factor));
  const Box box = bounding_box(polyhedron);
  const Rational half = factor * largest_extent(box) / 2;
  const Vec3q c = centre(box), h{half, half, half};
  return {c - h, c + h};
}

namespace {

// ---- exact helpers -------------------------------------------------------------------------------

constexpr long kSqrtBits = 48;       // relative precision of the rational square-root bounds
constexpr long kGeneratorBits = 20;  // the same for the generators (a looser cone only loosens a bound a little)
constexpr long kGridBits = 32;  // boxes are rounded outward to R / 2^kGridBits (a power of two)

long bit_length(const Integer& z) { return static_cast<long>(mpz_sizeinbase(z.get_mpz_t(), 2)); }

// floor(log2 |q|) up to one, for q != 0.
long log2_estimate(const Rational& q) { return bit_length(q.get_num()) - bit_length(q.get_den()); }

// 2^e as a rational, any sign of e.
Rational power_of_two(long e) {
  Rational r = 1;
  if (e >= 0) mpz_mul_2exp(r.get_num_mpz_t(), r.get_num_mpz_t(), e);
  else mpz_mul_2exp(r.get_den_mpz_t(), r.get_den_mpz_t(), -e);
  return r;
}

// A rational below (upper = false) or above (upper = true) sqrt(q), q >= 0, within a relative 2^-bits.
Rational sqrt_bound(const Rational& q, bool upper, long bits = kSqrtBits) {
  if (sgn(q) == 0) return 0;
  const long k = std::max(0L, bits - log2_estimate(q) / 2 + 1);  // q 4^k has >= 2 bits bits
  Integer scale = 1;
  mpz_mul_2exp(scale.get_mpz_t(), scale.get_mpz_t(), static_cast<mp_bitcnt_t>(k));
  return upper ? sqrt_above(q, scale) : sqrt_below(q, scale);
}

// x rounded down (up = false) or up (up = true) to a multiple of 2^e.
Rational round_to_grid(const Rational& x, long e, bool up) {
  const Rational scaled = x * power_of_two(-e);
  Integer n;
  if (up) mpz_cdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  else mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  return Rational(n) * power_of_two(e);
}

// ---- the four faces of a combo, seen from the centre c of their bounding box -------------------------

// Translating everything by -c first makes every box exactly translation-invariant.
struct ComboFrame {
  Vec3q c;
  std::array<std::vector<Vec3q>, 4> vertices;  // face vertices minus c
  std::array<Vec3q, 4> normals;                // internal normals N_i
  Rational squared_radius;                     // R^2 = max |v - c|^2
  long grid_exponent = 0;                      // the rounding grid 2^e, e ~ log2 R - kGridBits
};

ComboFrame combo_frame(const Polyhedron& polyhedron, const Combo& combo, const Rational& mu) {
  const std::string where = "focus cell bound for faces {" + std::to_string(combo[0]) + "," + std::to_string(combo[1]) +
                            "," + std::to_string(combo[2]) + "," + std::to_string(combo[3]) + "}: ";
  if (sgn(mu) <= 0) throw InputError(where + "mu must be positive, got " + to_string(mu));
  for (std::size_t f : combo)
    if (f >= polyhedron.faces.size())
      throw InputError(where + "face " + std::to_string(f) + " out of range (" +
                       std::to_string(polyhedron.faces.size()) + " faces)");
  const Vec3q& first = face_vertex(polyhedron, combo[0], 0);
  Box box{first, first};
  for (std::size_t f : combo)
    for (std::size_t v : polyhedron.faces[f].vertices) box = hull(box, {polyhedron.vertices[v], polyhedron.vertices[v]});
  ComboFrame frame;
  frame.c = centre(box);
  for (int i = 0; i < 4; ++i) {
    const Face& face = polyhedron.faces[combo[i]];
    frame.normals[i] = face.normal;
    for (std::size_t v : face.vertices) {
      frame.vertices[i].push_back(polyhedron.vertices[v] - frame.c);
      frame.squared_radius = std::max(frame.squared_radius, squared_length(frame.vertices[i].back()));
    }
  }
  frame.grid_exponent = log2_estimate(frame.squared_radius) / 2 - kGridBits;
  return frame;
}

// ---- Theorem 1: the margin radius --------------------------------------------------------------------

// An upper bound of R sqrt(1 + mu^2) / (sigma - mu sqrt(1 - sigma^2)) from a certified lower bound of sigma.
Rational margin_radius(const ComboFrame& frame, const Rational& mu) {
  Rational sigma;
  try {
    sigma = facet_distance_bounds(frame.normals).lo;
  } catch (const std::invalid_argument&) {  // the normals do not even positively span
    sigma = 0;
  }
  const Rational denominator = sigma - mu * sqrt_bound(1 - sigma * sigma, true);
  if (sgn(sigma) <= 0 || sgn(denominator) <= 0)
    throw InputError("focus cell bound: faces are not theta-spanning at mu = " + to_string(mu) +
                     " (certified spanning margin " + to_string(sigma) + ")");
  return sqrt_bound(frame.squared_radius, true) * sqrt_bound(1 + mu * mu, true) / denominator;
}

// ---- Theorem 2: dual certificates --------------------------------------------------------------------

// Directions on the unit circle with rational coordinates (c^2 + s^2 = 1 exactly): the azimuths of
// the boundary generators of each polar cone, measured from the bounding direction.
constexpr std::array<std::array<int, 3>, 4> kAzimuths{{{1, 0, 1}, {0, 1, 1}, {-1, 0, 1}, {0, -1, 1}}};
constexpr int kGenerators = 1 + static_cast<int>(kAzimuths.size());  // per face: the axis and the azimuths

// Rational vectors w in the polar cone K° of the friction cone K about the internal normal N
// (K° = { w : w.N <= 0, (1 + mu^2)(w.N)^2 >= mu^2 |w|^2 |N|^2 }): the axis a = -N and the
// points mu a + e with e ⊥ a, |e| <= |a| (then w.a = mu |a|^2 and |w|^2 <= (1 + mu^2)|a|^2).
// Azimuth 0 is the component of the bounding direction u orthogonal to a: the planes tilted towards u
// are the ones that cut the cell short along u.
std::array<Vec3q, kGenerators> polar_generators(const Vec3q& normal, const Rational& mu, const Vec3q& u) {
  const Vec3q a = -normal;
  Vec3q t1 = squared_length(a) * u - dot(u, a) * a;
  if (squared_length(t1) == 0) t1 = cross(a, u.x == 0 ? Vec3q{1, 0, 0} : Vec3q{0, 1, 0});  // u ∥ a
  const Vec3q t2 = cross(a, t1);  // ⊥ a and t1, |t2| = |a| |t1|
  // Scaling t1 by alpha1 <= |a| / |t1| and t2 by alpha2 <= 1 / |t1| keeps |e| <= |a|.
  const Rational q1 = squared_length(t1);
  const Rational alpha1 = sqrt_bound(squared_length(a) / q1, false, kGeneratorBits);
  const Rational alpha2 = sqrt_bound(1 / q1, false, kGeneratorBits);
  std::array<Vec3q, kGenerators> g;
  g[0] = a;
  for (std::size_t j = 0; j < kAzimuths.size(); ++j) {
    const Rational c(kAzimuths[j][0], kAzimuths[j][2]), s(kAzimuths[j][1], kAzimuths[j][2]);
    g[j + 1] = mu * a + (c * alpha1) * t1 + (s * alpha2) * t2;
  }
  // The cone is invariant under positive scaling: integer generators keep the exact arithmetic cheap.
  for (Vec3q& w : g) w = Rational(lcm(lcm(w.x.get_den(), w.y.get_den()), w.z.get_den())) * w;
  return g;
}

// One supporting half-space w.x <= b of a set P_i^{s_i}, exactly and as doubles for the search (the
// opposite convention to quadric/faceted/faceted_volume.h's HalfSpace g.x >= b).
struct SupportingHalfSpace {
  Vec3q w;
  Rational b;
  Vec3d wd;
  double bd;
  double length;  // |wd|
};

Vec3d to_double(const Vec3q& v) { return convert<double>(v, [](const Rational& q) { return q.get_d(); }); }

// Per face and side: the half-spaces w.x <= max_{v in F} w.v for the generators w of (±K)°.
// Index [i][side][j], side 0 for P+ (generators of K°) and 1 for P- (their negatives).
using FaceHalfSpaces = std::array<std::array<std::array<SupportingHalfSpace, kGenerators>, 2>, 4>;

FaceHalfSpaces face_half_spaces(const ComboFrame& frame, const Rational& mu, const Vec3q& u) {
  FaceHalfSpaces h;
  for (int i = 0; i < 4; ++i) {
    const auto generators = polar_generators(frame.normals[i], mu, u);
    for (int j = 0; j < kGenerators; ++j) {
      const Vec3q& w = generators[j];
      Rational hi = dot(w, frame.vertices[i].front()), lo = hi;
      for (const Vec3q& v : frame.vertices[i]) {
        const Rational d = dot(w, v);
        hi = std::max(hi, d);
        lo = std::min(lo, d);
      }
      const Vec3d wd = to_double(w);
      const double length = std::sqrt(squared_length(wd));
      h[i][0][j] = {w, hi, wd, hi.get_d(), length};
      h[i][1][j] = {-w, -lo, -wd, -lo.get_d(), length};
    }
  }
  return h;
}

// An exact dual certificate for u from three half-spaces: u = sum lambda_j w_j with lambda >= 0,
// which gives u.x <= sum lambda_j b_j on their intersection. nullopt when lambda has a negative entry.
std::optional<Rational> certified_bound(const std::array<const SupportingHalfSpace*, 3>& t, const Vec3q& u) {
  const std::array<Vec3q, 3> rows{cross(t[1]->w, t[2]->w), cross(t[2]->w, t[0]->w), cross(t[0]->w, t[1]->w)};
  const Rational det = dot(t[0]->w, rows[0]);
  if (sgn(det) == 0) return std::nullopt;
  Rational value = 0;
  for (int j = 0; j < 3; ++j) {
    const Rational lambda = dot(rows[j], u) / det;  // (A^{-1} u)_j for A = [w_0 w_1 w_2]
    if (sgn(lambda) < 0) return std::nullopt;
    value += lambda * t[j]->b;
  }
  return value;
}

// An upper bound of u.x, u = sign e_k, on one convex piece S_s = ∩_i P_i^{s_i}: the best certificate among all
// triples of half-spaces, or `cap` if none is smaller. The doubles only rank the triples; the value
// used is re-derived and checked exactly.
Rational piece_bound(const FaceHalfSpaces& faces, unsigned pattern, int k, int sign, const Rational& cap) {
  std::vector<const SupportingHalfSpace*> hs;
  for (int i = 0; i < 4; ++i)
    for (const SupportingHalfSpace& h : faces[i][(pattern >> i) & 1]) hs.push_back(&h);
  const int n = static_cast<int>(hs.size());
  // Compact double copies for the O(n^3) ranking loop.
  std::vector<Vec3d> w(n);
  std::vector<double> b(n), length(n);
  for (int i = 0; i < n; ++i) w[i] = hs[i]->wd, b[i] = hs[i]->bd, length[i] = hs[i]->length;
  const auto component = [k](const Vec3d& v) { return k == 0 ? v.x : k == 1 ? v.y : v.z; };
  constexpr std::size_t kCandidates = 3;  // exact checks tried before falling back to the cap
  struct Candidate {
    double value;
    std::array<int, 3> triple;
  };
  std::vector<Candidate> best;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec3d r2 = cross(w[i], w[j]);
      const double length_ij = length[i] * length[j];
      for (int l = j + 1; l < n; ++l) {
        const Vec3d r0 = cross(w[j], w[l]), r1 = cross(w[l], w[i]);
        const double det = dot(w[i], r0);
        // Nearly dependent triples give wild values: skip them in the ranking (the exact check decides).
        if (!(std::abs(det) > 1e-12 * length_ij * length[l])) continue;
        // lambda = sign * (r0, r1, r2)_k / det must be >= 0.
        const double s = det > 0 ? sign : -sign;
        const double a0 = s * component(r0), a1 = s * component(r1), a2 = s * component(r2);
        if (a0 < 0 || a1 < 0 || a2 < 0) continue;
        const Candidate cand{(a0 * b[i] + a1 * b[j] + a2 * b[l]) / std::abs(det), {i, j, l}};
        if (best.size() == kCandidates && !(cand.value < best.back().value)) continue;
        best.insert(std::upper_bound(best.begin(), best.end(), cand,
                                     [](const Candidate& p, const Candidate& q) { return p.value < q.value; }),
                    cand);
        if (best.size() > kCandidates) best.pop_back();
      }
    }
  Vec3q u{0, 0, 0};
  coordinate(u, k) = sign;
  for (const Candidate& cand : best)
    if (const auto value = certified_bound({hs[cand.triple[0]], hs[cand.triple[1]], hs[cand.triple[2]]}, u))
      return std::min(*value, cap);
  return cap;
}

Box translated_cube(const ComboFrame& frame, const Rational& half_side) {
  const Rational h = round_to_grid(half_side, frame.grid_exponent, true);
  const Vec3q d{h, h, h};
  return {frame.c - d, frame.c + d};
}

}  // namespace

Box focus_cell_margin_box(const Polyhedron& polyhedron, const Combo& combo, const Rational& mu) {
  const ComboFrame frame = combo_frame(polyhedron, combo, mu);
  return translated_cube(frame, margin_radius(frame, mu));
}

std::optional<Box> focus_cell_box(const Polyhedron& polyhedron, const Combo& combo, const Rational& mu) {
  const ComboFrame frame = combo_frame(polyhedron, combo, mu);
  const Rational cap = margin_radius(frame, mu);
  std::array<FaceHalfSpaces, 6> faces;  // per direction d: u = +e_{d/2} for even d, -e_{d/2} for odd d
  for (int d = 0; d < 6; ++d) {
    Vec3q u{0, 0, 0};
    coordinate(u, d / 2) = d % 2 == 0 ? 1 : -1;
    faces[d] = face_half_spaces(frame, mu, u);
  }
  std::optional<Box> cell;  // relative to frame.c
  for (unsigned pattern = 0; pattern < 16; ++pattern) {
    Box piece;
    bool empty = false;
    for (int k = 0; k < 3 && !empty; ++k) {
      coordinate(piece.hi, k) = piece_bound(faces[2 * k], pattern, k, 1, cap);
      coordinate(piece.lo, k) = -piece_bound(faces[2 * k + 1], pattern, k, -1, cap);
      empty = coordinate(piece.lo, k) > coordinate(piece.hi, k);  // certified empty: skip the other axes
    }
    if (!empty) cell = cell ? hull(*cell, piece) : piece;
  }
  if (!cell) return std::nullopt;
  const long e = frame.grid_exponent;
  Box rounded;
  for (int k = 0; k < 3; ++k) {
    coordinate(rounded.lo, k) = coordinate(frame.c, k) + round_to_grid(coordinate(cell->lo, k), e, false);
    coordinate(rounded.hi, k) = coordinate(frame.c, k) + round_to_grid(coordinate(cell->hi, k), e, true);
  }
  return rounded;
}

Box guaranteed_sampling_region(const Polyhedron& polyhedron, const std::vector<Combo>& combos, const Rational& mu) {
  // Combos are independent and the hull is order-free, so the result does not depend on the threads.
  std::vector<std::optional<Box>> boxes(combos.size());
  tbb::parallel_for(std::size_t{0}, combos.size(),
                    [&](std::size_t i) { boxes[i] = focus_cell_box(polyhedron, combos[i], mu); });
  std::optional<Box> region;
  for (const auto& box : boxes)
    if (box) region = region ? hull(*region, *box) : *box;
  return region ? *region : bounding_box(polyhedron);
}

}  // namespace regrasp
