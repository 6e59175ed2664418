#pragma once
// Error propagation for ratios and products of estimates (the estimates
// themselves come from the routes through schema::block_estimate).
#include <utility>
#include <vector>

#include "bagnold/schema/estimate.hpp"

namespace bagnold::analysis {

using schema::Estimate;

// a/b and a*b with independent errors (first order).
Estimate ratio(const Estimate& a, const Estimate& b);
Estimate product(const Estimate& a, const Estimate& b);

// Inverse-variance weighted mean of the values that carry an error (a value
// without one, or without a finite mean, has no weight to give and is left
// out of the count too); its error scaled by sqrt(chi^2/dof) over those
// values where that exceeds 1: their scatter beyond their errors. Correlated
// values scatter less, not more: a floor for them is the caller's. NaN where
// no value has an error.
Estimate weighted_mean(const std::vector<Estimate>& v);

// An error that holds (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989):
// e's error raised to the blocking plateau of its block means, or, where the
// blocks reach no plateau, to the largest blocking level of >= 4 blocks;
// true when that raised it. Never lowered.
bool hold_error(Estimate& e, const std::vector<double>& block_means);

// A straight line y = intercept + slope x through points with errors in y,
// weighted by 1/error^2, over the points with x <= max_x; the intercept and
// slope with their errors and chi^2 per degree of freedom. ok = at least 3
// points (a line through 2 has no test of its own).
struct LinearFit {
  bool ok = false;
  Estimate intercept, slope;
  double chi2_dof = 0;
  int points = 0;
};
LinearFit fit_line(const std::vector<std::pair<double, Estimate>>& points, double max_x);

}  // namespace bagnold::analysis
