#pragma once
// A verdict on one claim of the published study: held, not held or not
// measured, with its evidence; and the family-wise band the claims test with.
#include <string>

namespace bagnold::analysis {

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
// A claim "x = 1 within the errors" tested on k runs at once is held when
// every |x_i - 1| <= z sigma_i with z the two-sided normal quantile at the
// family-wise level alpha (Bonferroni, alpha/k per run): with a fixed 2 sigma
// per run, six correct runs would fail together by chance 24 % of the time.
// z(1) = 1.96, z(5) = 2.58. Throws std::invalid_argument for k < 1 or
// alpha outside (0, 1).
double familywise_z(int k, double alpha = 0.05);
const char* to_string(Verdict v);

}  // namespace bagnold::analysis
