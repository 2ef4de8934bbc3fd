#include "core/text_lines.h"

#include "core/errors.h"

#include <cctype>
#include <charconv>

namespace regrasp {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

void append_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && is_space(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !is_space(line[k])) ++k;
    if (k > start) tokens.push_back(line.substr(start, k - start));
  }
}

}  // namespace

TextLines::TextLines(std::string_view text, char comment, bool join_continuations)
    : rest_(text), comment_(comment), join_continuations_(join_continuations) {}

std::optional<TextLine> TextLines::next() {
  TextLine line{0, {}};
  while (!rest_.empty()) {
    const std::size_t end = std::min(rest_.find('\n'), rest_.size());
    std::string_view physical = rest_.substr(0, end);
    rest_.remove_prefix(std::min(end + 1, rest_.size()));
    ++number_;
    if (comment_ != '\0') physical = physical.substr(0, std::min(physical.find(comment_), physical.size()));
    while (!physical.empty() && is_space(physical.back())) physical.remove_suffix(1);
    const bool continues = join_continuations_ && !physical.empty() && physical.back() == '\\';
    if (continues) physical.remove_suffix(1);
    if (line.tokens.empty()) line.number = number_;
    append_tokens(physical, line.tokens);
    if (!line.tokens.empty() && !continues) break;
  }
  if (line.tokens.empty()) return std::nullopt;
  return line;
}

void fail_at_line(const std::string& source, std::size_t line, const std::string& reason) {
  std::string message = source;
  message += ": line ";
  message += std::to_string(line);
  message += ": ";
  message += reason;
  throw InputError(message);
}

Rational exact_number(std::string_view token, const std::string& source, std::size_t line) {
  if (auto value = parse_rational(token)) return *value;
  fail_at_line(source, line, "'" + std::string(token) + "' is not a finite exact number");
}

std::size_t count_token(std::string_view token, const std::string& source, std::size_t line) {
  std::size_t value = 0;
  auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error == std::errc::result_out_of_range) fail_at_line(source, line, "'" + std::string(token) + "' is too large");
  if (error != std::errc() || end != token.data() + token.size())
    fail_at_line(source, line, "'" + std::string(token) + "' is not a non-negative integer");
  return value;
}

bool same_keyword(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(a[k])) != std::tolower(static_cast<unsigned char>(b[k]))) return false;
  return true;
}

}  // namespace regrasp
