// Range search over the sorted normals. All decisions on the boxes are exact (rational keys and
// signs); doubles only carry the keys into CGAL's range tree, rounded so that no point can leave
// its box: a point key is the truncation of its exact key (a monotone rounding), a box end is the
// outer end of a certified interval around the exact end (papers/enumeration.md, Lemma 3).
#include "core/combo_range_search.h"

#include "core/sphere_sort_keys.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/Range_segment_tree_traits.h>
#include <CGAL/Range_tree_k.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace regrasp {
namespace {

using Interval = CGAL::Interval_nt<false>;
using Kernel = CGAL::Simple_cartesian<double>;
using Traits = CGAL::Range_tree_map_traits_2<Kernel, std::size_t>;
using RangeTree = CGAL::Range_tree_2<Traits>;
using Point = Kernel::Point_2;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Certified double bounds lo <= key <= hi of an exact key.
struct KeyBounds {
  double lo, hi;
};

KeyBounds bounds_of(const Rational& q) {
  auto [lo, hi] = CGAL::to_interval(q);
  return {lo, hi};
}

KeyBounds hull(KeyBounds a, KeyBounds b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

// mpq_get_d truncates: monotone (x <= y gives t(x) <= t(y)) and the identity on doubles.
double monotone_double(const Rational& q) { return q.get_d(); }

// Polar-key bounds of the minor great-circle arc from p to q: its ends, and the highest or lowest
// point of the great circle when the arc passes through it. With m = p x q, the highest point is
// h = (-m_x m_z, -m_y m_z, m_x^2 + m_y^2), with cos^2(beta) = (m_x^2 + m_y^2) / |m|^2 there;
// h lies on the arc iff (p x h).m >= 0 and (h x q).m >= 0 (h = a p + b q with a, b >= 0).
KeyBounds arc_polar_bounds(const Vec3q& p, const Vec3q& q, const Rational& key_p,
                           const Rational& key_q) {
  KeyBounds b = hull(bounds_of(key_p), bounds_of(key_q));
  Vec3q m = cross(p, q);
  Rational horizontal = m.x * m.x + m.y * m.y;
  if (horizontal == 0) return b;  // the equator (z = 0 all along) or p, q parallel
  Vec3q h{-m.x * m.z, -m.y * m.z, horizontal};
  Rational after_p = dot(cross(p, h), m), before_q = dot(cross(h, q), m);
  Rational cos2 = horizontal / squared_length(m);
  if (after_p >= 0 && before_q >= 0) b = hull(b, bounds_of(Rational(-cos2)));  // h: z > 0
  if (after_p <= 0 && before_q <= 0) b = hull(b, bounds_of(cos2));             // -h: z < 0
  return b;
}

int determinant_sign(const Vec3<Interval>& a, const Vec3<Interval>& b, const Vec3<Interval>& c,
                        const Vec3q& ea, const Vec3q& eb, const Vec3q& ec) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    Interval d = determinant(a, b, c);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
  }
  return sgn(determinant(ea, eb, ec));
}

// The normals in the paper's order, with everything a triple needs precomputed.
class SortedNormals {
 public:
  explicit SortedNormals(const std::vector<Vec3q>& normals) : n_(normals.size()) {
    std::vector<Rational> polar(n_), azimuth(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      polar[i] = polar_key(normals[i]);
      azimuth[i] = azimuth_key(normals[i]);
    }
    face_.resize(n_);
    std::iota(face_.begin(), face_.end(), std::size_t{0});
    std::sort(face_.begin(), face_.end(), [&](std::size_t a, std::size_t b) {
      if (int c = cmp(polar[a], polar[b])) return c < 0;
      if (int c = cmp(azimuth[a], azimuth[b])) return c < 0;
      return a < b;
    });
    for (std::size_t s = 0; s < n_; ++s) {
      std::size_t f = face_[s];
      normal_.push_back(normals[f]);
      interval_normal_.push_back(convert<Interval>(
          normals[f], [](const Rational& q) { return Interval(CGAL::to_interval(q)); }));
      polar_.push_back(monotone_double(polar[f]));
      azimuth_.push_back(monotone_double(azimuth[f]));
      Rational vertex_azimuth = azimuth_key(-normals[f]);
      vertex_azimuth_.push_back(bounds_of(vertex_azimuth));
      vertex_azimuth_exact_.push_back(vertex_azimuth);
      if (polar[f] < 0) upward_end_ = s + 1;
      if (polar[f] <= 0) downward_begin_ = s + 1;
    }
    // Pair data of the inverted normals v_s = -n_s: (v_s x v_t)_z = (n_s x n_t)_z, and the arc.
    cross_z_.assign(n_ * n_, 0);
    arc_.resize(n_ * n_);
    for (std::size_t s = 0; s < n_; ++s)
      for (std::size_t t = s + 1; t < n_; ++t) {
        int c = sgn(cross(normal_[s], normal_[t]).z);
        cross_z_[s * n_ + t] = static_cast<signed char>(c);
        cross_z_[t * n_ + s] = static_cast<signed char>(-c);
        arc_[s * n_ + t] = arc_[t * n_ + s] =
            arc_polar_bounds(-normal_[s], -normal_[t], -polar[face_[s]], -polar[face_[t]]);
      }
  }

  std::size_t size() const { return n_; }
  std::size_t face(std::size_t s) const { return face_[s]; }
  std::size_t upward_end() const { return upward_end_; }          // n_s.z > 0 iff s < this
  std::size_t downward_begin() const { return downward_begin_; }  // n_s.z < 0 iff s >= this
  double polar(std::size_t s) const { return polar_[s]; }
  double azimuth(std::size_t s) const { return azimuth_[s]; }
  const std::vector<double>& polars() const { return polar_; }
  int cross_z(std::size_t s, std::size_t t) const { return cross_z_[s * n_ + t]; }
  KeyBounds arc(std::size_t s, std::size_t t) const { return arc_[s * n_ + t]; }
  KeyBounds vertex_azimuth(std::size_t s) const { return vertex_azimuth_[s]; }
  const Rational& vertex_azimuth_exact(std::size_t s) const { return vertex_azimuth_exact_[s]; }
  int sign_of_determinant(std::size_t s, std::size_t t, std::size_t u) const {
    return determinant_sign(interval_normal_[s], interval_normal_[t],
                                        interval_normal_[u], normal_[s], normal_[t], normal_[u]);
  }

 private:
  std::size_t n_;
  std::vector<std::size_t> face_;
  std::vector<Vec3q> normal_;
  std::vector<Vec3<Interval>> interval_normal_;
  std::vector<double> polar_, azimuth_;  // monotone roundings of the exact keys of n_s
  std::vector<KeyBounds> vertex_azimuth_;  // of the inverted normal -n_s
  std::vector<Rational> vertex_azimuth_exact_;
  std::size_t upward_end_ = 0, downward_begin_ = 0;
  std::vector<signed char> cross_z_;
  std::vector<KeyBounds> arc_;
};

// The box [x_lo, x_hi] x [first, last) in (azimuth key, sorted index) as the range tree's
// half-open window; with end_is_open, [x_lo, x_hi) instead.
Traits::Interval window(double x_lo, double x_hi, std::size_t first, std::size_t last,
                        bool end_is_open = false) {
  double x_end = end_is_open ? x_hi : std::nextafter(x_hi, kInfinity);
  return {Point(x_lo, static_cast<double>(first)), Point(x_end, static_cast<double>(last))};
}

}  // namespace

void for_each_range_candidate(const std::vector<Vec3q>& normals, const CandidateVisitor& report) {
  SortedNormals sorted(normals);
  const std::size_t n = sorted.size();
  const std::size_t down = sorted.downward_begin();
  if (down >= n) return;  // no normal points down: nothing spans
  std::vector<Traits::Key> points;
  for (std::size_t s = down; s < n; ++s)
    points.push_back({Point(sorted.azimuth(s), static_cast<double>(s)), s});
  RangeTree tree(points.begin(), points.end());
  std::vector<Traits::Key> found;
  const std::vector<double>& polars = sorted.polars();

  for (std::size_t i = 0; i < sorted.upward_end(); ++i)
    for (std::size_t j = i + 1; j + 2 < n; ++j)
      for (std::size_t k = j + 1; k + 1 < n; ++k) {
        // The fourth normal comes after k and points down.
        std::size_t first = std::max(k + 1, down);
        // The inverted normals v = -n span the triangle T; D = det(v_i, v_j, v_k) = -det(n_i, n_j, n_k).
        int sign_d = -sorted.sign_of_determinant(i, j, k);
        if (sign_d == 0) continue;  // dependent: no fourth normal completes a spanning set
        // The pole e_z = sum c_a v_a has c_i ~ (v_j x v_k)_z / D etc. (Cramer); it is in T iff all c >= 0.
        std::array<int, 3> c{sorted.cross_z(j, k), sorted.cross_z(k, i), sorted.cross_z(i, j)};
        bool north = std::all_of(c.begin(), c.end(), [&](int x) { return x == 0 || x == sign_d; });
        bool south = std::all_of(c.begin(), c.end(), [&](int x) { return x == 0 || x == -sign_d; });
        KeyBounds beta = hull(hull(sorted.arc(i, j), sorted.arc(j, k)), sorted.arc(i, k));
        if (north) beta.lo = -1;
        if (south) beta.hi = 1;
        first = std::max<std::size_t>(
            first, std::lower_bound(polars.begin(), polars.end(), beta.lo) - polars.begin());
        std::size_t last = std::upper_bound(polars.begin(), polars.end(), beta.hi) - polars.begin();
        if (first >= last) continue;

        found.clear();
        auto out = std::back_inserter(found);
        if (north || south) {
          tree.window_query(window(-kInfinity, kInfinity, first, last), out);
        } else {
          // T avoids both poles, so its azimuths form a sector of angle < pi whose sides are
          // the most clockwise and the most counter-clockwise vertex (2-d cross products >= 0).
          std::array<std::size_t, 3> v{i, j, k};
          std::size_t cw = n, ccw = n;
          for (std::size_t a : v) {
            bool is_cw = true, is_ccw = true;
            for (std::size_t b : v) {
              if (a == b) continue;
              is_cw = is_cw && sorted.cross_z(a, b) >= 0;
              is_ccw = is_ccw && sorted.cross_z(a, b) <= 0;
            }
            if (is_cw) cw = a;
            if (is_ccw) ccw = a;
          }
          if (cw == n || ccw == n) throw std::logic_error("range search: no azimuth sector");
          double from = sorted.vertex_azimuth(cw).lo, to = sorted.vertex_azimuth(ccw).hi;
          if (sorted.vertex_azimuth_exact(cw) <= sorted.vertex_azimuth_exact(ccw)) {
            tree.window_query(window(from, to, first, last), out);
          } else {  // the sector crosses alpha = 0: two boxes
            // The second box stops below `from`, so no point is reported twice.
            tree.window_query(window(from, kInfinity, first, last), out);
            tree.window_query(window(-kInfinity, std::min(std::nextafter(to, kInfinity), from),
                                     first, last, /*end_is_open=*/true),
                              out);
          }
        }
        for (const Traits::Key& key : found)
          report(sorted.face(i), sorted.face(j), sorted.face(k), sorted.face(key.second));
      }
}

}  // namespace regrasp
