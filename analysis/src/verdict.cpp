// Verdicts: the family-wise band and how a claim is spelled.
#include "bagnold/analysis/verdict.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ruler_support.hpp"

namespace bagnold::analysis {

using namespace detail;

double familywise_z(int k, double alpha) {
  if (k < 1) throw std::invalid_argument("familywise_z: number of runs " + std::to_string(k) + " must be >= 1");
  if (!(alpha > 0 && alpha < 1))
    throw std::invalid_argument("familywise_z: level " + fmt_g(alpha) + " must lie in (0, 1)");
  // Two-sided tail P(|N(0,1)| > z) = erfc(z / sqrt 2) = alpha / k; erfc
  // falls monotonically, so bisection on [0, 40] converges to round-off.
  const double target = alpha / k;
  double lo = 0.0, hi = 40.0;
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string deciding_clause(const Claim& c) {
  std::string clause = c.evidence.substr(0, c.evidence.find("; "));
  if (clause.size() > 160) clause = clause.substr(0, 157) + "...";
  return clause;
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::held: return "held";
    case Verdict::not_held: return "not held";
    case Verdict::not_measured: return "not measured";
  }
  return "?";
}

}  // namespace bagnold::analysis
