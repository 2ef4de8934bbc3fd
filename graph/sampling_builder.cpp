#include "graph/sampling_builder.h"

#include "core/errors.h"
#include "core/stopwatch.h"
#include "core/union_volume.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <random>

namespace regrasp {

namespace {

constexpr std::uint32_t kNoSample = std::numeric_limits<std::uint32_t>::max();

// seed_seq's mixing and mt19937_64's seeding from it are specified by the C++ standard, and the double
// is built from the top 53 bits by hand: the sequence is the same with every standard library.
std::mt19937_64 chunk_generator(std::uint64_t seed, std::uint64_t chunk) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(chunk), static_cast<std::uint32_t>(chunk >> 32)};
  return std::mt19937_64(seq);
}

double unit_interval(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1p-53; }

Vec3d draw_point(std::mt19937_64& generator, const Vec3d& lo, const Vec3d& hi) {
  double x = lo.x + unit_interval(generator) * (hi.x - lo.x);  // one statement per coordinate: x, y, z order
  double y = lo.y + unit_interval(generator) * (hi.y - lo.y);
  double z = lo.z + unit_interval(generator) * (hi.z - lo.z);
  return {x, y, z};
}

Vec3q exact(const Vec3d& p) { return {rational_from_double(p.x), rational_from_double(p.y), rational_from_double(p.z)}; }

// Whether the double point x is in the interior of u, decided exactly: the certified filter answers
// `inside` only when every inequality of U holds strictly with margin (so a neighbourhood of x is in U),
// `outside` only when x is certainly not in U; what it cannot decide goes to the exact locate.
bool strictly_inside(const UnionVolume& u, const Vec3d& x, std::uint64_t& exact_tests) {
  switch (u.filter()(x)) {
    case FilterVerdict::inside: return true;
    case FilterVerdict::outside: return false;
    case FilterVerdict::uncertain: break;
  }
  ++exact_tests;
  return u.locate(exact(x)) == Location::inside;
}

bool has(const std::uint64_t* row, std::size_t face) { return (row[face / 64] >> (face % 64)) & 1; }

// Which combos lie within a face set: combos with first face a form a range, sorted by second face,
// so a walk over the pairs a < b of the set finds them without looking at any other combo.
class ComboIndex {
 public:
  ComboIndex(const std::vector<Combo>& combos, std::size_t faces) : combos_(combos), first_(faces + 1, 0) {
    for (const Combo& c : combos) ++first_[c[0] + 1];
    for (std::size_t f = 0; f < faces; ++f) first_[f + 1] += first_[f];
  }

  // Calls found(combo index) for every combo whose faces are all in `set` (sorted faces, and as bits).
  template <class Found>
  void for_each_within(const std::vector<std::uint32_t>& set, const std::uint64_t* bits, Found&& found) const {
    for (std::size_t i = 0; i + 3 < set.size(); ++i) {
      auto at = combos_.begin() + static_cast<std::ptrdiff_t>(first_[set[i]]);
      const auto end = combos_.begin() + static_cast<std::ptrdiff_t>(first_[set[i] + 1]);
      for (std::size_t j = i + 1; j + 2 < set.size() && at != end; ++j) {
        at = std::partition_point(at, end, [b = set[j]](const Combo& c) { return c[1] < b; });
        for (; at != end && (*at)[1] == set[j]; ++at)
          if (has(bits, (*at)[2]) && has(bits, (*at)[3]))
            found(static_cast<std::uint32_t>(at - combos_.begin()));
      }
    }
  }

 private:
  const std::vector<Combo>& combos_;
  std::vector<std::size_t> first_;
};

// The candidate links: for each combo i, the combos j > i sharing three faces with it, each pair with a
// dense id. Two such combos share exactly one triple, so grouping the combos by triple lists each once.
class LinkIndex {
 public:
  explicit LinkIndex(const std::vector<Combo>& combos) : offsets_(combos.size() + 1, 0) {
    std::vector<std::pair<std::array<std::size_t, 3>, std::uint32_t>> triples;
    triples.reserve(4 * combos.size());
    for (std::uint32_t i = 0; i < combos.size(); ++i)
      for (std::size_t drop = 0; drop < 4; ++drop) {
        std::array<std::size_t, 3> t{};
        for (std::size_t k = 0, m = 0; k < 4; ++k)
          if (k != drop) t[m++] = combos[i][k];
        triples.emplace_back(t, i);
      }
    std::sort(triples.begin(), triples.end());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t a = 0, b = 0; a < triples.size(); a = b) {
      while (b < triples.size() && triples[b].first == triples[a].first) ++b;
      for (std::size_t i = a; i < b; ++i)
        for (std::size_t j = i + 1; j < b; ++j) pairs.emplace_back(triples[i].second, triples[j].second);
    }
    std::sort(pairs.begin(), pairs.end());
    for (auto [i, j] : pairs) ++offsets_[i + 1];
    for (std::size_t i = 0; i < combos.size(); ++i) offsets_[i + 1] += offsets_[i];
    partners_.reserve(pairs.size());
    for (auto [i, j] : pairs) partners_.push_back(j);
  }

  std::size_t size() const { return partners_.size(); }
  std::size_t begin(std::uint32_t combo) const { return offsets_[combo]; }
  std::size_t end(std::uint32_t combo) const { return offsets_[combo + 1]; }
  std::uint32_t partner(std::size_t id) const { return partners_[id]; }
  std::uint32_t owner(std::size_t id) const {
    return static_cast<std::uint32_t>(std::upper_bound(offsets_.begin(), offsets_.end(), id) - offsets_.begin() - 1);
  }

 private:
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> partners_;
};

// What one chunk of samples yields: each cell and link with the first sample of the chunk that yields it.
struct ChunkFinds {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cells;  // (combo index, sample)
  std::vector<std::pair<std::size_t, std::uint32_t>> links;    // (link id, sample)
  std::uint64_t exact_tests = 0;
};

struct Scratch {
  Scratch(std::size_t faces, std::size_t combos, std::size_t links)
      : row((faces + 63) / 64), in_chunk(combos, 0), at_point(combos, 0), link_in_chunk(links, 0) {}
  std::vector<std::uint64_t> row;  // the faces whose union volume holds the sample in its interior
  std::vector<std::uint8_t> in_chunk, at_point, link_in_chunk;
  std::vector<std::uint32_t> faces, found;
};

// Draws and classifies one chunk of samples: the stage every thread runs.
class ChunkSampler {
 public:
  ChunkSampler(const std::vector<UnionVolume>& volumes, const ComboIndex& combos, const LinkIndex& links,
               std::size_t combo_count, std::uint64_t seed, const Vec3d& lo, const Vec3d& hi)
      : volumes_(volumes), combos_(combos), links_(links), seed_(seed), lo_(lo), hi_(hi),
        scratch_([faces = volumes.size(), combo_count, link_count = links.size()] {
          return Scratch(faces, combo_count, link_count);
        }) {}

  // Samples [first, last) of chunk `chunk`; writes their points.
  ChunkFinds operator()(std::size_t chunk, std::size_t first, std::size_t last, std::vector<Vec3d>& points) {
    Scratch& s = scratch_.local();
    ChunkFinds finds;
    std::mt19937_64 generator = chunk_generator(seed_, chunk);
    for (std::size_t sample = first; sample < last; ++sample) {
      const Vec3d p = points[sample] = draw_point(generator, lo_, hi_);
      std::fill(s.row.begin(), s.row.end(), 0);
      s.faces.clear();
      for (std::uint32_t f = 0; f < volumes_.size(); ++f)
        if (strictly_inside(volumes_[f], p, finds.exact_tests)) {
          s.row[f / 64] |= std::uint64_t{1} << (f % 64);
          s.faces.push_back(f);
        }
      if (s.faces.size() >= 4) match(static_cast<std::uint32_t>(sample), s, finds);
    }
    for (auto [c, sample] : finds.cells) s.in_chunk[c] = 0;
    for (auto [id, sample] : finds.links) s.link_in_chunk[id] = 0;
    return finds;
  }

 private:
  // The combos within the sample's face set are its cells; the candidate links between two of them
  // are its links (their five faces are all in the set).
  void match(std::uint32_t sample, Scratch& s, ChunkFinds& finds) const {
    s.found.clear();
    combos_.for_each_within(s.faces, s.row.data(), [&](std::uint32_t c) { s.found.push_back(c); });
    for (std::uint32_t c : s.found)
      if (!s.in_chunk[c]) {
        s.in_chunk[c] = 1;
        finds.cells.emplace_back(c, sample);
      }
    if (s.found.size() < 2) return;
    for (std::uint32_t c : s.found) s.at_point[c] = 1;
    for (std::uint32_t c : s.found)
      for (std::size_t id = links_.begin(c); id < links_.end(c); ++id)
        if (s.at_point[links_.partner(id)] && !s.link_in_chunk[id]) {
          s.link_in_chunk[id] = 1;
          finds.links.emplace_back(id, sample);
        }
    for (std::uint32_t c : s.found) s.at_point[c] = 0;
  }

  const std::vector<UnionVolume>& volumes_;
  const ComboIndex& combos_;
  const LinkIndex& links_;
  std::uint64_t seed_;
  Vec3d lo_, hi_;
  tbb::enumerable_thread_specific<Scratch> scratch_;
};

}  // namespace

Vec3d sample_point(std::uint64_t seed, const Vec3d& lo, const Vec3d& hi, std::uint64_t index) {
  std::mt19937_64 generator = chunk_generator(seed, index / kSamplingChunkSize);
  Vec3d p{};
  for (std::uint64_t k = 0; k <= index % kSamplingChunkSize; ++k) p = draw_point(generator, lo, hi);
  return p;
}

SwitchingGraph build_by_sampling(const Polyhedron& polyhedron, const Rational& mu, std::vector<Combo> combos,
                                 const SamplingOptions& options) {
  if (options.samples >= kNoSample)
    throw InputError("samples: " + std::to_string(options.samples) + " is more than the limit " +
                     std::to_string(kNoSample - 1));
  const std::size_t n = polyhedron.faces.size();
  const std::size_t samples = static_cast<std::size_t>(options.samples);
  const std::size_t chunks = (samples + kSamplingChunkSize - 1) / kSamplingChunkSize;
  std::sort(combos.begin(), combos.end());
  SwitchingGraph g;
  g.mu = mu;

  Stopwatch start;
  std::vector<UnionVolume> volumes;
  volumes.reserve(n);
  for (std::size_t f = 0; f < n; ++f) volumes.emplace_back(polyhedron, f, mu);
  ComboIndex combo_index(combos, n);
  LinkIndex link_index(combos);
  g.timing["union_volumes"] = start.seconds();

  // Draw and classify every sample, chunk by chunk; the witness of an item is its first sample overall.
  start.restart();
  const Vec3d lo = convert<double>(options.region.lo, [](const Rational& q) { return q.get_d(); });
  const Vec3d hi = convert<double>(options.region.hi, [](const Rational& q) { return q.get_d(); });
  std::vector<Vec3d> points(samples);
  std::vector<ChunkFinds> finds(chunks);
  ChunkSampler sampler(volumes, combo_index, link_index, combos.size(), options.seed, lo, hi);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t chunk) {
    std::size_t first = chunk * kSamplingChunkSize, last = std::min(samples, first + kSamplingChunkSize);
    finds[chunk] = sampler(chunk, first, last, points);
    if (options.progress) options.progress->advance(last - first);
  });
  std::vector<std::uint32_t> cell_witness(combos.size(), kNoSample), link_witness(link_index.size(), kNoSample);
  std::uint64_t exact_tests = 0;
  for (const ChunkFinds& chunk : finds) {  // chunks in sample order: the first one seen is the smallest
    for (auto [c, s] : chunk.cells)
      if (cell_witness[c] == kNoSample) cell_witness[c] = s;
    for (auto [id, s] : chunk.links)
      if (link_witness[id] == kNoSample) link_witness[id] = s;
    exact_tests += chunk.exact_tests;
  }
  g.timing["sampling"] = start.seconds();

  // A sample proves a cell or link interior; what no sample hit stays unclassified.
  for (std::uint32_t c = 0; c < combos.size(); ++c)
    if (cell_witness[c] != kNoSample) {
      Cell& cell = g.cells[combos[c]];
      cell.status = CellStatus::interior;
      cell.witness = exact(points[cell_witness[c]]);
    }
  for (std::size_t id = 0; id < link_index.size(); ++id)
    if (link_witness[id] != kNoSample) {
      Link& link = g.links[LinkKey{combos[link_index.owner(id)], combos[link_index.partner(id)]}];
      link.status = CellStatus::interior;
      link.witness = exact(points[link_witness[id]]);
    }

  g.combos = std::move(combos);
  g.method.name = "sampling";
  auto corner = [](const Vec3q& v) { return std::vector<std::string>{to_string(v.x), to_string(v.y), to_string(v.z)}; };
  g.method.parameters = {{"samples", options.samples},
                         {"seed", options.seed},
                         {"generator", std::string("mt19937_64, seed_seq(seed, chunk), 53-bit uniform")},
                         {"chunk_size", std::uint64_t{kSamplingChunkSize}},
                         {"region_min", corner(options.region.lo)},
                         {"region_max", corner(options.region.hi)}};
  g.stats["samples"] = options.samples;
  g.stats["membership_tests"] = options.samples * n;
  g.stats["exact_tests"] = exact_tests;
  update_counts(g);
  return g;
}

}  // namespace regrasp
