#pragma once
// The report's cell spelling and its tables (not installed): report.cpp lays
// the markdown out, report_tables.cpp writes summary.csv and summary.h5.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bagnold/analysis/rheology.hpp"
#include "bagnold/analysis/rulers.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::analysis::detail {

// A table cell: empty where nothing was measured.
inline std::string num(double v, int digits = 5) { return std::isfinite(v) ? schema::format_number(v, digits) : ""; }

inline std::string pm(const Estimate& e, int digits = 4) {
  if (!std::isfinite(e.mean)) return "—";
  if (!std::isfinite(e.error)) return num(e.mean, digits);
  return num(e.mean, digits) + " ± " + num(e.error, 2);
}

// A ratio as its deviation from 1 in percent: 1.14 +- 0.06 -> "+14 ± 6 %".
inline std::string percent(const Estimate& e) {
  if (!std::isfinite(e.mean)) return "—";
  char buf[64];
  if (!std::isfinite(e.error)) std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * (e.mean - 1.0));
  else std::snprintf(buf, sizeof buf, "%+.1f ± %.1f %%", 100.0 * (e.mean - 1.0), 100.0 * e.error);
  return buf;
}

// summary.csv: one row per run, every route's columns.
std::string csv_summary(const Study& s);
// summary.h5: the figures' tables and the verdicts.
void write_summary_tables(const std::string& path, const std::string& source_dir, const Study& s,
                          const std::vector<TheoryRow>& th, const std::vector<RheologyPoint>& points,
                          const std::vector<Claim>& claims);

}  // namespace bagnold::analysis::detail
