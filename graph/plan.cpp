#include "graph/plan.h"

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
  for (std::size_t k = 0; k < 4; ++k) faces[k] = state.fingers[state.in_use[k]]->face;
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::size_t count_moves(const Plan& plan, MoveKind kind) {
  return static_cast<std::size_t>(
      std::count_if(plan.moves.begin(), plan.moves.end(), [kind](const Move& m) { return m.kind == kind; }));
}

}  // namespace regrasp
