#include "graph/plan_moves.h"

#include "core/contact_region.h"

#include <algorithm>
#include <stdexcept>

namespace regrasp {

std::array<Vec3q, 4> nearest_contacts(const GraspVolumes& volumes, const Vec3q& x) {
  return {nearest_contact_point(*volumes[0], x), nearest_contact_point(*volumes[1], x),
          nearest_contact_point(*volumes[2], x), nearest_contact_point(*volumes[3], x)};
}

namespace {

// A point of R_i(a) ∩ R_i(b) for each face, from the nearest contact points, or nullopt.
std::optional<std::array<Vec3q, 4>> overlap_points(const GraspVolumes& volumes, const Vec3q& a,
                                                   const std::array<Vec3q, 4>& ca, const Vec3q& b,
                                                   const std::array<Vec3q, 4>& cb) {
  std::array<Vec3q, 4> o;
  for (std::size_t i = 0; i < 4; ++i) {
    if (in_contact_region(*volumes[i], a, cb[i]) && in_contact_region(*volumes[i], b, cb[i])) o[i] = cb[i];
    else if (in_contact_region(*volumes[i], b, ca[i]) && in_contact_region(*volumes[i], a, ca[i])) o[i] = ca[i];
    else return std::nullopt;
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
  for (std::size_t f = 0; f < hand_fingers; ++f)
    if (s.fingers[f] && s.fingers[f]->face == face) return f;
  throw std::logic_error("HandRecorder: no finger on face " + std::to_string(face));
}

void HandRecorder::slide(std::size_t finger, const Vec3q& to, const Vec3q& x0) {
  HandState s = current();
  const FingerContact from = *s.fingers[finger];
  s.fingers[finger]->point = to;
  s.x0 = x0;
  plan_.moves.push_back({MoveKind::slide, finger, from.face, from.point, to, x0});
  plan_.states.push_back(s);
}

void HandRecorder::switch_faces(std::size_t leave, std::size_t enter, const Vec3q& at, const Vec3q& q) {
  HandState s = current();
  auto free = std::find_if(s.fingers.begin(), s.fingers.end(), [](const auto& f) { return !f.has_value(); });
  if (free == s.fingers.end()) throw std::logic_error("HandRecorder: no free finger");
  const std::size_t placed = static_cast<std::size_t>(free - s.fingers.begin());
  const std::size_t lifted = finger_on(leave);
  s.fingers[placed] = FingerContact{enter, at};
  s.x0 = q;
  plan_.moves.push_back({MoveKind::place, placed, enter, std::nullopt, at, std::nullopt});
  plan_.states.push_back(s);
  const Vec3q from = s.fingers[lifted]->point;
  s.fingers[lifted].reset();
  std::replace(s.in_use.begin(), s.in_use.end(), lifted, placed);
  plan_.moves.push_back({MoveKind::lift, lifted, leave, from, std::nullopt, std::nullopt});
  plan_.states.push_back(s);
}

}  // namespace regrasp
