#pragma once
// A typed run summary as the command's `--format json` document, walked from
// its field table (bagnold/schema/summary.hpp): non-finite numbers are null,
// empty text is left out.
#include <nlohmann/json.hpp>

#include "bagnold/schema/summary.hpp"

namespace bagnold::apps {

template <class S>
nlohmann::json summary_json(const S& s, const std::vector<schema::Field<S>>& fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) {
    schema::visit_field(f, s, [&](const auto& v) {
      using V = std::decay_t<decltype(v)>;
      // nlohmann writes a non-finite double as null.
      if constexpr (std::is_same_v<V, schema::Estimate>) {
        j[f.name] = v.mean;
        j[std::string(f.name) + "_err"] = v.error;
      } else if constexpr (std::is_same_v<V, schema::Status>) {
        j[f.name] = schema::to_string(v);
      } else if constexpr (std::is_same_v<V, std::string>) {
        if (!v.empty()) j[f.name] = v;
      } else {
        j[f.name] = v;
      }
    });
  }
  return j;
}

}  // namespace bagnold::apps
