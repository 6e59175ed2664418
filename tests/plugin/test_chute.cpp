// `bagnold chute --preset quick` (inputs/lammps/chute.lmp, 10 x 5 x 20 d at
// 24 deg, k_n = 2e5, 2 ranks): runs to a steady state and satisfies the
// momentum balance B_xy/B_yy = tan(theta) within its error bar (3 sigma plus
// 3 % for a residual acceleration below what the trend test resolves), with
// finite B_ij, Z and force ratio, and writes the HDF5 result file.
// Label lammps;slow: a few minutes on 2 cores.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "lmp_runner.hpp"

TEST(ChuteCommand, QuickPresetIsSteadyAndBalancesMomentum) {
  const std::string dir = std::filesystem::temp_directory_path() / "bagnold-chute-test";
  std::filesystem::create_directories(dir);
  const std::string h5 = dir + "/quick.h5";
  std::filesystem::remove(h5);
  const std::string cmd = std::string("'") + BAGNOLD_CLI +
                          "' chute --theta 24 --kn 2e5 --preset quick --np 2 --until-steady 400 --format json --out '" + h5 +
                          "' > '" + dir + "/out.json' 2> '" + dir + "/err.txt'";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << bagnold::test::read_text(dir + "/err.txt");
  const auto j = nlohmann::json::parse(bagnold::test::read_text(dir + "/out.json"));
  // The quick chute's planned 140 tau are not always enough for SPEC's steady test (a 14 +- 3.4 % u_x
  // change was measured): --until-steady extends it until they are.
  EXPECT_EQ(j["status"], "steady") << j.dump(2);
  EXPECT_TRUE(j["until_steady"]["steady"].get<bool>()) << j["until_steady"].dump();
  for (const char* key : {"theta", "kn", "phi", "gammadot", "Bxx", "Byy", "Bzz", "Bxy", "Bxx_err", "Byy_err",
                          "Bzz_err", "Bxy_err", "Z", "force_ratio", "tan_theta_check"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_TRUE(j[key].is_number()) << key << " = " << j[key];
    EXPECT_TRUE(std::isfinite(j[key].get<double>())) << key;
  }
  EXPECT_NEAR(j["tan_theta_check"].get<double>(), 1.0, 3 * j["tan_theta_check_err"].get<double>() + 0.03);
  EXPECT_GT(j["Bxy"].get<double>(), 0.0);
  EXPECT_GT(j["Z"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(h5));
}

TEST(ChuteCommand, BadArgumentsAreUsageErrors) {
  for (const char* args : {"--preset huge", "--theta 95", "--kn -3", "--np 0", "--format csv"}) {
    const std::string cmd = std::string("'") + BAGNOLD_CLI + "' chute " + args + " > /dev/null 2>&1";
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << args;
  }
}
