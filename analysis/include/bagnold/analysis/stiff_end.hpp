#pragma once
// The stiff end: per LAMMPS chute, coordination against the binary-collision
// estimate Z ~ nu_c t_c, the crossover stiffness, and DE/ED at matched phi
// with the phi offset it equals.
#include <string>
#include <vector>
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// The stiff end, per believed LAMMPS chute: the binary-collision estimate
// Z ~ nu_c t_c (shared/SPEC.md) with nu_c as the chute measures it and as ED
// gives it at the chute's bulk phi (ED's rate per 1/gammadot times the
// chute's gammadot), the stiffness where t_c nu_c = 1, and DE/ED at matched
// phi, from the bulk mean and slab by slab.
struct StiffnessRow {
  const ChuteRun* run = nullptr;
  double t_c = 0;                      // contact duration at the run's k_n (tau)
  Estimate nu_chute, nu_ed;            // collisions per particle per tau
  Estimate Z_binary_chute, Z_binary_ed;  // nu_c t_c
  double kn_crossover_ed = 0;          // t_c nu_ed = 1 (mg/d); NaN without ED at this phi
  double kn_crossover_chute = 0;       // t_c nu_chute = 1 (mg/d); NaN without the chute's own rate
  // DE/ED with the error of the chute's phi carried through the ED curve's
  // slope (B rises ~2.4x per 0.01 of phi), at the bulk mean phi, and slab by
  // slab: sum over bulk slabs of P_slab over the sum of B_ED(phi_slab)
  // gammadot_slab^2, the bulk estimator <P>/<gammadot^2> with ED's B at each
  // slab's own phi (a mean of per-slab ratios would be biased by the noise of
  // each slab's gammadot in 1/gammadot^2).
  Bagnold de_over_ed, de_over_ed_slabs;
  double phi_spread = 0;  // max - min of phi over the bulk slabs
  int slabs_bulk = 0, slabs_used = 0;  // bulk slabs, and those inside the ED sweep (slab by slab needs half)
  bool believed = true;                // run->believed(): steady, with B_xy/B_yy = tan(theta)
  // Conditioning of the matched-phi ruler: ED's d ln B_yy / d phi at the
  // chute's bulk phi, and the phi offset ln(DE/ED B_yy slabs) / slope the
  // ratio equals (a phi error of that size would give it).
  double dlnB_dphi = 0;
  Estimate phi_offset;
};
// One row per believed LAMMPS chute, the input of every verdict. With
// `with_unbelieved`, also the LAMMPS chutes that are not steady (creeping,
// accelerating) but measured a finite Z, flagged `believed = false`: a figure
// of Z vs k_n shows them as what they are rather than leave a gap.
std::vector<StiffnessRow> stiffness_rows(const Study& s, bool with_unbelieved = false);

// Per angle and source of nu_c (ED's rate, the chute's own): the stiffness
// from which on Z is within 25 % of nu_c t_c for this and every stiffer run
// of the angle; `from` NaN when the stiffest run measured misses, `measured`
// false when no run of the angle has that rate.
struct BinaryHold {
  double theta = 0;
  const char* source = "";  // "ED", "chute"
  bool measured = false;
  double from = 0;
};
std::vector<BinaryHold> binary_holds(const std::vector<StiffnessRow>& rows);

// The claims read at the stiff end (in verdicts()).
Claim claim_z_above_21(const Study& s);
Claim claim_z_at_21(const Study& s);
Claim claim_crossover(const std::vector<StiffnessRow>& rows);
Claim claim_b_vs_kn(const Study& s);

}  // namespace bagnold::analysis
