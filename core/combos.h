// Enumeration of combos: sets of four faces whose internal normals theta-positively span R^3.
// Two enumerators that must agree exactly: the paper's range search and brute force.
#pragma once

#include "core/rational.h"
#include "core/vec3.h"

#include <array>
#include <cstddef>
#include <vector>

namespace regrasp {

using Combo = std::array<std::size_t, 4>;  // face ids, strictly increasing

enum class ComboMethod { range_tree, brute_force };

// Inputs: normals (one per face, exact, any positive scale), mu > 0.
// Output: every combo once, sorted lexicographically.
std::vector<Combo> enumerate_combos(const std::vector<Vec3q>& normals, const Rational& mu,
                                    ComboMethod method = ComboMethod::range_tree);

}  // namespace regrasp
