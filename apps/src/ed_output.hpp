#pragma once
// What bagnold ed writes and prints: the result file of every mode, and the
// unsheared box's summary against its closed forms (docs/ed.md "Unsheared box").
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "bagnold/analysis/result_file.hpp"
#include "bagnold/ed/cooling.hpp"
#include "bagnold/ed/run.hpp"

namespace bagnold::apps {

// Writes a JSON summary as the HDF5 summary, key for key (result_file.hpp),
// so the two can never disagree; null estimates are left out.
void write_json_summary(analysis::ResultWriter& w, const nlohmann::json& summary);

// One ED result file: the run's parameters, its summary (written by
// `write_summary`), the time series and the g(r) tables. `kind` names the mode
// ("ed" sheared, "ed-equilibrium"); t_c is a parameter only where the mode has one.
void write_run_file(const std::string& path, const char* kind, const ed::RunSummary& s, bool with_tc,
                    const std::function<void(analysis::ResultWriter&)>& write_summary);

// Elastic equilibrium (unsheared, e_n = 1, e_t = +-1) against Carnahan & Starling and Enskog.
nlohmann::json equilibrium_json(const ed::RunSummary& s);
void print_equilibrium(const ed::RunSummary& s);
void write_equilibrium(const std::string& path, const ed::RunSummary& s);

// Homogeneous cooling (unsheared, dissipative) against Haff's law with Enskog's rate.
nlohmann::json cooling_json(const ed::CoolingSummary& s);
void print_cooling(const ed::CoolingSummary& s);
void write_cooling(const std::string& path, const ed::CoolingSummary& s);

}  // namespace bagnold::apps
