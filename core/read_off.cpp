// OFF: "OFF", the counts "vertices faces [edges]" (on the header line or the next), one vertex
// "x y z" per line, one face "k i_1 .. i_k [r g b [a]]" per line; '#' starts a comment.
#include "core/errors.h"
#include "core/read_mesh.h"
#include "core/text_lines.h"

#include <cctype>
#include <span>

namespace regrasp {
namespace {

bool is_keyword(std::string_view token) { return std::isalpha(static_cast<unsigned char>(token.front())) != 0; }

[[noreturn]] void truncated(const std::string& source, const std::string& what, std::size_t found, std::size_t expected) {
  std::string message = source;
  message += ": truncated file: " + std::to_string(found) + " of " + std::to_string(expected) + " " + what;
  throw InputError(message);
}

}  // namespace

RawMesh read_off(std::string_view text, const std::string& source) {
  TextLines lines(text, '#');
  auto line = lines.next();
  if (!line) throw InputError(source + ": empty file (no OFF header)");
  std::span<const std::string_view> counts = line->tokens;
  if (is_keyword(counts.front())) {
    // COFF, NOFF, 4OFF, "OFF BINARY" ... carry data this reader would have to guess at.
    const bool plain = counts.front() == "OFF";
    if (!plain || (counts.size() > 1 && is_keyword(counts[1])))
      fail_at_line(source, line->number, "unsupported OFF variant '" + std::string(counts[plain ? 1 : 0]) +
                                             "' (plain ASCII OFF expected)");
    counts = counts.subspan(1);
    if (counts.empty()) {
      line = lines.next();
      if (!line) throw InputError(source + ": truncated file: no counts after the OFF header");
      counts = line->tokens;
    }
  }
  if (counts.size() != 2 && counts.size() != 3)
    fail_at_line(source, line->number, "expected the counts 'vertices faces [edges]', found " +
                                           std::to_string(counts.size()) + " tokens");
  const std::size_t vertex_count = count_token(counts[0], source, line->number);
  const std::size_t face_count = count_token(counts[1], source, line->number);
  if (counts.size() == 3) count_token(counts[2], source, line->number);  // the edge count is not used

  RawMesh mesh;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    line = lines.next();
    if (!line) truncated(source, "vertices", v, vertex_count);
    const auto& t = line->tokens;
    if (t.size() != 3)
      fail_at_line(source, line->number, "vertex " + std::to_string(v) + ": expected 3 coordinates, found " +
                                             std::to_string(t.size()));
    mesh.vertices.push_back({exact_number(t[0], source, line->number), exact_number(t[1], source, line->number),
                             exact_number(t[2], source, line->number)});
  }
  for (std::size_t f = 0; f < face_count; ++f) {
    line = lines.next();
    if (!line) truncated(source, "faces", f, face_count);
    const auto& t = line->tokens;
    const std::string face = "face " + std::to_string(f) + ": ";
    const std::size_t k = count_token(t[0], source, line->number);
    if (t.size() - 1 < k)
      fail_at_line(source, line->number, face + "expected " + std::to_string(k) + " vertex indices, found " +
                                             std::to_string(t.size() - 1));
    std::vector<std::size_t> facet;
    for (std::size_t j = 1; j <= k; ++j) {
      facet.push_back(count_token(t[j], source, line->number));
      if (facet.back() >= vertex_count)
        fail_at_line(source, line->number, face + "vertex index " + std::to_string(facet.back()) +
                                               " out of range (the file has " + std::to_string(vertex_count) +
                                               " vertices)");
    }
    // An RGB or RGBA colour may follow the indices; anything else means the count is wrong.
    const std::size_t extra = t.size() - 1 - k;
    if (extra != 0 && extra != 3 && extra != 4)
      fail_at_line(source, line->number, face + std::to_string(extra) + " extra tokens after the " +
                                             std::to_string(k) + " vertex indices");
    for (std::size_t j = k + 1; j < t.size(); ++j) exact_number(t[j], source, line->number);
    mesh.facets.push_back(std::move(facet));
  }
  if (auto extra = lines.next()) fail_at_line(source, extra->number, "extra data after the last face");
  return mesh;
}

}  // namespace regrasp
