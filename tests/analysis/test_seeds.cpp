// The ED error bars that include the run-to-run scatter (analysis/seeds.hpp):
// the combination of seeds against its closed form, and the measured factors
// against the seed study's result files (studies/ed-seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bagnold/analysis/seeds.hpp"
#include "bagnold/analysis/study.hpp"

namespace a = bagnold::analysis;
using bagnold::schema::Status;

namespace {

a::EdRun run(double phi, std::int64_t n, std::int64_t seed, double byy, double err,
             Status status = Status::complete) {
  a::EdRun e;
  e.status = status;
  e.phi = phi;
  e.n = n;
  e.seed = seed;
  e.en = e.et = 0.9;
  e.shear = 1;
  e.equilibrate = e.average = 100;
  e.collisions = 1000;
  e.Q6 = 0.01 * static_cast<double>(seed);
  e.Byy = {byy, err};
  e.T = {0.6, 0.001};
  e.file = "ed_" + std::to_string(seed) + ".h5";
  return e;
}

TEST(Seeds, OneSeedGetsTheMeasuredFactor) {
  const double f = a::scatter_factor(500);
  const auto out = a::combine_seeds({run(0.55, 500, 1, 50.0, 0.5)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].seeds, 1);
  EXPECT_EQ(out[0].scatter_factor, f);
  EXPECT_EQ(out[0].Byy.mean, 50.0);
  EXPECT_DOUBLE_EQ(out[0].Byy.error, f * 0.5);
  EXPECT_DOUBLE_EQ(out[0].T.error, f * 0.001);
  EXPECT_EQ(out[0].phi, 0.55);
}

TEST(Seeds, ScatterLargerThanBlockErrorsSetsTheError) {
  // Means 10, 12, 14: sample SD 2, standard error 2 / sqrt 3; block errors
  // 0.1 give f 0.1 / sqrt 3, smaller.
  const auto out = a::combine_seeds({run(0.55, 500, 1, 10, 0.1), run(0.55, 500, 2, 12, 0.1), run(0.55, 500, 3, 14, 0.1)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].seeds, 3);
  EXPECT_EQ(out[0].file, "ed_1.h5;ed_2.h5;ed_3.h5");
  EXPECT_DOUBLE_EQ(out[0].Byy.mean, 12.0);
  EXPECT_DOUBLE_EQ(out[0].Byy.error, 2.0 / std::sqrt(3.0));
  EXPECT_EQ(out[0].collisions, 3000);
  EXPECT_DOUBLE_EQ(out[0].Q6, 0.02);
  EXPECT_EQ(out[0].phi, 0.55);  // the state's own numbers stay bitwise
}

TEST(Seeds, BlockErrorsLargerThanScatterSetTheError) {
  // Means 10 and 10.1 (SD 0.0707): the block errors 1 and 2 (rms sqrt 2.5)
  // times f over sqrt 2 are the larger error.
  const double f = a::scatter_factor(2048);
  const auto out = a::combine_seeds({run(0.52, 2048, 1, 10, 1), run(0.52, 2048, 2, 10.1, 2)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].Byy.error, f * std::sqrt(2.5) / std::sqrt(2.0));
}

TEST(Seeds, StatesAndUnusableRunsStayApartInOrder) {
  const auto out = a::combine_seeds({run(0.52, 500, 1, 20, 0.1), run(0.55, 500, 1, 50, 0.5),
                                     run(0.52, 500, 2, 21, 0.1), run(0.52, 2048, 1, 20, 0.1),
                                     run(0.52, 500, 3, 99, 0.1, Status::collapsed)});
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].file, "ed_1.h5;ed_2.h5");
  EXPECT_EQ(out[0].seeds, 2);
  EXPECT_EQ(out[1].phi, 0.55);
  EXPECT_EQ(out[2].n, 2048);
  EXPECT_EQ(out[3].status, Status::collapsed);
  EXPECT_EQ(out[3].Byy.error, 0.1);  // left out of every comparison, as written
}

TEST(Seeds, ScatterRowsAreTheClosedForm) {
  const auto rows = a::seed_scatter({run(0.55, 500, 1, 10, 0.1), run(0.55, 500, 2, 12, 0.3), run(0.55, 500, 3, 14, 0.2)});
  const a::SeedScatter* byy = nullptr;
  for (const auto& r : rows)
    if (r.quantity == "Byy") byy = &r;
  ASSERT_NE(byy, nullptr);
  EXPECT_EQ(byy->seeds, 3);
  EXPECT_DOUBLE_EQ(byy->sd_rel, 2.0 / 12.0);
  EXPECT_DOUBLE_EQ(byy->block_rel, 0.2 / 12.0);
  EXPECT_DOUBLE_EQ(byy->ratio(), 10.0);
}

TEST(Seeds, FactorOfAnUnmeasuredSizeIsTheNearestMeasured) {
  EXPECT_EQ(a::scatter_factor(256), a::scatter_factor(500));
  EXPECT_EQ(a::scatter_factor(1000), a::scatter_factor(500));
  EXPECT_EQ(a::scatter_factor(1100), a::scatter_factor(2048));
  EXPECT_EQ(a::scatter_factor(131072), a::scatter_factor(2048));
}

// The factors in the code are those the committed seed study gives, each
// rounded up to two decimals.
TEST(Seeds, MeasuredFactorsAreTheSeedStudys) {
  const auto dir = std::filesystem::path(BAGNOLD_SOURCE_DIR) / "studies" / "ed-seeds";
  const auto study = a::load_study(dir.string());
  ASSERT_EQ(study.ed_runs.size(), 60u);
  const auto states = a::state_factors(a::seed_scatter(study.ed_runs));
  ASSERT_EQ(states.size(), 6u);
  const auto sizes = a::size_factors(states);
  const auto& measured = a::measured_size_factors();
  ASSERT_EQ(sizes.size(), measured.size());
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    EXPECT_EQ(sizes[i].n, measured[i].n);
    EXPECT_NEAR(measured[i].factor, std::ceil(100 * sizes[i].factor) / 100, 1e-12) << "N = " << sizes[i].n;
  }
}

}  // namespace
