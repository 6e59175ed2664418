#pragma once
// A typed run summary to and from a result file, walked from its field table
// (bagnold/schema/summary.hpp): the status and its reason are the file's root
// attributes, every other field a /summary attribute (an Estimate two:
// <name>, <name>_err; a flag an integer 0/1; not measured NaN; empty text
// left out). Reading takes what the file has: a key a file of an older
// version lacks is NaN (a number), 0 (an integer), false or empty.
#include <cmath>
#include <limits>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/schema/summary.hpp"

namespace bagnold::analysis {

template <class S>
void write_summary(ResultWriter& w, const S& s, const std::vector<schema::Field<S>>& fields) {
  for (const auto& f : fields) {
    if (f.place != schema::Place::everywhere) continue;
    schema::visit_field(f, s, [&](const auto& v) {
      using V = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<V, schema::Estimate>) {
        w.summary(f.name, v.mean);
        w.summary(std::string(f.name) + "_err", v.error);
      } else if constexpr (std::is_same_v<V, bool>) {
        w.summary(f.name, static_cast<std::int64_t>(v));
      } else if constexpr (std::is_same_v<V, std::string>) {
        if (!v.empty()) w.summary(f.name, v);
      } else if constexpr (std::is_same_v<V, double> || std::is_same_v<V, std::int64_t>) {
        w.summary(f.name, v);
      }
    });
  }
  w.set_status(s.status, s.reason);
}

template <class S>
S read_summary(const ResultFile& r, const std::vector<schema::Field<S>>& fields) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  S s;
  auto number = [&](const std::string& key) { return r.summary_number_if(key).value_or(kNaN); };
  for (const auto& f : fields) {
    if (f.place != schema::Place::everywhere) continue;
    schema::visit_field(f, s, [&](auto& v) {
      using V = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<V, schema::Estimate>) {
        v = {number(f.name), number(std::string(f.name) + "_err")};
      } else if constexpr (std::is_same_v<V, double>) {
        v = number(f.name);
      } else if constexpr (std::is_same_v<V, std::int64_t>) {
        const double x = number(f.name);
        v = std::isfinite(x) ? static_cast<std::int64_t>(x) : 0;
      } else if constexpr (std::is_same_v<V, bool>) {
        const double x = number(f.name);
        v = std::isfinite(x) && x != 0.0;
      } else if constexpr (std::is_same_v<V, std::string>) {
        const auto it = r.summary().find(f.name);
        if (it != r.summary().end())
          if (const auto* text = std::get_if<std::string>(&it->second)) v = *text;
      }
    });
  }
  s.status = r.status();
  s.reason = r.status_reason();
  return s;
}

}  // namespace bagnold::analysis
