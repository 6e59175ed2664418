#pragma once
// The report's figures: analysis/plots/figures.py run by the system python
// on summary.h5 (the analysis library itself starts no process).
#include <string>

#include "bagnold/analysis/report.hpp"
#include "locations.hpp"

namespace bagnold::apps {

// A drawer running `python script SUMMARY_H5 DIR` (its output in
// DIR/figures.log, whose "wrote PATH" lines name the figures).
analysis::FigureDrawer python_figures(std::string python = "/usr/bin/python3", std::string script = "");

}  // namespace bagnold::apps
