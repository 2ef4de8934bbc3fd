// The study's report (regrasp study -o DIR): DIR/index.html with tables and inline SVG plots — recall of
// sampling against the number of samples (spread over seeds), error of the faceted graphs against m, time
// against face count per method — plus DIR/runs.csv (one row per graph) and each plot as DIR/*.svg.
#pragma once

#include "graph/report/study.h"

#include <string>
#include <vector>

namespace regrasp {

// One row per graph built, every count of the comparison with the reference.
std::string study_runs_csv(const std::vector<StudyObject>& objects);

// The plots, by file name ("sampling-recall-cells.svg", ...), in the order the page shows them.
std::vector<std::pair<std::string, std::string>> study_plots(const std::vector<StudyObject>& objects);

// Inputs: the study's results and options, its wall seconds. Writes the files above into `directory`
// (created if needed); throws InputError when it cannot.
void write_study_report(const std::string& directory, const std::vector<StudyObject>& objects,
                        const StudyOptions& options, double seconds);

}  // namespace regrasp
