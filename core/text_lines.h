// The lines of a text file as whitespace-separated tokens with their line numbers, comments and
// blank lines dropped; plus the exact reading of a number or a count token, failing with the line.
#pragma once

#include "core/rational.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace regrasp {

struct TextLine {
  std::size_t number;                    // 1-based, of the line's first physical line
  std::vector<std::string_view> tokens;  // never empty
};

class TextLines {
 public:
  // `comment`: the character starting a comment to the end of the line ('\0' for none).
  // `join_continuations`: a line ending in '\' continues on the next one (OBJ).
  TextLines(std::string_view text, char comment, bool join_continuations = false);
  // The next line holding a token, or nullopt at the end of the text.
  std::optional<TextLine> next();

 private:
  std::string_view rest_;
  std::size_t number_ = 0;
  char comment_;
  bool join_continuations_;
};

// "<source>: line <n>: <reason>" as an InputError.
[[noreturn]] void fail_at_line(const std::string& source, std::size_t line, const std::string& reason);

// The exact value of a coordinate token (parse_rational), or an InputError naming the line.
Rational exact_number(std::string_view token, const std::string& source, std::size_t line);

// A non-negative decimal integer token (a count or a 0-based index), or an InputError.
std::size_t count_token(std::string_view token, const std::string& source, std::size_t line);

// ASCII case-insensitive equality, for keywords.
bool same_keyword(std::string_view a, std::string_view b);

}  // namespace regrasp
