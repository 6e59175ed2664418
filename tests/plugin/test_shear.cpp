// Homogeneous shear of soft spheres (inputs/lammps/shear.lmp, fix
// bagnold/shear) through bagnold-lmp and the bagnold command:
//  - 1 and 2 MPI ranks give the same statistics (within 3 combined errors:
//    the trajectories part after a few collisions, so only the statistics
//    can agree);
//  - a uniform drift of the profile (the total x momentum, which fix deform
//    remap v does not hold) leaves T and the stress unchanged, and is reported;
//  - at phi = 0.2 stiff soft spheres and hard spheres (bagnold shear --engine
//    ed) give the same B, T and g_c within 3 combined errors: the k_n -> inf
//    limit where every contact is a binary collision (contacts last t_c,
//    nu t_c = 5e-3);
//  - the fix refuses a box it cannot measure.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "lmp_runner.hpp"

using bagnold::test::read_text;
using bagnold::test::run_lmp;

namespace {

const std::string kDeck = std::string(BAGNOLD_INPUTS) + "/lammps/shear.lmp";

struct Value {
  double mean, err;
};

Value value(const nlohmann::json& j, const char* key) {
  return {j[key]["mean"].get<double>(), j[key]["err"].get<double>()};
}

// |a - b| in combined standard errors.
double separation(Value a, Value b) { return std::fabs(a.mean - b.mean) / std::hypot(a.err, b.err); }

nlohmann::json run_deck(int ranks, double drift) {
  // t_c gammadot = 2e-3 (k_n = 1.235e6 m gammadot^2/d), 12 strain of measurement.
  const auto run = run_lmp(kDeck, {{"phi", "0.55"}, {"kn", "1.235e6"}, {"strain_sample", "12"},
                                   {"strain_equil", "1"}, {"drift", std::to_string(drift)}, {"out", "shear.json"}},
                           ranks);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return nlohmann::json::parse(read_text(run.dir + "/shear.json"));
}

}  // namespace

TEST(ShearDeck, OneAndTwoRanksGiveTheSameStatistics) {
  const auto one = run_deck(1, 0.0), two = run_deck(2, 0.0);
  for (const char* key : {"Byy", "Bxy", "Bxx", "mu", "T", "Z", "birth_rate"}) {
    EXPECT_LT(separation(value(one, key), value(two, key)), 3.0)
        << key << ": " << one[key].dump() << " vs " << two[key].dump();
  }
  EXPECT_EQ(one["particles"], 500.0);
  EXPECT_EQ(two["particles"], 500.0);
  // The lifetimes are gathered on rank 0 from both ranks: the same number of contacts per strain.
  const double per_strain_1 = one["lifetimes"]["births"].get<double>() / one["strain_sampled"].get<double>();
  const double per_strain_2 = two["lifetimes"]["births"].get<double>() / two["strain_sampled"].get<double>();
  EXPECT_NEAR(per_strain_2 / per_strain_1, 1.0, 0.05);
}

TEST(ShearDeck, ProfileDriftLeavesTemperatureAndStress) {
  const double drift = 3.0;  // T/gammadot^2 ~ 0.7: about the nominal profile T would be ~3.7
  const auto still = run_deck(1, 0.0), moving = run_deck(1, drift);
  for (const char* key : {"T", "Byy", "Bxy", "Bxx_kinetic"})
    EXPECT_LT(separation(value(still, key), value(moving, key)), 3.0) << key;
  const Value d0 = value(still, "drift"), d1 = value(moving, "drift");
  EXPECT_NEAR(d1.mean - d0.mean, drift, 0.1 + 5 * std::hypot(d0.err, d1.err));
}

TEST(ShearCommand, DiluteSoftSpheresMatchHardSpheres) {
  const std::string dir =
      std::filesystem::temp_directory_path() / ("bagnold-shear-dilute-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& args, const std::string& name) {
    const std::string cmd = std::string("'") + BAGNOLD_CLI + "' shear " + args + " --format json > '" + dir + "/" +
                            name + ".json' 2> '" + dir + "/" + name + ".err'";
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << read_text(dir + "/" + name + ".err");
    return nlohmann::json::parse(read_text(dir + "/" + name + ".json"));
  };
  // The flow heats over ~3 / (nu (1 - e_n^2)) ~ 3 strain at phi 0.2 (nu = 5.3 per strain): 20 strain before.
  const auto de = run("--engine lammps --phi 0.2 --tc-gd 1e-3 --strain 80 --strain-equil 20 --block-strain 2 --lmp '" +
                          std::string(BAGNOLD_LMP) + "'",
                      "de");
  const auto ed = run("--engine ed --phi 0.2 --n 500", "ed");
  EXPECT_EQ(de["status"], "complete");
  EXPECT_EQ(ed["status"], "complete");
  EXPECT_TRUE(de["binary"].get<bool>()) << "contacts at phi 0.2 and t_c gammadot 1e-3 are binary collisions";
  auto v = [](const nlohmann::json& j, const char* key) {
    return Value{j[key].get<double>(), j[std::string(key) + "_err"].get<double>()};
  };
  for (const char* key : {"Byy", "Bxy", "Bxx", "T", "gc_collision"}) {
    const double sep = separation(v(de, key), v(ed, key));
    std::printf("TABLE phi=0.2 %s DE %.5g +- %.2g ED %.5g +- %.2g (%.2f combined errors)\n", key, v(de, key).mean,
                v(de, key).err, v(ed, key).mean, v(ed, key).err, sep);
    EXPECT_LT(sep, 3.0) << key;
  }
  std::filesystem::remove_all(dir);
}

TEST(ShearDeck, RefusesABoxItCannotMeasure) {
  const std::string decks = BAGNOLD_DECKS;
  for (const auto& [kase, message] :
       {std::pair{"orthogonal", "requires a fully periodic triclinic box"},
        std::pair{"remap_x", "requires fix deform with remap v"},
        std::pair{"rate", "gammadot = 2.000000 but the box shears at 1.000000"},
        std::pair{"file", "fix bagnold/shear: file = /nonexistent/bagnold/shear.json cannot be written"}}) {
    const auto run = run_lmp(decks + "/shear_errors.lmp", {{"case", kase}});
    EXPECT_NE(run.exit_code, 0) << kase;
    EXPECT_NE(run.output.find(message), std::string::npos) << kase << ":\n" << run.output;
  }
}
