// A regrasp plan as plain data (SPEC §6, papers/plans.md): hand states of five fingers, each free or on a
// face at an exact contact point, with the concurrency point x0 of the grasp in use, and the moves between.
#pragma once

#include "core/combos.h"
#include "core/rational.h"
#include "core/vec3.h"
#include "graph/switching_graph.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace regrasp {

inline constexpr std::size_t kHandFingers = 5;

struct FingerContact {
  std::size_t face = 0;
  Vec3q point;
  friend bool operator==(const FingerContact&, const FingerContact&) = default;
};

// fingers[k]: finger k (0-based here, 1-based in the file and the text), free when empty. in_use: the four
// fingers of the grasp that Proposition 1 holds for at x0 (a fifth finger may touch during a switch).
struct HandState {
  std::array<std::optional<FingerContact>, kHandFingers> fingers;
  std::array<std::size_t, 4> in_use{};
  Vec3q x0;
  friend bool operator==(const HandState&, const HandState&) = default;
};

enum class MoveKind { place, lift, slide };
const char* to_string(MoveKind kind);

// moves[k] takes states[k] to states[k+1] and changes one finger. A slide keeps x0 fixed at `x0` while the
// finger moves on `face` along the segment from -> to; place puts a free finger at `to`, lift frees one at `from`.
struct Move {
  MoveKind kind = MoveKind::slide;
  std::size_t finger = 0;
  std::size_t face = 0;
  std::optional<Vec3q> from, to, x0;
  friend bool operator==(const Move&, const Move&) = default;
};

struct Plan {
  ObjectInfo object;
  Rational mu;
  std::string graph_method;      // how the switching graph was built
  std::vector<Combo> cells;      // the cells the plan passes through, in order
  std::vector<HandState> states;
  std::vector<Move> moves;       // states.size() - 1 of them
  friend bool operator==(const Plan&, const Plan&) = default;
};

// The faces under the in-use fingers, sorted (the grasp's combo). Precondition: those fingers touch.
Combo grasp_faces(const HandState& state);
std::size_t count_moves(const Plan& plan, MoveKind kind);
// A finger other than `finger` touching `face` in `state` (the partner of a switching within a region).
std::optional<std::size_t> other_finger_on(const HandState& state, std::size_t face, std::size_t finger);
// Switchings within a region (paper §III-C): lifts after which another finger still touches the lifted
// finger's face (its place came before); a switching between cells leaves its face untouched.
std::size_t count_in_region_switchings(const Plan& plan);

// A start or goal: four contacts, or a combo (automatic placement at the cell witness: the nearest contact
// point of each face).
struct GraspSpec {
  std::optional<Combo> combo;
  std::optional<std::array<FingerContact, 4>> contacts;
};

}  // namespace regrasp
