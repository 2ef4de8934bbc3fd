#include "graph/report/report_table.h"

#include "graph/report/html_page.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace regrasp {
namespace {

bool is_number(const std::string& cell) {
  if (cell == "-") return true;
  if (cell.empty()) return false;
  char* end = nullptr;
  std::strtod(cell.c_str(), &end);
  return *end == '\0' || std::string(end) == " %";
}

// Per column: every body cell a number (or "-"), and at least one row.
std::vector<bool> numeric_columns(const ReportTable& t) {
  std::vector<bool> numeric(t.header.size(), !t.rows.empty());
  for (const auto& row : t.rows)
    for (std::size_t c = 0; c < numeric.size() && c < row.size(); ++c) numeric[c] = numeric[c] && is_number(row[c]);
  return numeric;
}

// Characters on screen: UTF-8 continuation bytes do not count.
std::size_t display_width(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

const std::string& cell(const std::vector<std::string>& row, std::size_t c) {
  static const std::string kNone;
  return c < row.size() ? row[c] : kNone;
}

}  // namespace

std::string to_csv(const ReportTable& t) {
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < t.header.size(); ++c) out << (c ? "," : "") << csv_field(cell(row, c));
    out << "\r\n";
  };
  line(t.header);
  for (const auto& row : t.rows) line(row);
  return out.str();
}

std::string to_html(const ReportTable& t) {
  const std::vector<bool> numeric = numeric_columns(t);
  std::ostringstream out;
  out << "<table>\n<tr>";
  for (const std::string& h : t.header) out << "<th>" << html_escape(h) << "</th>";
  out << "</tr>\n";
  for (const auto& row : t.rows) {
    out << "<tr>";
    for (std::size_t c = 0; c < t.header.size(); ++c)
      out << (numeric[c] ? "<td class=\"number\">" : "<td>") << html_escape(cell(row, c)) << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
  return out.str();
}

std::string to_markdown(const ReportTable& t) {
  const std::vector<bool> numeric = numeric_columns(t);
  std::ostringstream out;
  out << '|';
  for (const std::string& h : t.header) out << ' ' << h << " |";
  out << "\n|";
  for (std::size_t c = 0; c < t.header.size(); ++c) out << (numeric[c] ? " ---: |" : " --- |");
  out << '\n';
  for (const auto& row : t.rows) {
    out << '|';
    for (std::size_t c = 0; c < t.header.size(); ++c) out << ' ' << cell(row, c) << " |";
    out << '\n';
  }
  return out.str();
}

std::string to_text(const ReportTable& t) {
  const std::vector<bool> numeric = numeric_columns(t);
  std::vector<std::size_t> width(t.header.size());
  for (std::size_t c = 0; c < width.size(); ++c) {
    width[c] = display_width(t.header[c]);
    for (const auto& row : t.rows) width[c] = std::max(width[c], display_width(cell(row, c)));
  }
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& row) {
    std::string text;
    for (std::size_t c = 0; c < width.size(); ++c) {
      const std::string& v = cell(row, c);
      const std::string pad(width[c] - display_width(v), ' ');
      text += (c ? "  " : "") + (numeric[c] ? pad + v : v + pad);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << '\n';
  };
  line(t.header);
  for (const auto& row : t.rows) line(row);
  return out.str();
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string percent(std::optional<double> share, int decimals) {
  return share ? fixed(100 * *share, decimals) + " %" : "-";
}

}  // namespace regrasp
