// The paper's random-sampling builder (§III-D, SPEC §4): seeded uniform points in a box, each tested
// against every face's union volume; a point strictly inside the union volumes of faces L certifies
// every combo within L as an interior cell and every pair of them sharing three faces as a link.
#pragma once

#include "core/combos.h"
#include "core/polyhedron.h"
#include "core/progress.h"
#include "core/sampling_region.h"
#include "graph/switching_graph.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace regrasp {

// Samples come in chunks of this many; chunk k is drawn from its own generator seeded from (seed, k),
// so the result does not depend on the thread count and N samples are a prefix of N' > N samples.
inline constexpr std::size_t kSamplingChunkSize = 1024;

struct SamplingOptions {
  std::uint64_t samples = 20000;  // at most 2^32 - 1
  std::uint64_t seed = 1;
  Box region;                     // where to draw (rational corners, rounded to double for drawing)
  Progress* progress = nullptr;   // advanced by the number of samples tested
};

// Sample `index` of the sequence for `seed` in the box [lo, hi] (doubles): the very point the builder tests.
Vec3d sample_point(std::uint64_t seed, const Vec3d& lo, const Vec3d& hi, std::uint64_t index);

// Inputs: polyhedron, mu > 0, its combos (sorted, as enumerate_combos returns them), options.
// Output: combos, the cells and links found (status interior, witness = the strictly interior sample of
// smallest index, components unknown), method "sampling" with its parameters, stats and timing.
// The object info is left for the caller. Each (sample, face) is decided exactly (certified filter, exact
// locate when it cannot decide): a witness is in the interior of every union volume of its cell or link.
SwitchingGraph build_by_sampling(const Polyhedron& polyhedron, const Rational& mu, std::vector<Combo> combos,
                                 const SamplingOptions& options);

}  // namespace regrasp
