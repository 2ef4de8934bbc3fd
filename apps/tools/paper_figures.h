// The paper's published figures (Tables I–V, §IV): cells, links and seconds for its Fig. 8(a)–(d), by the
// direct intersection method (Table I) and by random sampling with 1,000 … 20,000 points (Tables II–V,
// averages over 20 runs). Shared by the tools that set our figures beside them.
#pragma once

#include <array>
#include <cstdint>

namespace regrasp::paper {

struct Row {
  double cells, links, seconds;
};

constexpr std::array<const char*, 4> kTableNames{"II", "III", "IV", "V"};
constexpr std::array<std::uint64_t, 4> kSampleCounts{1000, 5000, 10000, 20000};
// kSampling[table][object]: Tables II–V, one row per Fig. 8(a)–(d).
constexpr std::array<std::array<Row, 4>, 4> kSampling{{
    {{{13, 14, 0.4}, {111, 218, 0.8}, {57, 92, 3.9}, {111, 236, 5.1}}},           // Table II, 1,000
    {{{20, 24, 1.6}, {158, 304, 2.3}, {184, 269, 6.3}, {319, 701, 8.8}}},         // Table III, 5,000
    {{{22, 24, 2.9}, {177, 384, 4.4}, {482, 1071, 9.9}, {371, 854, 13.3}}},       // Table IV, 10,000
    {{{22, 24, 5.0}, {177, 384, 7.8}, {560, 1346, 16.7}, {553, 1392, 20.3}}}}};   // Table V, 20,000
// Table I, the direct intersection method, Fig. 8(a)–(d).
constexpr std::array<Row, 4> kExact{{{22, 24, 6.2}, {177, 384, 99.8}, {684, 2043, 294.0}, {830, 2434, 207.2}}};

}  // namespace regrasp::paper
