#pragma once
// The engine cross-check: a LIGGGHTS and a LAMMPS chute from one state.
#include <string>
#include <vector>
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// The engine cross-check from one state: a LIGGGHTS and a LAMMPS chute that
// started from the same state file (same fingerprint, geometry, theta, k_n)
// and measured the same interval after it. LIGGGHTS - LAMMPS of B_yy, B_xy,
// Z and the bulk phi, with the combined error sqrt(e_1^2 + e_2^2) of the two
// runs' block errors, and the largest |difference| / combined error.
struct EngineRow {
  const ChuteRun* liggghts = nullptr;
  const ChuteRun* lammps = nullptr;
  Estimate byy, bxy, z, phi;
  double worst_sigma = 0;
  std::string worst;  // the quantity of worst_sigma
};
std::vector<EngineRow> engine_rows(const Study& s);
// How many combined errors a difference of the cross-check may reach: the
// 95 % family-wise band over the 4 quantities of each pair (familywise_z).
double engine_band(const std::vector<EngineRow>& rows);

// Runs from a state that found no partner of the other engine (same state,
// chute and interval).
std::vector<const ChuteRun*> unpaired_from_state(const Study& s, const std::vector<EngineRow>& rows);

// For scale, one engine against itself: the LAMMPS twin of a pair against the
// chute (same geometry, angle and k_n, started directly) whose final state
// both started from, the interval before theirs; each difference in combined
// errors (NaN where an error is zero).
struct SelfTwin {
  const ChuteRun* twin = nullptr;
  const ChuteRun* source = nullptr;
  double byy = 0, bxy = 0, z = 0, phi = 0;
};
std::vector<SelfTwin> self_twins(const Study& s, const std::vector<EngineRow>& rows);

// The claim read on this ruler (in verdicts()).
Claim claim_engines_agree(const Study& s);

}  // namespace bagnold::analysis
