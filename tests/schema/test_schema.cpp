// The schema: the one block-error model, the status spellings, and the
// field tables every writer and reader walks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "bagnold/schema/estimate.hpp"
#include "bagnold/schema/status.hpp"
#include "bagnold/schema/summary.hpp"

namespace schema = bagnold::schema;

TEST(BlockEstimate, EmptyAndSingleBlock) {
  EXPECT_TRUE(std::isnan(schema::block_estimate({}).mean));
  EXPECT_TRUE(std::isnan(schema::block_estimate({}).error));
  EXPECT_DOUBLE_EQ(schema::block_estimate({2.5}).mean, 2.5);
  EXPECT_TRUE(std::isnan(schema::block_estimate({2.5}).error));
}

// Fewer than 6 blocks, or anticorrelated ones: the plain standard error of
// the mean, sample standard deviation / sqrt(n), computed here by hand.
TEST(BlockEstimate, PlainStandardErrorWithoutPositiveCorrelation) {
  const auto few = schema::block_estimate({1.0, 2.0, 4.0});
  EXPECT_DOUBLE_EQ(few.mean, 7.0 / 3.0);
  const double sd = std::sqrt(((1 - 7.0 / 3) * (1 - 7.0 / 3) + (2 - 7.0 / 3) * (2 - 7.0 / 3) + (4 - 7.0 / 3) * (4 - 7.0 / 3)) / 2);
  EXPECT_NEAR(few.error, sd / std::sqrt(3.0), 1e-15);
  // Alternating values: lag-1 correlation -1 (bias-corrected still < 0): no inflation.
  const auto alternating = schema::block_estimate({1, -1, 1, -1, 1, -1, 1, -1});
  EXPECT_NEAR(alternating.error, std::sqrt(8.0 / 7.0) / std::sqrt(8.0), 1e-15);
  EXPECT_DOUBLE_EQ(schema::ar1_error_factor({1, -1, 1, -1, 1, -1, 1, -1}), 1.0);
}

// A slow drift across the blocks: rho near 1 is capped at 0.8, a factor 3.
TEST(BlockEstimate, InflationIsCappedAtThree) {
  std::vector<double> ramp;
  for (int k = 0; k < 20; ++k) ramp.push_back(k - 9.5);
  EXPECT_NEAR(schema::ar1_error_factor(ramp), 3.0, 1e-12);
}

// Correlated block means (AR(1), rho = 0.6): the naive standard error of the
// mean is too small by sqrt((1 + rho)/(1 - rho)) = 2 (Flyvbjerg & Petersen
// 1989), so a 2-sigma interval covers the true mean far less than 95 % of the
// time. With the AR(1) correction the coverage over 4000 series of 40 values
// must be near the nominal 95 %: accept >= 90 % (the binomial error of the
// coverage is 0.3 %; the residual bias of rho estimated from 40 values is what
// the margin is for). Uncorrected, the same series cover ~70 %.
TEST(BlockEstimate, CorrelatedValuesGetAnHonestErrorBar) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0.0, 1.0);
  const double rho = 0.6;
  int covered = 0, covered_naive = 0;
  const int series = 4000;
  for (int s = 0; s < series; ++s) {
    std::vector<double> v(40);
    double x = g(rng) / std::sqrt(1 - rho * rho);
    for (auto& y : v) {
      x = rho * x + g(rng);
      y = x;
    }
    const auto e = schema::block_estimate(v);
    double m = 0, var = 0;
    for (double y : v) m += y;
    m /= 40;
    for (double y : v) var += (y - m) * (y - m);
    const double naive = std::sqrt(var / 39 / 40);
    covered += std::fabs(e.mean) < 2 * e.error;
    covered_naive += std::fabs(m) < 2 * naive;
  }
  EXPECT_GE(covered, 0.90 * series);
  EXPECT_LT(covered_naive, 0.85 * series);  // the test would catch the uncorrected error
}


TEST(Status, EverySpellingRoundTrips) {
  for (auto s : {schema::Status::complete, schema::Status::steady, schema::Status::no_flow,
                 schema::Status::accelerating, schema::Status::no_steady_state, schema::Status::collapsed,
                 schema::Status::failed, schema::Status::running}) {
    const auto back = schema::parse_status(schema::to_string(s));
    ASSERT_TRUE(back.has_value()) << schema::to_string(s);
    EXPECT_EQ(*back, s);
  }
  EXPECT_FALSE(schema::parse_status("too-short").has_value());
  EXPECT_FALSE(schema::parse_status("").has_value());
  EXPECT_TRUE(schema::usable(schema::Status::complete));
  EXPECT_TRUE(schema::usable(schema::Status::steady));
  EXPECT_FALSE(schema::usable(schema::Status::no_steady_state));
}

// Every key a summary writes is spelled once: a name used twice (or an
// estimate's <name>_err colliding with another field) would overwrite a value.
template <class S>
void expect_unique_keys(const std::vector<schema::Field<S>>& fields) {
  std::set<std::string> seen;
  for (const auto& key : schema::key_names(fields)) EXPECT_TRUE(seen.insert(key).second) << key;
}

TEST(SummaryFields, KeysAreUnique) {
  expect_unique_keys(schema::ed_fields());
  expect_unique_keys(schema::chute_fields());
}

// The keys the report reads (analysis/src/study.cpp) are in the tables.
TEST(SummaryFields, HoldWhatTheReportReads) {
  const auto ed = schema::key_names(schema::ed_fields());
  for (const char* k : {"Bxx", "Bxx_err", "Byy_err", "Bxy", "gc_collision", "gc_rdf_err", "collision_rate", "Q6", "q6",
                        "overlaps", "T", "tc", "shear", "n", "phi"})
    EXPECT_NE(std::find(ed.begin(), ed.end(), k), ed.end()) << k;
  const auto chute = schema::key_names(schema::chute_fields());
  for (const char* k : {"phi", "phi_err", "gammadot", "Bxy_err", "Z", "force_ratio", "tan_theta_check_err",
                        "collision_rate", "bulk_lo", "bulk_hi"})
    EXPECT_NE(std::find(chute.begin(), chute.end(), k), chute.end()) << k;
}

TEST(SummaryFields, VisitReachesTheMember) {
  schema::ChuteSummary c;
  for (const auto& f : schema::chute_fields())
    if (std::string(f.name) == "Z")
      schema::visit_field(f, c, [](auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, schema::Estimate>) v = {1.25, 0.5};
      });
  EXPECT_EQ(c.Z.mean, 1.25);
  EXPECT_EQ(c.Z.error, 0.5);
}
