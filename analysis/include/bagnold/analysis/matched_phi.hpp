#pragma once
// The matched-phi ruler: a route against ED interpolated to the same phi
// (theory/ED at the ED states, DE/ED at the chute's bulk phi and slab by
// slab), and the route-over-route agreements at matching conditions.
// Conditioning: ED's B rises ~2.4x per 0.01 of phi, so each ratio is also
// stated as the phi offset it equals (stiff_end.hpp).
#include <string>
#include <vector>
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// Theory rows for each ED run: with the ED collision-rate g_c and with Torquato's.
struct TheoryRow {
  double phi, gc;
  std::string gc_source;  // "ed-collision", "ed-rdf", "torquato"
  double T, Bxx, Byy, Bzz, Bxy;
};
std::vector<TheoryRow> theory_rows(const Study& s);

struct Agreement {
  std::string comparison;  // "theory/ED", "DE/ED", "LIGGGHTS/LAMMPS"
  std::string at;          // e.g. "phi=0.550" or "theta=24 kn=2e5"
  std::string quantity;    // "Bxx", "Byy", "Bzz", "Bxy"
  Estimate ratio;          // numerator / denominator
};
std::vector<Agreement> agreements(const Study& s);

// DE / ED of one Bagnold component at the chute's bulk phi, the ED error
// including the chute's phi error carried through the ED curve's slope; and
// slab by slab over the bulk slabs inside the ED sweep (sum of P_slab over
// the sum of B_ED(phi_slab) gammadot_slab^2; NaN unless at least half the
// bulk slabs lie inside; `used` counts them), with the bulk ratio's
// relative error.
Estimate de_over_ed(const Study& s, const ChuteRun& c, Estimate Bagnold::*component);
Estimate de_over_ed_slabs(const Study& s, const ChuteRun& c, double Slab::*stress, Estimate Bagnold::*component,
                          const Estimate& bulk, int* used = nullptr);

// The claims read on this ruler (in verdicts()).
struct StiffnessRow;
Claim claim_de_ed_theory(const Study& s, const std::vector<StiffnessRow>& rows);
Claim claim_theory_vs_ed(const Study& s);

}  // namespace bagnold::analysis
