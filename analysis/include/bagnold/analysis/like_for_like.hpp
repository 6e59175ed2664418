#pragma once
// The like-for-like ruler: the DE chute against the event-driven chute of the
// same geometry and angle (no phi matching), and the ED chute's bulk against
// homogeneous-shear ED at its own phi. Conditioning: at a fixed angle a mu
// offset is amplified by -2 / (I mu'(I)) in ln B_yy.
#include <string>
#include <vector>
#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

// Like for like: the DE chute against the event-driven chute (the
// k_n -> infinity limit) of the same geometry and angle: same base, depth
// and weight, no phi matching. One ED reference per (geometry, theta): the
// believed ED chute from its own start with the shortest TC duration (the
// closest to plain hard spheres: the TC model itself lowers B, docs/ed.md),
// else one from a DE state; of two starts of the same chute, the one whose
// B_xy/B_yy is nearer tan theta in its errors; without a believed one, a
// steady one, marked ed_believed = false. DE/ED of B_yy, B_xy, gammadot;
// DE - ED of the bulk phi.
struct LikeRow {
  const ChuteRun* de = nullptr;
  const ChuteRun* ed = nullptr;
  bool ed_believed = false;
  Estimate byy, bxy, gammadot, dphi;
  // Conditioning (SPEC: d ln B_yy / d mu = -2 / (I mu'(I))): the DE chute's
  // I, ED's mu'(I) there, and the mu offset the B_yy ratio equals.
  double I = 0, dmu_dI = 0;
  Estimate mu_offset;
};
std::vector<LikeRow> like_for_like(const Study& s);
// The rows point into the study: a temporary study would leave them dangling.
std::vector<LikeRow> like_for_like(const Study&& s) = delete;

// Local rheology on hard spheres alone: an ED chute's bulk against the
// homogeneous-shear ED states at the chute's own bulk phi (interpolated as
// every DE/ED comparison: ed_at). Chute over shear of B_yy, B_xy and
// T/gammadot^2 (the chute's T from its bulk slabs' kinetic stress, without
// an error of its own), and mu = B_xy/B_yy of both.
struct LocalRheologyRow {
  const ChuteRun* chute = nullptr;
  Estimate byy, bxy, t_over_gd2;
  double t_chute = 0;  // bulk T / gammadot^2 of the chute
  Estimate t_shear;    // ED's T/gammadot^2 at the chute's phi
  double mu_chute = 0, mu_shear = 0;  // B_xy/B_yy of the chute and of ED at its phi
};
std::vector<LocalRheologyRow> local_rheology(const Study& s);

// The claim read on this ruler (in verdicts()).
Claim claim_like_for_like(const Study& s);

}  // namespace bagnold::analysis
