#pragma once
// `bagnold report DIR`: every table and figure rebuilt from the result files
// in DIR alone (so it works on results merged from a cluster):
//   DIR/summary.csv   one row per run
//   DIR/summary.h5    the same tables plus theory rows and route agreement
//   DIR/fig_*.png     figures, drawn by analysis/plots/figures.py from summary.h5
//   DIR/report.md     tables, agreement, the published verdicts, provenance
// Every file is written atomically (temporary, then rename).
#include <string>

#include "bagnold/analysis/study.hpp"

namespace bagnold::analysis {

struct ReportOptions {
  std::string dir;
  std::string python = "/usr/bin/python3";
  std::string plots_script;  // default: BAGNOLD_PLOTS_DIR env, else the source tree's analysis/plots/figures.py
  bool figures = true;
};

struct ReportFiles {
  std::string summary_csv, summary_h5, report_md;
  std::vector<std::string> figures;
  std::string figure_warning;  // non-empty when figures could not be drawn
};

ReportFiles write_report(const ReportOptions& options);

// Writes content to path via a temporary file in the same folder and rename().
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace bagnold::analysis
