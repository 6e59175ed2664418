#pragma once
// Every DE/ED ruler of the analysis, for the report and the commands that
// print verdicts: one header per ruler, each computing its rows and claims.
#include "bagnold/analysis/claims.hpp"
#include "bagnold/analysis/engine_check.hpp"
#include "bagnold/analysis/equal_i.hpp"
#include "bagnold/analysis/like_for_like.hpp"
#include "bagnold/analysis/matched_phi.hpp"
#include "bagnold/analysis/shear_ruler.hpp"
#include "bagnold/analysis/starts.hpp"
#include "bagnold/analysis/stiff_end.hpp"
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {



}  // namespace bagnold::analysis
