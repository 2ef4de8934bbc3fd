// Finger moves of a plan (paper §III-B, §III-C): the slides that align a grasp while its concurrency point
// moves from p to q in a cell, and a recorder that turns moves into hand states (each repositioning a
// slide, or a switching within the region when AlignBy asks for it).
//
// Alignment: the segment [p, q] is halved until every step (a, b) has, for each face, a known point of
// R_i(a) ∩ R_i(b): the nearest contact point of b if it lies in R_i(a), that of a if it lies in R_i(b), or,
// when the step crosses the face's plane, the crossing point (in R_i(a) ∩ R_i(b) iff it is in F_i and the
// step is steep). A finger still inside R_i(b) stays; another slides, x0 fixed at a, to that overlap point
// (R_i(a) is convex, so the whole slide stays in it). Then x0 moves on to b. At q each finger ends at its
// nearest contact point c_i(q). Terminates when [p, q] lies in the interior of one piece, or crosses
// between pieces only steeply through the relative interior of face polygons (papers/plans.md §3).
#pragma once

#include "core/union_volume.h"
#include "graph/plan/plan.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace regrasp {

// The union volumes of a grasp's four faces, in the grasp's slot order.
using GraspVolumes = std::array<const UnionVolume*, 4>;

struct Slide {
  std::size_t slot = 0;  // which of the four faces
  Vec3q to;
  Vec3q x0;              // held fixed during the slide
};

// Inputs: volumes, positions[i] in R_i(p), p and q. Output: the slides, or nullopt when the halving needs
// more than `max_steps` steps (the segment leaves the cell, crosses a face plane outside its polygon or not
// steeply, or is too tight).
std::optional<std::vector<Slide>> alignment_slides(const GraspVolumes& volumes, std::array<Vec3q, 4> positions,
                                                   const Vec3q& p, const Vec3q& q, std::size_t max_steps = 4096);

// c_i(x) for the four faces: the positions a grasp takes at a concurrency point x.
std::array<Vec3q, 4> nearest_contacts(const GraspVolumes& volumes, const Vec3q& x);

// How a grasp finger moves to another point of its independent contact region while x0 is held (paper
// §III-C): by a slide, or by a switching within the region (the free finger placed at the new point, then
// the finger lifted, which becomes the free finger). Both need the two points in R_F(x0); papers/plans.md §3a.
enum class AlignBy { slide, switch_in_region };

// The finger moves one repositioning costs: 1 (a slide) or 2 (a place and a lift).
std::uint64_t moves_per_reposition(AlignBy align_by);

// Builds the states and moves of a plan, one move at a time.
class HandRecorder {
 public:
  explicit HandRecorder(Plan& plan, AlignBy align_by = AlignBy::slide) : plan_(plan), align_by_(align_by) {}
  // The first state: the four contacts on fingers 1-4, finger 5 free.
  void start(const std::array<FingerContact, 4>& contacts, const Vec3q& x0);
  const HandState& current() const { return plan_.states.back(); }
  // The finger on `face` (precondition: there is one).
  std::size_t finger_on(std::size_t face) const;

  // Moves `finger` on its face to `to` with x0 held (precondition: both points in the face's R(x0)), by the
  // recorder's AlignBy: a slide, or a place of the free finger at `to` and a lift of `finger`.
  void reposition(std::size_t finger, const Vec3q& to, const Vec3q& x0);
  void slide(std::size_t finger, const Vec3q& to, const Vec3q& x0);
  void switch_in_region(std::size_t finger, const Vec3q& to, const Vec3q& x0);
  // Switching at q (paper §III-B): place the free finger on `enter` at `at`, then lift the finger on `leave`.
  void switch_faces(std::size_t leave, std::size_t enter, const Vec3q& at, const Vec3q& q);

 private:
  std::size_t free_finger() const;
  void place(std::size_t finger, std::size_t face, const Vec3q& at, const Vec3q& x0);
  void lift(std::size_t finger, std::size_t successor);

  Plan& plan_;
  AlignBy align_by_;
};

}  // namespace regrasp
