// Enumeration of combos: sets of four faces whose internal normals theta-positively span R^3.
// Two enumerators that must agree exactly: the paper's range search and brute force.
#pragma once

#include "core/rational.h"
#include "core/vec3.h"

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace regrasp {

using Combo = std::array<std::size_t, 4>;  // face ids, strictly increasing

enum class ComboMethod { range_tree, brute_force };

// Inputs: normals (one per face, exact, non-zero, any positive scale), mu >= 0
// (mu = 0: plain positive spanning). Output: every combo once, sorted lexicographically.
std::vector<Combo> enumerate_combos(const std::vector<Vec3q>& normals, const Rational& mu,
                                    ComboMethod method = ComboMethod::range_tree);

// The same combos handed to `visit` one by one, in no particular order, without storing them.
void for_each_combo(const std::vector<Vec3q>& normals, const Rational& mu, ComboMethod method,
                    const std::function<void(const Combo&)>& visit);

}  // namespace regrasp
