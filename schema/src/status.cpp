#include "bagnold/schema/status.hpp"

#include <array>
#include <utility>

namespace bagnold::schema {

namespace {
constexpr std::array<std::pair<Status, const char*>, 9> kSpellings{{{Status::complete, "complete"},
                                                                    {Status::steady, "steady"},
                                                                    {Status::no_flow, "no-flow"},
                                                                    {Status::accelerating, "accelerating"},
                                                                    {Status::no_steady_state, "no-steady-state"},
                                                                    {Status::collapsed, "collapsed"},
                                                                    {Status::failed, "failed"},
                                                                    {Status::running, "running"},
                                                                    {Status::transient, "transient"}}};
}  // namespace

const char* to_string(Status s) {
  for (const auto& [status, text] : kSpellings)
    if (status == s) return text;
  return "failed";
}

std::optional<Status> parse_status(std::string_view text) {
  for (const auto& [status, spelling] : kSpellings)
    if (text == spelling) return status;
  return std::nullopt;
}

const char* status_spellings() {
  return "complete, steady, no-flow, accelerating, no-steady-state, transient, collapsed, failed";
}

bool usable(Status s) { return s == Status::complete || s == Status::steady; }

}  // namespace bagnold::schema
