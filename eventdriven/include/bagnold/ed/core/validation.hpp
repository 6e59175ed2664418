#pragma once
// What validate_state() found: the invariants an engine breaks, each named
// (at most 20), and the overlapping pairs. Every engine fills one.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "bagnold/ed/core/vec3.hpp"

namespace bagnold::ed {

struct ValidationReport {
  std::vector<std::string> problems;
  std::size_t overlaps = 0;
  double max_overlap = 0.0;  // max (d - r_ij) over overlapping pairs
  bool ok() const { return problems.empty(); }
  std::string describe() const;

  void problem(const std::string& s) {
    if (problems.size() < 20) problems.push_back(s);
  }
  // A pair at distance r (d = 1): an overlap if r < 1 - tol.
  void pair_distance(double r, double tol) {
    if (r < 1.0 - tol) {
      ++overlaps;
      max_overlap = std::max(max_overlap, 1.0 - r);
    }
  }
  // The overlaps counted by pair_distance() as one problem, if any.
  void close_overlaps();
  // The invariant that makes one pending event per sphere correct: a pair
  // (i, j) in straight relative motion (separation dr, relative velocity dv
  // at `now`) does not meet before `earliest`, the earlier of their events.
  void pair_meets_no_earlier(std::size_t i, std::size_t j, const Vec3& dr, const Vec3& dv, double now,
                             double earliest);
};

}  // namespace bagnold::ed
