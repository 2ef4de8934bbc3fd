// STL, ASCII ("solid", "facet normal", "outer loop", 3 x "vertex", "endloop", "endfacet",
// "endsolid") or binary (80-byte header, little-endian triangle count, 50-byte records).
// Binary floats are converted exactly; ASCII numbers are read exactly from their text.
#include "core/errors.h"
#include "core/point_order.h"
#include "core/read_mesh.h"
#include "core/text_lines.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <map>

namespace regrasp {
namespace {

// STL lists each triangle's corners; one id per distinct point makes the facets share edges.
class VertexWelder {
 public:
  std::size_t id(const Vec3q& p) {
    auto [it, fresh] = ids_.try_emplace(p, mesh_.vertices.size());
    if (fresh) mesh_.vertices.push_back(p);
    return it->second;
  }
  void add_facet(std::vector<std::size_t> facet) { mesh_.facets.push_back(std::move(facet)); }
  RawMesh mesh() && { return std::move(mesh_); }

 private:
  RawMesh mesh_;
  std::map<Vec3q, std::size_t, PointLess> ids_;
};

// ASCII STL is text beginning with "solid"; a binary header may begin with "solid" too, but its
// count and float bytes hold control characters (a count below 2^24 has a zero byte).
bool is_ascii_stl(std::string_view bytes) {
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos || !same_keyword(bytes.substr(start, 5), "solid")) return false;
  for (unsigned char c : bytes)
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\v' && c != '\f') || c == 0x7f) return false;
  return true;
}

class AsciiStl {
 public:
  AsciiStl(std::string_view text, const std::string& source) : lines_(text, '\0'), source_(source) {}

  RawMesh read() && {
    next_line("'solid'");  // is_ascii_stl has seen it
    for (;;) {
      const TextLine facet = next_line("'facet normal' or 'endsolid'");
      if (same_keyword(facet.tokens[0], "endsolid")) break;
      if (facet.tokens.size() != 5 || !same_keyword(facet.tokens[0], "facet") || !same_keyword(facet.tokens[1], "normal"))
        wrong(facet, "'facet normal nx ny nz' or 'endsolid'");
      for (std::size_t k = 2; k < 5; ++k) exact_number(facet.tokens[k], source_, facet.number);  // checked, unused
      expect_exactly({"outer", "loop"});
      std::vector<std::size_t> triangle;
      for (int k = 0; k < 3; ++k) {
        const TextLine vertex = next_line("'vertex x y z'");
        if (vertex.tokens.size() != 4 || !same_keyword(vertex.tokens[0], "vertex")) wrong(vertex, "'vertex x y z'");
        triangle.push_back(welder_.id({exact_number(vertex.tokens[1], source_, vertex.number),
                                       exact_number(vertex.tokens[2], source_, vertex.number),
                                       exact_number(vertex.tokens[3], source_, vertex.number)}));
      }
      expect_exactly({"endloop"});
      expect_exactly({"endfacet"});
      welder_.add_facet(std::move(triangle));
    }
    if (auto extra = lines_.next()) fail_at_line(source_, extra->number, "extra data after endsolid");
    return std::move(welder_).mesh();
  }

 private:
  TextLine next_line(std::string_view expected) {
    auto line = lines_.next();
    if (!line) {
      std::string message = source_;
      message += ": truncated file: expected ";
      message += expected;
      throw InputError(message);
    }
    return *line;
  }
  [[noreturn]] void wrong(const TextLine& line, const std::string& expected) {
    fail_at_line(source_, line.number, "expected " + expected + ", found '" + std::string(line.tokens[0]) + "'");
  }
  // The next line must be exactly these keywords.
  void expect_exactly(std::initializer_list<std::string_view> words) {
    std::string expected;
    for (std::string_view w : words) {
      expected += expected.empty() ? '\'' : ' ';
      expected += w;
    }
    expected += "'";
    const TextLine line = next_line(expected);
    bool match = line.tokens.size() == words.size();
    for (std::size_t k = 0; match && k < words.size(); ++k) match = same_keyword(line.tokens[k], words.begin()[k]);
    if (!match) wrong(line, expected);
  }

  TextLines lines_;
  const std::string& source_;
  VertexWelder welder_;
};

std::uint32_t little_endian_u32(const unsigned char* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

RawMesh read_binary_stl(std::string_view bytes, const std::string& source) {
  constexpr std::uint64_t kHeader = 84, kRecord = 50;
  if (bytes.size() < kHeader)
    throw InputError(source + ": truncated binary STL (" + std::to_string(bytes.size()) +
                     " bytes, shorter than the 84-byte header)");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint64_t count = little_endian_u32(data + 80);
  const std::uint64_t expected = kHeader + kRecord * count;
  if (bytes.size() < expected)
    throw InputError(source + ": truncated binary STL: its header announces " + std::to_string(count) +
                     " triangles (" + std::to_string(expected) + " bytes), the file has " +
                     std::to_string(bytes.size()) + " bytes");
  if (bytes.size() > expected)
    throw InputError(source + ": binary STL has " + std::to_string(bytes.size() - expected) +
                     " bytes after its " + std::to_string(count) + " triangles");
  VertexWelder welder;
  for (std::uint64_t t = 0; t < count; ++t) {
    const unsigned char* r = data + kHeader + kRecord * t;
    auto coordinate = [&](int k) { return std::bit_cast<float>(little_endian_u32(r + 4 * k)); };
    const std::string where = source + ": triangle " + std::to_string(t) + ": ";
    for (int k = 0; k < 3; ++k)  // the stored normal is checked, not used: the vertex order decides
      if (!std::isfinite(coordinate(k))) throw InputError(where + "the normal is not finite");
    std::vector<std::size_t> triangle;
    for (int v = 1; v <= 3; ++v) {
      Vec3q p;
      Rational* c[3] = {&p.x, &p.y, &p.z};
      for (int k = 0; k < 3; ++k) {
        const float value = coordinate(3 * v + k);
        if (!std::isfinite(value))
          throw InputError(where + "vertex " + std::to_string(v - 1) + ": coordinate is not finite");
        *c[k] = rational_from_double(static_cast<double>(value));  // float -> double is exact
      }
      triangle.push_back(welder.id(p));
    }
    welder.add_facet(std::move(triangle));
  }
  return std::move(welder).mesh();
}

}  // namespace

RawMesh read_stl(std::string_view bytes, const std::string& source) {
  if (is_ascii_stl(bytes)) return AsciiStl(bytes, source).read();
  return read_binary_stl(bytes, source);
}

}  // namespace regrasp
