// A table of text cells for the reports, written as CSV (RFC 4180), an HTML table, a Markdown table or
// aligned terminal text; numeric columns (every cell a number or "-") are right-aligned.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace regrasp {

struct ReportTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
};

std::string to_csv(const ReportTable& table);
std::string to_html(const ReportTable& table);
std::string to_markdown(const ReportTable& table);
std::string to_text(const ReportTable& table);  // columns padded to their width, two spaces apart

// Number formatting shared by the reports: fixed decimals, and a share as a percentage ("-" when unknown).
std::string fixed(double value, int decimals);
std::string percent(std::optional<double> share, int decimals = 1);

}  // namespace regrasp
