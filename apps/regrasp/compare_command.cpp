// `regrasp compare REF.json OTHER.json... [--report DIR]`: each graph against the reference — interior cells
// and links found, missing, spurious, unconfirmed, precision, recall, time — as a terminal table and, with
// --report, as DIR/comparison.csv and DIR/index.html with SVG plots (counts defined in papers/comparison.md).
#include "apps/regrasp/cli_common.h"
#include "apps/regrasp/commands.h"
#include "core/errors.h"
#include "graph/graph_json.h"
#include "graph/report/graph_comparison.h"
#include "graph/report/html_page.h"
#include "graph/report/report_table.h"
#include "graph/report/svg_plot.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace regrasp::cli {
namespace {

struct CompareOptions {
  std::string reference;
  std::vector<std::string> others;
  std::string report;
};

struct Compared {
  std::string name;
  SwitchingGraph graph;
  GraphComparison comparison;
};

std::optional<double> total_seconds(const SwitchingGraph& g) {
  auto it = g.timing.find("total");
  return it == g.timing.end() ? std::nullopt : std::optional<double>(it->second);
}

std::string count_text(std::size_t n) { return std::to_string(n); }

// One row per graph; `machine` picks the CSV header (unique snake_case names) over the terminal's.
ReportTable comparison_table(const std::vector<Compared>& rows, bool machine) {
  ReportTable t;
  for (const char* kind : {"cells", "links"})
    for (const char* what : {"found", "missing", "spurious", "unconfirmed", "precision", "recall"})
      t.header.push_back(machine ? std::string(kind) + "_" + what
                                 : std::string(what) == "found" ? std::string(kind) + " found" : std::string(what));
  t.header.insert(t.header.begin(), {"graph", "method"});
  t.header.push_back(machine ? "seconds" : "time (s)");
  for (const Compared& r : rows) {
    std::vector<std::string> row{r.name, describe_method(r.graph.method)};
    for (const ElementCounts* c : {&r.comparison.cells, &r.comparison.links}) {
      row.insert(row.end(), {count_text(c->found), count_text(c->missing), count_text(c->spurious),
                             count_text(c->unconfirmed)});
      if (machine) {
        const auto share = [](std::optional<double> v) { return v ? fixed(*v, 6) : std::string(); };
        row.insert(row.end(), {share(precision(*c)), share(recall(*c))});
      } else {
        row.insert(row.end(), {percent(precision(*c)), percent(recall(*c))});
      }
    }
    const std::optional<double> s = total_seconds(r.graph);
    row.push_back(s ? fixed(*s, machine ? 6 : 3) : machine ? "" : "-");
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string reference_line(const std::string& name, const SwitchingGraph& g) {
  return "reference: " + name + " (" + describe_method(g.method) + "; " + g.object.path + ", " +
         std::to_string(g.object.faces) + " faces, mu = " + to_string(g.mu) + "; " +
         std::to_string(g.stats.count("cells_interior") ? g.stats.at("cells_interior") : 0) + " interior cells, " +
         std::to_string(g.stats.count("links_interior") ? g.stats.at("links_interior") : 0) + " interior links)";
}

std::string report_page(const std::string& reference_name, const SwitchingGraph& reference,
                        const std::vector<Compared>& rows) {
  PlotAxes shares{"Precision and recall against the reference", "graph", "share", false, false, 0.0, 1.05, {}, {}};
  PlotAxes times{"Time (timing.total)", "graph", "seconds", false, true, std::nullopt, std::nullopt, {}, {}};
  std::vector<PlotSeries> share_series(4), time_series(1);
  const char* labels[4] = {"cells: recall", "cells: precision", "links: recall", "links: precision"};
  for (std::size_t k = 0; k < 4; ++k) {
    share_series[k].label = labels[k];
    share_series[k].line = false;
    share_series[k].color = static_cast<int>(k);
  }
  time_series[0].label = "total";
  time_series[0].line = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string tag = "#" + std::to_string(i + 1);
    shares.x_categories.push_back(tag);
    times.x_categories.push_back(tag);
    const double x = static_cast<double>(i);
    const std::optional<double> values[4] = {recall(rows[i].comparison.cells), precision(rows[i].comparison.cells),
                                             recall(rows[i].comparison.links), precision(rows[i].comparison.links)};
    for (std::size_t k = 0; k < 4; ++k)
      if (values[k]) {
        share_series[k].x.push_back(x);
        share_series[k].y.push_back(*values[k]);
      }
    if (const auto s = total_seconds(rows[i].graph)) {
      time_series[0].x.push_back(x);
      time_series[0].y.push_back(*s);
    }
  }
  ReportTable table = comparison_table(rows, false);
  table.header.insert(table.header.begin(), "#");
  for (std::size_t i = 0; i < rows.size(); ++i) table.rows[i].insert(table.rows[i].begin(), "#" + std::to_string(i + 1));
  std::string body = "<p>" + html_escape(reference_line(reference_name, reference)) + "</p>\n" + to_html(table) +
                     "<p class=\"note\">Counts are of interior cells and links. <b>Missing</b>: interior in the "
                     "reference, not in the graph. <b>Spurious</b>: interior in the graph, touching or empty in the "
                     "reference (for a link, also when the reference has one of its cells touching or empty). "
                     "<b>Unconfirmed</b>: interior in the graph, unknown to the reference. Precision = found / "
                     "(found + spurious); recall = found / interior in the reference. CSV: "
                     "<a href=\"comparison.csv\">comparison.csv</a>.</p>\n<div class=\"figures\">\n" +
                     svg_plot(shares, share_series) + svg_plot(times, time_series) + "</div>\n";
  return html_page("Switching graphs compared with " + reference_name, body);
}

void run_compare(const CompareOptions& options) {
  const SwitchingGraph reference = read_switching_graph_file(options.reference);
  std::vector<Compared> rows;
  for (const std::string& name : options.others) {
    SwitchingGraph g = read_switching_graph_file(name);
    require_comparable(reference, options.reference, g, name);
    GraphComparison c = compare_graphs(reference, g);
    rows.push_back({name, std::move(g), c});
  }
  std::cout << reference_line(options.reference, reference) << '\n' << to_text(comparison_table(rows, false));
  if (options.report.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(options.report, ec);
  if (ec) throw OutputError(options.report + ": cannot create the report directory (" + ec.message() + ")");
  const std::string csv = to_csv(comparison_table(rows, true)), html = report_page(options.reference, reference, rows);
  write_output_file((fs::path(options.report) / "comparison.csv").string(), [&](std::ostream& out) { out << csv; });
  write_output_file((fs::path(options.report) / "index.html").string(), [&](std::ostream& out) { out << html; });
  std::cout << "report: " << (fs::path(options.report) / "index.html").string() << '\n';
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand("compare", "Compare switching graphs with a reference graph of the same object");
  command->add_option("reference", options->reference, "The reference graph (regrasp-switching-graph/1 JSON)")
      ->required();
  command->add_option("graphs", options->others, "The graphs to compare with it")->required();
  command->add_option("--report", options->report, "Also write DIR/comparison.csv and DIR/index.html (SVG plots)");
  command->callback([options] { run_compare(*options); });
}

}  // namespace regrasp::cli
