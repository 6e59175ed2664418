#pragma once
// Two starts (shared/SPEC.md, "Steady chutes"): a chute flow reached from
// two starts, from below and from above, is the test that its steady state
// is unique. The chutes of one engine, angle, stiffness, geometry and
// restitution that were run until steady (bagnold chute --until-steady: each
// window records how its run started) from different starts are one group;
// two of its steady runs meet when their B_yy, phi and mu agree within the
// family-wise band of their combined errors. A group that does not meet has
// two branches (or a run that has not settled), and the report shows both.
#include <string>
#include <vector>

#include "bagnold/analysis/study.hpp"
#include "bagnold/analysis/verdict.hpp"

namespace bagnold::analysis {

struct StartsGroup {
  std::string engine, preset;
  double theta = 0, kn = 0;
  std::vector<const ChuteRun*> runs;  // one per start, slowest first (by bulk u_x)
  // The first and last steady runs compared (NaN without two steady runs):
  // last - first of B_yy (relative), phi and mu, each with its error.
  Estimate byy, phi, mu;
  bool compared = false, meet = false;
  double z = 0;  // the band, in combined errors
};
std::vector<StartsGroup> start_groups(const Study& s);

// Held when every group with two steady starts meets; not held when one
// does not; not measured without such a group.
Claim claim_two_starts(const Study& s);

}  // namespace bagnold::analysis
