#pragma once
// How the fixes' JSON files spell a number (not installed).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

namespace bagnold::diagnostics::detail {

// A number as the file carries it: 10 significant digits (so the summaries
// `bagnold chute` and `bagnold shear` build from it are those of every earlier
// file), null when not finite.
inline nlohmann::ordered_json json_number(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return std::strtod(buf, nullptr);
}

}  // namespace bagnold::diagnostics::detail
