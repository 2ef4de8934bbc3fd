#include "graph/report/study_report.h"

#include "core/errors.h"
#include "graph/report/html_page.h"
#include "graph/report/report_table.h"
#include "graph/report/svg_plot.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace regrasp {
namespace {

std::string count(std::size_t n) { return std::to_string(n); }

// (missing + spurious) / reference, in percent: how much of the reference the graph gets wrong.
std::optional<double> error_percent(const ElementCounts& c) {
  if (c.reference == 0) return std::nullopt;
  return 100.0 * static_cast<double>(c.missing + c.spurious) / static_cast<double>(c.reference);
}

PlotSeries sampling_series(const StudyObject& o, int colour, bool cells) {
  PlotSeries s;
  s.label = o.name;
  s.color = colour;
  for (const SamplingSummary& row : sampling_summary(o)) {
    const Spread& r = cells ? row.cell_recall : row.link_recall;
    s.x.push_back(static_cast<double>(row.samples));
    s.y.push_back(r.mean);
    s.low.push_back(r.min);
    s.high.push_back(r.max);
  }
  return s;
}

PlotSeries faceted_series(const StudyObject& o, int colour, const std::string& side, bool cells) {
  PlotSeries s;
  s.label = o.name + " " + side;
  s.color = colour;
  s.dashed = side == "outer";
  for (const StudyRun* r : runs_of(o, "faceted")) {
    if (text_parameter(*r, "side") != side) continue;
    if (const auto e = error_percent(cells ? r->comparison.cells : r->comparison.links)) {
      s.x.push_back(static_cast<double>(integer_parameter(*r, "facets")));
      s.y.push_back(*e);
    }
  }
  return s;
}

// Seconds of one method configuration against the face count, over the objects (mean over seeds).
PlotSeries time_series(const std::vector<StudyObject>& objects, const std::string& label, int colour, bool dashed,
                       const std::function<bool(const StudyRun&)>& select) {
  PlotSeries s;
  s.label = label;
  s.color = colour;
  s.dashed = dashed;
  std::map<std::size_t, std::vector<double>> by_faces;
  for (const StudyObject& o : objects)
    for (const StudyRun& r : o.runs)
      if (select(r)) by_faces[o.faces].push_back(r.seconds);
  for (const auto& [faces, seconds] : by_faces) {
    s.x.push_back(static_cast<double>(faces));
    s.y.push_back(spread(seconds).mean);
  }
  return s;
}

std::vector<double> axis_values(const std::vector<StudyObject>& objects, const std::string& method, const char* key) {
  std::set<double> values;
  for (const StudyObject& o : objects)
    for (const StudyRun* r : runs_of(o, method)) values.insert(static_cast<double>(integer_parameter(*r, key)));
  return {values.begin(), values.end()};
}

ReportTable objects_table(const std::vector<StudyObject>& objects) {
  ReportTable t{{"object", "faces", "combos", "reference", "cells (reference)", "links (reference)",
                 "combo enumeration (s)"}, {}};
  for (const StudyObject& o : objects) {
    const StudyRun& any = o.runs.front();
    t.rows.push_back({o.name, count(o.faces), count(o.combos), o.reference, count(any.comparison.cells.reference),
                      count(any.comparison.links.reference), fixed(o.combo_seconds, 3)});
  }
  return t;
}

ReportTable faceted_table(const std::vector<StudyObject>& objects) {
  ReportTable t{{"object", "side", "m", "cells", "links", "cells missing", "cells spurious", "links missing",
                 "links spurious", "cell error", "link error", "seconds"}, {}};
  for (const StudyObject& o : objects)
    for (const StudyRun* r : runs_of(o, "faceted")) {
      const auto share = [](std::optional<double> e) { return e ? fixed(*e, 1) + " %" : std::string("-"); };
      t.rows.push_back({o.name, text_parameter(*r, "side"), count(integer_parameter(*r, "facets")), count(r->cells),
                        count(r->links), count(r->comparison.cells.missing), count(r->comparison.cells.spurious),
                        count(r->comparison.links.missing), count(r->comparison.links.spurious),
                        share(error_percent(r->comparison.cells)), share(error_percent(r->comparison.links)),
                        fixed(r->seconds, 2)});
    }
  return t;
}

ReportTable sampling_table(const std::vector<StudyObject>& objects) {
  ReportTable t{{"object", "samples", "seeds", "cells (mean)", "links (mean)", "cell recall (mean)",
                 "cell recall (min–max)", "link recall (mean)", "link recall (min–max)", "spurious", "seconds (mean)"},
                {}};
  for (const StudyObject& o : objects)
    for (const SamplingSummary& s : sampling_summary(o))
      t.rows.push_back({o.name, count(s.samples), count(s.seeds), fixed(s.cells.mean, 1), fixed(s.links.mean, 1),
                        percent(s.cell_recall.mean), percent(s.cell_recall.min) + " – " + percent(s.cell_recall.max),
                        percent(s.link_recall.mean), percent(s.link_recall.min) + " – " + percent(s.link_recall.max),
                        count(s.spurious), fixed(s.seconds.mean, 4)});
  return t;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw OutputError(path.string() + ": cannot write the report file");
}

}  // namespace

std::string study_runs_csv(const std::vector<StudyObject>& objects) {
  ReportTable t{{"object", "faces", "combos", "method", "facets", "side", "samples", "seed", "cells", "links"}, {}};
  for (const char* kind : {"cells", "links"})
    for (const char* what : {"reference", "found", "missing", "spurious", "unconfirmed"})
      t.header.push_back(std::string(kind) + "_" + what);
  t.header.push_back("seconds");
  for (const StudyObject& o : objects)
    for (const StudyRun& r : o.runs) {
      const auto parameter = [&](const char* name) {
        const std::uint64_t v = integer_parameter(r, name);
        return v ? count(v) : std::string();
      };
      std::vector<std::string> row{o.name, count(o.faces), count(o.combos), r.method.name, parameter("facets"),
                                   text_parameter(r, "side"), parameter("samples"), parameter("seed"),
                                   count(r.cells), count(r.links)};
      for (const ElementCounts* c : {&r.comparison.cells, &r.comparison.links})
        for (std::size_t v : {c->reference, c->found, c->missing, c->spurious, c->unconfirmed}) row.push_back(count(v));
      row.push_back(fixed(r.seconds, 6));
      t.rows.push_back(std::move(row));
    }
  return to_csv(t);
}

std::vector<std::pair<std::string, std::string>> study_plots(const std::vector<StudyObject>& objects) {
  std::vector<std::pair<std::string, std::string>> plots;
  for (bool cells : {true, false}) {
    const std::string kind = cells ? "cells" : "links";
    PlotAxes axes{"Sampling: recall of " + kind + " (mean, band: min–max over seeds)", "samples",
                  "recall against the reference", false, false, 0.0, 1.02, axis_values(objects, "sampling", "samples"), {}};
    std::vector<PlotSeries> series;
    for (std::size_t k = 0; k < objects.size(); ++k) series.push_back(sampling_series(objects[k], static_cast<int>(k), cells));
    plots.emplace_back("sampling-recall-" + kind + ".svg", svg_plot(axes, series));
  }
  for (bool cells : {true, false}) {
    const std::string kind = cells ? "cells" : "links";
    PlotAxes axes{"Faceted: error in " + kind + " (solid inner, dashed outer)", "facets per pyramid m",
                  "(missing + spurious) / reference, %", true, false, 0.0, std::nullopt,
                  axis_values(objects, "faceted", "facets"), {}};
    std::vector<PlotSeries> series;
    for (std::size_t k = 0; k < objects.size(); ++k)
      for (const char* side : {"inner", "outer"})
        series.push_back(faceted_series(objects[k], static_cast<int>(k), side, cells));
    plots.emplace_back("faceted-error-" + kind + ".svg", svg_plot(axes, series));
  }
  {
    PlotAxes axes{"Time against face count", "faces", "seconds (builder, wall)", false, true, std::nullopt,
                  std::nullopt, {}, {}};
    std::vector<PlotSeries> series;
    const std::vector<double> facets = axis_values(objects, "faceted", "facets"),
                              samples = axis_values(objects, "sampling", "samples");
    int colour = 0;
    series.push_back(time_series(objects, "exact", colour++, false,
                                 [](const StudyRun& r) { return r.method.name == "exact"; }));
    for (double m : {facets.front(), facets.back()})
      for (const char* side : {"inner", "outer"})
        series.push_back(time_series(objects, "faceted m=" + fixed(m, 0) + " " + side, colour++, side[0] == 'o',
                                     [m, side](const StudyRun& r) {
                                       return r.method.name == "faceted" && text_parameter(r, "side") == side &&
                                              static_cast<double>(integer_parameter(r, "facets")) == m;
                                     }));
    for (double n : {samples.front(), samples.back()})
      series.push_back(time_series(objects, "sampling N=" + fixed(n, 0), colour++, false, [n](const StudyRun& r) {
        return r.method.name == "sampling" && static_cast<double>(integer_parameter(r, "samples")) == n;
      }));
    plots.emplace_back("time-vs-faces.svg", svg_plot(axes, series));
  }
  return plots;
}

void write_study_report(const std::string& directory, const std::vector<StudyObject>& objects,
                        const StudyOptions& options, double seconds) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) throw OutputError(directory + ": cannot create the report directory (" + ec.message() + ")");
  const fs::path dir(directory);
  const auto plots = study_plots(objects);
  std::string figures;
  for (const auto& [name, svg] : plots) {
    write_file(dir / name, svg);
    figures += svg;
  }
  write_file(dir / "runs.csv", study_runs_csv(objects));
  std::string m_list, n_list;
  for (std::size_t m : options.facets) m_list += (m_list.empty() ? "" : ", ") + std::to_string(m);
  for (std::uint64_t n : options.samples) n_list += (n_list.empty() ? "" : ", ") + std::to_string(n);
  const std::string body =
      "<p class=\"note\">mu = " + html_escape(to_string(options.mu)) + ". Faceted graphs for m = " + m_list +
      ", inner and outer; sampling graphs (the paper's region, the bounding cube scaled 4×) for N = " + n_list +
      " samples × " + std::to_string(options.seeds) + " seeds. Every graph is compared with its object's reference "
      "(papers/comparison.md): missing and spurious are counted against it, recall is found / reference. The reference is "
      "the exact graph (every combo and candidate link decided exactly), so these are true recalls and errors. "
      "Whole study: " +
      fixed(seconds, 1) + " s wall. Every run: <a href=\"runs.csv\">runs.csv</a>.</p>\n" +
      to_html(objects_table(objects)) + "<h2>Plots</h2>\n<div class=\"figures\">\n" + figures + "</div>\n" +
      "<h2>Sampling (summary over seeds)</h2>\n" + to_html(sampling_table(objects)) +
      "<h2>Faceted</h2>\n" + to_html(faceted_table(objects));
  write_file(dir / "index.html", html_page("Switching graphs: exact, faceted and sampling compared", body));
}

}  // namespace regrasp
