// bagnold chute --until-steady: the drift of u_x across steady windows
// (window_drift), on the window means of the 24 deg DE 2e8 chain from above
// in studies/steady (de_theta24_kn2e8_above.windows).
#include <gtest/gtest.h>

#include <vector>

#include "chute_run.hpp"

namespace {

std::vector<bagnold::schema::ChuteSummary> windows(std::initializer_list<std::pair<double, double>> ux) {
  std::vector<bagnold::schema::ChuteSummary> w;
  for (const auto& [mean, err] : ux) {
    bagnold::schema::ChuteSummary s;
    s.ux = {mean, err};
    w.push_back(s);
  }
  return w;
}

}  // namespace

// Windows 3-5 pass SPEC's test one by one (u_x -2.4, -2.0 and -0.8 % within
// each), yet the chain slows from 12.68 to 12.12: -6.7 % across the three.
TEST(WindowDrift, ChainSlowingTwoPercentAWindowIsBeyond) {
  const auto d = bagnold::apps::chute::window_drift(windows({{12.685, 0.020}, {12.381, 0.020}, {12.116, 0.018}}));
  ASSERT_TRUE(d.known);
  // Closed form, equal errors: slope = (12.116 - 12.685) / 2 per window; times 3 windows over the mean.
  EXPECT_NEAR(d.change.mean, 3 * (12.116 - 12.685) / 2 / ((12.685 + 12.381 + 12.116) / 3), 2e-4);
  EXPECT_TRUE(d.beyond);
}

// Windows 5-7 of the same chain: 12.116, 12.13, 12.109, flat within 0.2 %.
TEST(WindowDrift, FlatWindowsAreNotBeyond) {
  const auto d = bagnold::apps::chute::window_drift(windows({{12.116, 0.018}, {12.130, 0.030}, {12.109, 0.018}}));
  ASSERT_TRUE(d.known);
  EXPECT_LT(std::fabs(d.change.mean), 0.005);
  EXPECT_FALSE(d.beyond);
}

// A 3 % change with an error of 2 % is not beyond (2 of its errors), and two windows make no line.
TEST(WindowDrift, NeedsTwoErrorsAndThreeWindows) {
  EXPECT_FALSE(bagnold::apps::chute::window_drift(windows({{10.0, 0.3}, {10.15, 0.3}, {10.3, 0.3}})).beyond);
  EXPECT_FALSE(bagnold::apps::chute::window_drift(windows({{10.0, 0.01}, {11.0, 0.01}})).known);
}
