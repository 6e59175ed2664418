// A small chute (inputs/lammps/chute.lmp, quick geometry) runs to a steady
// state and satisfies the momentum balance B_xy/B_yy = tan(theta) within its
// error bar (3 sigma, plus 3 % for the residual acceleration a steady-state
// test of this length cannot resolve). Label: lammps;slow (a few minutes on 2 ranks).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "lmp_runner.hpp"

using bagnold::test::read_text;
using bagnold::test::run_lmp;

namespace {
// "key": {"mean": M, "err": E ...} -> (M, E)
std::pair<double, double> estimate(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": \\{\"mean\": ([^,]+), \"err\": ([^,]+),");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return {std::nan(""), std::nan("")};
  auto num = [](const std::string& s) { return s == "null" ? std::nan("") : std::stod(s); };
  return {num(m[1]), num(m[2])};
}
}  // namespace

TEST(Chute, QuickGeometryIsSteadyAndBalancesMomentum) {
  const double theta = 24.0;
  const auto run = run_lmp(std::string(BAGNOLD_INPUTS) + "/lammps/chute.lmp",
                           {{"theta", "24"}, {"kn", "2e5"}, {"Lx", "10"}, {"Lz", "5"}, {"H", "20"},
                            {"exclude", "5"}, {"t_equil", "40"}, {"t_sample", "30"}, {"block_tau", "3"}},
                           2);
  ASSERT_EQ(run.exit_code, 0) << run.output.substr(run.output.size() > 4000 ? run.output.size() - 4000 : 0);
  const std::string json = read_text(run.dir + "/chute.json");
  EXPECT_NE(json.find("\"status\": \"steady\""), std::string::npos) << json.substr(0, 400);
  const auto ratio = estimate(json, "stress_ratio");
  const double tan_theta = std::tan(theta * 3.14159265358979323846 / 180.0);
  ASSERT_TRUE(std::isfinite(ratio.first) && std::isfinite(ratio.second));
  EXPECT_NEAR(ratio.first, tan_theta, 3 * ratio.second + 0.03 * tan_theta);
  for (const char* key : {"Bxx", "Byy", "Bzz", "Bxy", "Z", "force_ratio", "phi"}) {
    const auto e = estimate(json, key);
    EXPECT_TRUE(std::isfinite(e.first)) << key;
    EXPECT_GT(e.first, 0.0) << key;
  }
}
