#pragma once
// How a run ended, one spelling for every route, its result file and the
// report (docs/formats.md). Sheared ED: complete, collapsed, no-steady-state;
// chute: steady, no-flow, accelerating, no-steady-state (too short to tell),
// transient (steady by the fix's own test but not by SPEC's: its force
// balance or its trends miss, analysis/steady.hpp);
// any run: failed (with a reason); running: a summary taken before the end
// (never a result file's).
#include <optional>
#include <string_view>

namespace bagnold::schema {

enum class Status { complete, steady, no_flow, accelerating, no_steady_state, collapsed, failed, running, transient };

const char* to_string(Status s);
// The status a result file spells `text`; nullopt for anything else.
std::optional<Status> parse_status(std::string_view text);
// The comma-separated list of every spelling (for messages).
const char* status_spellings();
// A run whose numbers the comparison may use: complete (ED) or steady (chute).
bool usable(Status s);

}  // namespace bagnold::schema
