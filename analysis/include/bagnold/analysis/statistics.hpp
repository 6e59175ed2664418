#pragma once
// Error propagation for ratios and products of estimates (the estimates
// themselves come from the routes through schema::block_estimate).
#include <vector>

#include "bagnold/schema/estimate.hpp"

namespace bagnold::analysis {

using schema::Estimate;

// a/b and a*b with independent errors (first order).
Estimate ratio(const Estimate& a, const Estimate& b);
Estimate product(const Estimate& a, const Estimate& b);

// An error that holds (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989):
// e's error raised to the blocking plateau of its block means, or, where the
// blocks reach no plateau, to the largest blocking level of >= 4 blocks;
// true when that raised it. Never lowered.
bool hold_error(Estimate& e, const std::vector<double>& block_means);

}  // namespace bagnold::analysis
