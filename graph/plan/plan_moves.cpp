#include "graph/plan/plan_moves.h"

#include "core/contact_region.h"

#include <algorithm>
#include <stdexcept>

namespace regrasp {

std::array<Vec3q, 4> nearest_contacts(const GraspVolumes& volumes, const Vec3q& x) {
  return {nearest_contact_point(*volumes[0], x), nearest_contact_point(*volumes[1], x),
          nearest_contact_point(*volumes[2], x), nearest_contact_point(*volumes[3], x)};
}

namespace {

// Where the segment [a, b] crosses the plane of the face, when a and b lie strictly on opposite sides:
// x* = a + h_a / (h_a - h_b) (b - a), rational. It is in R(a) ∩ R(b) iff it is in F and the segment is
// steep (a, b in x* ± K): the one overlap point a crossing of the face polygon can have on the segment.
std::optional<Vec3q> plane_crossing(const UnionVolume& u, const Vec3q& a, const Vec3q& b) {
  const Rational ha = scaled_height(u.polygon(), a), hb = scaled_height(u.polygon(), b);
  if (sgn(ha) * sgn(hb) >= 0) return std::nullopt;
  return a + Rational(ha / (ha - hb)) * (b - a);
}

// A point of R_i(a) ∩ R_i(b) for each face, from the nearest contact points or the plane crossing, or
// nullopt. Every candidate is checked exactly against both regions.
std::optional<std::array<Vec3q, 4>> overlap_points(const GraspVolumes& volumes, const Vec3q& a,
                                                   const std::array<Vec3q, 4>& ca, const Vec3q& b,
                                                   const std::array<Vec3q, 4>& cb) {
  std::array<Vec3q, 4> o;
  for (std::size_t i = 0; i < 4; ++i) {
    const UnionVolume& u = *volumes[i];
    if (in_contact_region(u, a, cb[i]) && in_contact_region(u, b, cb[i])) {
      o[i] = cb[i];
    } else if (in_contact_region(u, b, ca[i]) && in_contact_region(u, a, ca[i])) {
      o[i] = ca[i];
    } else if (auto x = plane_crossing(u, a, b); x && in_contact_region(u, a, *x) && in_contact_region(u, b, *x)) {
      o[i] = *x;
    } else {
      return std::nullopt;
    }
  }
  return o;
}

}  // namespace

std::optional<std::vector<Slide>> alignment_slides(const GraspVolumes& volumes, std::array<Vec3q, 4> positions,
                                                   const Vec3q& p, const Vec3q& q, std::size_t max_steps) {
  std::vector<Slide> slides;
  // Depth-first halving: `pending` holds the right ends still to reach, nearest last.
  struct Point {
    Vec3q x;
    std::array<Vec3q, 4> c;
  };
  Point a{p, nearest_contacts(volumes, p)};
  std::vector<Point> pending{{q, nearest_contacts(volumes, q)}};
  std::size_t steps = 0;
  while (!pending.empty()) {
    const Point& b = pending.back();
    std::optional<std::array<Vec3q, 4>> overlap = overlap_points(volumes, a.x, a.c, b.x, b.c);
    if (!overlap) {
      if (++steps > max_steps) return std::nullopt;
      const Vec3q mid = Rational(1, 2) * (a.x + b.x);
      pending.push_back({mid, nearest_contacts(volumes, mid)});
      continue;
    }
    for (std::size_t i = 0; i < 4; ++i) {
      if (in_contact_region(*volumes[i], b.x, positions[i])) continue;
      slides.push_back({i, (*overlap)[i], a.x});
      positions[i] = (*overlap)[i];
    }
    a = b;
    pending.pop_back();
  }
  for (std::size_t i = 0; i < 4; ++i)
    if (!(positions[i] == a.c[i])) slides.push_back({i, a.c[i], a.x});
  return slides;
}

void HandRecorder::start(const std::array<FingerContact, 4>& contacts, const Vec3q& x0) {
  HandState s;
  for (std::size_t k = 0; k < 4; ++k) s.fingers[k] = contacts[k];
  s.in_use = {0, 1, 2, 3};
  s.x0 = x0;
  plan_.states.push_back(s);
}

std::size_t HandRecorder::finger_on(std::size_t face) const {
  const HandState& s = current();
  for (std::size_t f = 0; f < kHandFingers; ++f)
    if (s.fingers[f] && s.fingers[f]->face == face) return f;
  throw std::logic_error("HandRecorder: no finger on face " + std::to_string(face));
}

std::uint64_t moves_per_reposition(AlignBy align_by) { return align_by == AlignBy::slide ? 1 : 2; }

std::size_t HandRecorder::free_finger() const {
  const HandState& s = current();
  auto free = std::find_if(s.fingers.begin(), s.fingers.end(), [](const auto& f) { return !f.has_value(); });
  if (free == s.fingers.end()) throw std::logic_error("HandRecorder: no free finger");
  return static_cast<std::size_t>(free - s.fingers.begin());
}

void HandRecorder::reposition(std::size_t finger, const Vec3q& to, const Vec3q& x0) {
  if (align_by_ == AlignBy::slide) slide(finger, to, x0);
  else switch_in_region(finger, to, x0);
}

void HandRecorder::slide(std::size_t finger, const Vec3q& to, const Vec3q& x0) {
  HandState s = current();
  const FingerContact from = *s.fingers[finger];
  s.fingers[finger]->point = to;
  s.x0 = x0;
  plan_.moves.push_back({MoveKind::slide, finger, from.face, from.point, to, x0});
  plan_.states.push_back(s);
}

void HandRecorder::place(std::size_t finger, std::size_t face, const Vec3q& at, const Vec3q& x0) {
  HandState s = current();
  s.fingers[finger] = FingerContact{face, at};
  s.x0 = x0;
  plan_.moves.push_back({MoveKind::place, finger, face, std::nullopt, at, std::nullopt});
  plan_.states.push_back(s);
}

// Frees `finger`; `successor` (touching since the place before) takes its place in the grasp.
void HandRecorder::lift(std::size_t finger, std::size_t successor) {
  HandState s = current();
  const FingerContact from = *s.fingers[finger];
  s.fingers[finger].reset();
  std::replace(s.in_use.begin(), s.in_use.end(), finger, successor);
  plan_.moves.push_back({MoveKind::lift, finger, from.face, from.point, std::nullopt, std::nullopt});
  plan_.states.push_back(s);
}

void HandRecorder::switch_in_region(std::size_t finger, const Vec3q& to, const Vec3q& x0) {
  const std::size_t placed = free_finger();
  place(placed, current().fingers[finger]->face, to, x0);
  lift(finger, placed);
}

void HandRecorder::switch_faces(std::size_t leave, std::size_t enter, const Vec3q& at, const Vec3q& q) {
  const std::size_t placed = free_finger();
  const std::size_t lifted = finger_on(leave);
  place(placed, enter, at, q);
  lift(lifted, placed);
}

}  // namespace regrasp
