#pragma once
// A study: every result file of one campaign folder, and the cross-route
// comparison the project exists for (shared/SPEC.md): theory vs ED at the ED
// volume fractions, DE vs ED at the DE volume fractions, LIGGGHTS vs LAMMPS at
// equal (theta, k_n), and the published verdicts held / not held / not measured.
#include <string>
#include <vector>

#include "bagnold/analysis/statistics.hpp"
#include "bagnold/schema/summary.hpp"

namespace bagnold::analysis {

struct Bagnold {
  Estimate xx, yy, zz, xy;
};

// One sheared ED state of a study: its result file's summary
// (schema::EdSummary), or the seeds of one state combined (seeds.hpp), with
// error bars that include the run-to-run scatter.
struct EdRun : schema::EdSummary {
  std::string file;             // the result file; for several seeds, their files joined by ';'
  int seeds = 1;                // runs combined
  double scatter_factor = 1.0;  // the block errors' factor (seeds.hpp; 1 in a file as read)
  Bagnold B() const { return {Bxx, Byy, Bzz, Bxy}; }
  bool tc_model() const { return tc > 0; }  // TC-model duration (0: plain hard spheres)
};
// ED's mu: the block-by-block B_xy/B_yy where its file has it, else the
// ratio of B_xy and B_yy with their errors taken apart (an upper bound).
Estimate ed_mu(const EdRun& e);

// One bulk slab of a chute's time-averaged profile: its stresses
// (compression-positive normal stresses, shear stress of the sign of B_xy)
// and shear rate, so that B_slab = P / gammadot^2.
struct Slab {
  double y = 0, phi = 0, gammadot = 0, ux = 0;
  double T = 0;  // granular temperature per component, tr(P_kin) / (3 n), n = 6 phi / pi
  double Pxx = 0, Pyy = 0, Pzz = 0, Pxy = 0;
};

// One chute of a study: its result file's summary (schema::ChuteSummary;
// `preset` is its geometry: quick, narrow or paper) and the slabs of its
// profile inside the bulk.
struct ChuteRun : schema::ChuteSummary {
  std::string file;
  std::vector<Slab> bulk_slabs;
  std::vector<Slab> profile;  // every slab, base to surface
  // An event-driven chute (engine "ed") started from a DE chute's final
  // state (--restart-in) rather than from its own packing.
  bool from_state = false;
  // A DE chute started from another chute's final state (--state-in), and
  // that state file's fingerprint: runs with the same one began from one state.
  std::string state_fingerprint;
  Bagnold B() const { return {Bxx, Byy, Bzz, Bxy}; }
  // Built and equilibrated at a softer kn_start than its kn (== kn: started directly).
  bool continued() const { return kn_start > 0 && kn_start < kn; }
  // SPEC: no B_ij is believed before B_xy/B_yy = tan(theta) holds. believed()
  // is false when the status is not steady; load_study has made a chute that
  // fails SPEC's steady test (analysis/steady.hpp: force balance within
  // max(3 sigma, 1 %), no trend beyond 2 %) transient; rejection says why.
  bool believed() const;
  std::string rejection() const;
};

// One DE homogeneous-shear run of a study (bagnold shear --engine lammps):
// its result file's summary.
struct ShearRun : schema::ShearSummary {
  std::string file;
  Bagnold B() const { return {Bxx, Byy, Bzz, Bxy}; }
};

struct Study {
  std::string dir;
  std::vector<EdRun> ed;        // one per state, seeds combined (seeds.hpp)
  std::vector<EdRun> ed_runs;   // every ED file as read, with its own block errors
  std::vector<ChuteRun> chute;
  // DE chutes started from another chute's state (--state-in, either engine):
  // the engine cross-check's runs, kept out of every other comparison (the
  // LAMMPS one measures the same flow as the chute it starts from).
  std::vector<ChuteRun> from_state;
  std::vector<ShearRun> shear;  // DE homogeneous shear (the ED shear runs are `ed`)
  std::vector<std::string> skipped;  // files that are not run results, with why
};

// Reads every *.h5 in dir except summary.h5. A file that is not a bagnold
// result, or of another format version, is an error naming it (ResultFileError).
Study load_study(const std::string& dir);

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
// The ED states every interpolation in ED uses: usable, sheared, N = 500
// (the study's size) where there is one, sorted by phi.
std::vector<const EdRun*> ed_curve(const Study& s);
// ED value of a per-run quantity at phi: linear in (phi, ln value) between the
// two bracketing usable ED runs (N = 500 where present); NaN outside them.
Estimate ed_at(const Study& s, double phi, Estimate (*get)(const EdRun&));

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
};
std::vector<LocalRheologyRow> local_rheology(const Study& s);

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

enum class Verdict { held, not_held, not_measured };
struct Claim {
  std::string statement;
  Verdict verdict;
  std::string evidence;
};
// The one clause that decides a claim, for the console and the report's
// first table: the first clause of its evidence (up to "; "), at most 160
// characters; the whole evidence stays in the report's evidence table.
std::string deciding_clause(const Claim& c);
std::vector<Claim> verdicts(const Study& s);
// A claim "x = 1 within the errors" tested on k runs at once is held when
// every |x_i - 1| <= z sigma_i with z the two-sided normal quantile at the
// family-wise level alpha (Bonferroni, alpha/k per run): with a fixed 2 sigma
// per run, six correct runs would fail together by chance 24 % of the time.
// z(1) = 1.96, z(5) = 2.58. Throws std::invalid_argument for k < 1 or
// alpha outside (0, 1).
double familywise_z(int k, double alpha = 0.05);
const char* to_string(Verdict v);

}  // namespace bagnold::analysis
