// The exact sign of a sum of rational multiples of products of square roots of rationals,
// sum over subsets S of c_S * prod_{i in S} sqrt(q_i), by eliminating one square root at a time.
#pragma once
//
// Used by `regrasp check` to re-decide theta-positive spanning (SPEC §2) with unit normals
// N_i / sqrt(|N_i|^2) exactly, without the builders' code (papers/graph-check.md §3).

#include "core/rational.h"

#include <cstddef>
#include <vector>

namespace regrasp {

class SquareRootSum {
 public:
  // Precondition: q_i >= 0, at most 16 radicals.
  explicit SquareRootSum(std::vector<Rational> radicands);
  // Adds c * prod_{i in subset} sqrt(q_i); bit i of `subset` selects radical i.
  void add(unsigned subset, const Rational& c);
  int sign() const;

 private:
  std::vector<Rational> radicands_;
  std::vector<Rational> coefficients_;  // indexed by subset
};

}  // namespace regrasp
