#pragma once
// The published study's claims: each ruler's own (in its header) and those
// read on no single ruler (ED's g_c, normal stresses, order, the force
// ratio and the chutes' force balance), listed in the report's order.
#include <string>
#include <vector>
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// One function per claim of the study; the report lists them in this order.
std::vector<Claim> verdicts(const Study& s);

Claim claim_force_ratio(const Study& s);
Claim claim_tan_theta(const Study& s);

}  // namespace bagnold::analysis
