#pragma once
// A study: every result file of one campaign folder, and the cross-route
// comparison the project exists for (shared/SPEC.md): theory vs ED at the ED
// volume fractions, DE vs ED at the DE volume fractions, LIGGGHTS vs LAMMPS at
// equal (theta, k_n), and the published verdicts held / not held / not measured.
#include <string>
#include <vector>

#include "bagnold/analysis/statistics.hpp"

namespace bagnold::analysis {

struct Bagnold {
  Estimate xx, yy, zz, xy;
};

struct EdRun {
  std::string file, status, reason;
  double phi = 0, en = 0, et = 0, shear = 0;
  int n = 0;
  Bagnold B;
  // B_xx/B_yy with its block error (NaN in files written before the key existed).
  Estimate Bxx_over_Byy;
  double T = 0, gc_collision = 0;
  Estimate gc_rdf;
  double Q6 = 0, q6 = 0;
  double overlaps = 0;
};

struct ChuteRun {
  std::string file, status, reason, engine;  // engine: "lammps" or "liggghts"
  double theta = 0, kn = 0, phi = 0, gammadot = 0;
  double kn_start = 0;  // stiffness the run was built and equilibrated at (== kn: started directly)
  bool continued() const { return kn_start > 0 && kn_start < kn; }
  Bagnold B;
  Estimate Z, force_ratio, tan_theta_check;
  // SPEC: no B_ij is believed before B_xy/B_yy = tan(theta) holds. believed()
  // is false when the status is not steady, or when (B_xy/B_yy)/tan(theta)
  // misses 1 by more than 3 standard errors and 5 %; rejection says why.
  bool believed() const;
  std::string rejection() const;
};

struct Study {
  std::string dir;
  std::vector<EdRun> ed;
  std::vector<ChuteRun> chute;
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

enum class Verdict { held, not_held, not_measured };
struct Claim {
  std::string statement;
  Verdict verdict;
  std::string evidence;
};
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
