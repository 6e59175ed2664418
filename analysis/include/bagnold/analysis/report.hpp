#pragma once
// `bagnold report DIR`: every table and figure rebuilt from the result files
// in DIR alone (so it works on results merged from a cluster):
//   DIR/summary.csv   one row per run
//   DIR/summary.h5    the same tables plus theory rows and route agreement
//   DIR/fig_*.png     figures, drawn from summary.h5 by the caller's drawer
//                     (bagnold runs analysis/plots/figures.py; this library
//                     reads files and makes tables, it starts no process)
//   DIR/report.md     tables, agreement, the published verdicts, provenance
// Every file is written atomically (temporary, then rename).
#include <functional>
#include <string>
#include <vector>

#include "bagnold/analysis/study.hpp"

namespace bagnold::analysis {

// Draws the figures of summary_h5 into dir, appending each file written to
// `figures`; returns "" or why they could not be drawn.
using FigureDrawer =
    std::function<std::string(const std::string& summary_h5, const std::string& dir, std::vector<std::string>& figures)>;

struct ReportOptions {
  std::string dir;
  bool figures = true;
  FigureDrawer draw_figures;
  std::vector<std::string> with;  // further folders whose result files join dir's (load_study)
};

struct ReportFiles {
  std::string summary_csv, summary_h5, report_md;
  std::vector<std::string> figures;
  std::string figure_warning;  // non-empty when figures could not be drawn
};

ReportFiles write_report(const ReportOptions& options);
// The same from a study already loaded from options.dir and options.with.
ReportFiles write_report(const ReportOptions& options, const Study& study);

// Writes content to path via a temporary file in the same folder and rename();
// throws schema::WriteError naming the file and the cause (schema/atomic_file.hpp).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace bagnold::analysis
