// The algebraic systems one thread has solved, keyed by the exact text of their equations
// (papers/exact-method.md §6.8), and the normal form of a quadric that names a surface in such keys.
#pragma once
//
// The 16 pieces of a cell and the 32 of a link are made of the same faces' surfaces, so most systems
// recur from piece to piece. Entries are detached copies and every hit hands out detached copies again,
// so a point behaves exactly as a freshly solved one: no decision, witness or digit depends on what the
// cache held, nor on threads.

#include "quadric/algebraic_points.h"
#include "quadric/quadric.h"

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace regrasp {

// Q scaled so that its first non-zero coefficient is 1: equal for Q and every non-zero multiple.
Quadric normalised(const Quadric& q);

// The exact coefficients as text: equal for equal quadrics (normalised ones: for equal surfaces).
std::string quadric_key(const Quadric& q);

class SystemCache {
 public:
  // The points of the system named `key` (the ordered equations: solving is order-sensitive in its
  // representation), from `solve` on a miss; PositiveDimensional is remembered and rethrown.
  template <class Solve>
  std::vector<AlgebraicPoint> points(const std::string& key, Solve solve) {
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      Entry e;
      try {
        for (const AlgebraicPoint& x : solve()) e.points.push_back(x.detached());
      } catch (const PositiveDimensional&) {
        e.positive_dimensional = true;
      }
      for (const AlgebraicPoint& x : e.points) bytes_ += x.bytes();
      if (bytes_ > kBytes) {  // crude bound: start afresh (affects speed only)
        entries_.clear();
        bytes_ = 0;
      }
      it = entries_.emplace(key, std::move(e)).first;
    }
    if (it->second.positive_dimensional) throw PositiveDimensional("the system " + key + " is not finite");
    std::vector<AlgebraicPoint> out;
    for (const AlgebraicPoint& x : it->second.points) out.push_back(x.detached());
    return out;
  }

 private:
  static constexpr std::size_t kBytes = std::size_t{96} << 20;
  struct Entry {
    std::vector<AlgebraicPoint> points;
    bool positive_dimensional = false;
  };
  std::unordered_map<std::string, Entry> entries_;
  std::size_t bytes_ = 0;
};

}  // namespace regrasp
