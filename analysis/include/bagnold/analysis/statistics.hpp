#pragma once
// Error propagation for ratios and products of estimates (the estimates
// themselves come from the routes through schema::block_estimate).
#include "bagnold/schema/estimate.hpp"

namespace bagnold::analysis {

using schema::Estimate;

// a/b and a*b with independent errors (first order).
Estimate ratio(const Estimate& a, const Estimate& b);
Estimate product(const Estimate& a, const Estimate& b);

}  // namespace bagnold::analysis
