#include "graph/plan/plan.h"

#include "core/precondition.h"

#include <algorithm>

namespace regrasp {

const char* to_string(MoveKind kind) {
  switch (kind) {
    case MoveKind::place: return "place";
    case MoveKind::lift: return "lift";
    case MoveKind::slide: return "slide";
  }
  return "?";
}

Combo grasp_faces(const HandState& state) {
  Combo faces{};
  for (std::size_t k = 0; k < 4; ++k) {
    REGRASP_PRECONDITION(state.fingers[state.in_use[k]].has_value(), "the fingers of the grasp touch");
    faces[k] = state.fingers[state.in_use[k]]->face;
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::size_t count_moves(const Plan& plan, MoveKind kind) {
  return static_cast<std::size_t>(
      std::count_if(plan.moves.begin(), plan.moves.end(), [kind](const Move& m) { return m.kind == kind; }));
}

std::optional<std::size_t> other_finger_on(const HandState& state, std::size_t face, std::size_t finger) {
  for (std::size_t f = 0; f < kHandFingers; ++f)
    if (f != finger && state.fingers[f] && state.fingers[f]->face == face) return f;
  return std::nullopt;
}

std::size_t count_in_region_switchings(const Plan& plan) {
  std::size_t count = 0;
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    const Move& m = plan.moves[k];
    count += m.kind == MoveKind::lift && other_finger_on(plan.states[k + 1], m.face, m.finger).has_value();
  }
  return count;
}

}  // namespace regrasp
