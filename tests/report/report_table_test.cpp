// The report building blocks on hand-made input: CSV quoting (RFC 4180), HTML escaping, numeric columns
// right-aligned in text and Markdown, and the SVG plot drawing exactly the points that fit its axes.
#include "graph/report/html_page.h"
#include "graph/report/report_table.h"
#include "graph/report/svg_plot.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace regrasp;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const ReportTable kTable{{"name", "count"}, {{"a, \"b\"", "12"}, {"<c>", "3"}}};

TEST(ReportTable, CsvQuotesCommasAndQuotes) {
  EXPECT_EQ(to_csv(kTable), "name,count\r\n\"a, \"\"b\"\"\",12\r\n<c>,3\r\n");
}

TEST(ReportTable, HtmlEscapesAndMarksNumbers) {
  const std::string html = to_html(kTable);
  EXPECT_NE(html.find("<td>&lt;c&gt;</td><td class=\"number\">3</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("a, &quot;b&quot;"), std::string::npos) << html;
}

TEST(ReportTable, TextAndMarkdownAlignNumbersRight) {
  // Widths 6 and 5, two spaces between: "name" + 2 pad + 2, "   12" and "    3" right-aligned.
  EXPECT_EQ(to_text(kTable), "name    count\na, \"b\"     12\n<c>         3\n");
  EXPECT_EQ(to_markdown(kTable), "| name | count |\n| --- | ---: |\n| a, \"b\" | 12 |\n| <c> | 3 |\n");
  // A column with text in it is not numeric; "-" and percentages are.
  const ReportTable mixed{{"x", "share"}, {{"1", "50.0 %"}, {"two", "-"}}};
  EXPECT_EQ(to_markdown(mixed), "| x | share |\n| --- | ---: |\n| 1 | 50.0 % |\n| two | - |\n");
}

TEST(ReportTable, Formats) {
  EXPECT_EQ(fixed(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(percent(0.5), "50.0 %");
  EXPECT_EQ(percent(std::nullopt), "-");
  EXPECT_EQ(html_escape("a<b & 'c'"), "a&lt;b &amp; &#39;c&#39;");
}

TEST(SvgPlot, DrawsThePointsThatFitAndEscapesLabels) {
  PlotAxes axes;
  axes.title = "recall <cells>";
  axes.log_y = true;
  PlotSeries s{"a & b", {1, 2, 3, 4}, {0.5, 0, -1, 2}, {}, {}, -1, false, true};
  const std::string svg = svg_plot(axes, {s});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("recall &lt;cells&gt;"), std::string::npos);
  EXPECT_NE(svg.find("a &amp; b"), std::string::npos);
  // y = 0 and y = -1 cannot be drawn on a log axis: two data markers plus the legend's one.
  EXPECT_EQ(occurrences(svg, "<circle"), 3u);
  EXPECT_EQ(occurrences(svg, "<script"), 0u);
}

TEST(SvgPlot, BandsAndFixedRange) {
  PlotAxes axes;
  axes.y_min = 0.0;
  axes.y_max = 1.0;
  PlotSeries s{"recall", {1000, 5000}, {0.5, 0.9}, {0.4, 0.8}, {0.6, 1.5}, 2, true, true};
  const std::string svg = svg_plot(axes, {s});
  // The second band point (1.5) is outside [0, 1]: the band keeps only the first x.
  EXPECT_EQ(occurrences(svg, "<polygon"), 1u);
  EXPECT_NE(svg.find("#009E73"), std::string::npos);  // palette colour 2
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

}  // namespace
