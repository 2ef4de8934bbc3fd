// Wavefront OBJ: "v x y z [w]" or "v x y z r g b", "f" with "i", "i/t", "i//n" or "i/t/n" items
// (1-based, negative = relative to the last vertex); texture, normal, group, smoothing and material
// statements are ignored, any other statement is an error. '#' comments, '\' continues a line.
#include "core/errors.h"
#include "core/read_mesh.h"
#include "core/text_lines.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <span>

namespace regrasp {
namespace {

constexpr std::array<std::string_view, 8> kIgnoredStatements = {"vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib"};

bool is_signed_integer(std::string_view s) {
  if (!s.empty() && s.front() == '-') s.remove_prefix(1);
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Vec3q read_vertex(std::span<const std::string_view> args, const std::string& source, std::size_t line) {
  if (args.size() != 3 && args.size() != 4 && args.size() != 6)
    fail_at_line(source, line, "vertex: expected 'x y z', 'x y z w' or 'x y z r g b', found " +
                                   std::to_string(args.size()) + " numbers");
  std::vector<Rational> numbers;
  for (std::string_view a : args) numbers.push_back(exact_number(a, source, line));
  if (args.size() == 4 && numbers[3] != 1)
    fail_at_line(source, line, "vertex weight w = " + to_string(numbers[3]) + " (only w = 1 is supported)");
  return {numbers[0], numbers[1], numbers[2]};
}

// One "i[/t[/n]]" item as a 0-based vertex id, given the number of vertices read so far.
std::size_t read_face_vertex(std::string_view item, std::size_t vertices_so_far, const std::string& source,
                             std::size_t line) {
  const std::string_view index = item.substr(0, item.find('/'));
  std::string_view rest = item.substr(index.size());
  std::size_t slashes = 0;
  while (!rest.empty()) {  // "/t", "/t/n", "//n": each part empty or an integer, at most two parts
    rest.remove_prefix(1);
    const std::string_view part = rest.substr(0, rest.find('/'));
    rest.remove_prefix(part.size());
    if (++slashes > 2 || !(part.empty() || is_signed_integer(part)))
      fail_at_line(source, line, "bad face item '" + std::string(item) + "'");
  }
  long long value = 0;
  auto [end, error] = std::from_chars(index.data(), index.data() + index.size(), value);
  if (error != std::errc() || end != index.data() + index.size())
    fail_at_line(source, line, "bad face item '" + std::string(item) + "'");
  if (value == 0) fail_at_line(source, line, "vertex index 0 (OBJ indices start at 1)");
  if (value > 0) return static_cast<std::size_t>(value - 1);
  if (static_cast<unsigned long long>(-value) > vertices_so_far)
    fail_at_line(source, line, "vertex index " + std::string(index) + " refers before the first vertex");
  return vertices_so_far - static_cast<std::size_t>(-value);
}

}  // namespace

RawMesh read_obj(std::string_view text, const std::string& source) {
  TextLines lines(text, '#', true);
  RawMesh mesh;
  std::vector<std::size_t> face_line;
  while (auto line = lines.next()) {
    const std::string_view statement = line->tokens.front();
    const std::span<const std::string_view> args = std::span(line->tokens).subspan(1);
    if (statement == "v") {
      mesh.vertices.push_back(read_vertex(args, source, line->number));
    } else if (statement == "f") {
      std::vector<std::size_t> facet;
      for (std::string_view item : args) facet.push_back(read_face_vertex(item, mesh.vertices.size(), source, line->number));
      mesh.facets.push_back(std::move(facet));
      face_line.push_back(line->number);
    } else if (std::find(kIgnoredStatements.begin(), kIgnoredStatements.end(), statement) == kIgnoredStatements.end()) {
      fail_at_line(source, line->number, "unsupported OBJ statement '" + std::string(statement) + "'");
    }
  }
  // Positive indices may refer forward, so the range is known only at the end.
  for (std::size_t f = 0; f < mesh.facets.size(); ++f)
    for (std::size_t v : mesh.facets[f])
      if (v >= mesh.vertices.size())
        fail_at_line(source, face_line[f], "vertex index " + std::to_string(v + 1) + " out of range (the file has " +
                                               std::to_string(mesh.vertices.size()) + " vertices)");
  return mesh;
}

}  // namespace regrasp
