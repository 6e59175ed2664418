// The collision rate of compute bagnold/coord in a granular gas
// (tests/plugin/decks/gas.lmp: 512 elastic spheres, phi = 0.2, T = 9, no
// gravity, periodic, k_n = 2e5; binary contacts: Z ~ 0.05) against the births
// counted every step from the dumped touching pairs over 50000 steps (~5 tau).
//
// The compute, sampled every nevery = 10 steps into fix bagnold/slab,
// counts the young contacts (overlap / overlap rate < W = t_c/10). A contact
// is young for t_y = theory::young_contact_time of its life (binary contacts
// of the linear spring-dashpot, whatever the impact speed), and t_y < nevery
// dt, so each of the B counted births is young at one sample with probability
// p = t_y / (nevery dt), independently (its phase against the sampling grid
// is random): the young pairs seen are Binomial(B, p). Hence
//   estimate / counted rate = t_y / W (the estimator's bias, 0.969 here)
// with relative standard deviation sqrt((1 - p) / (B p)) (0.9 % at the
// ~1.2e4 births of a run); the test allows 3 of them. One and two ranks start
// from the same state (velocity loop geom) but part by round-off: they must
// agree within the same statistics. Checked on longer runs (1000 spheres,
// 200000 steps, ~9e4 births in 100 blocks): the block z-scores have variance
// 0.99 (1 rank) and 1.16 (2 ranks), the ratio was 0.9681 and 0.9728 against
// t_y/W = 0.9689.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/theory/contact.hpp"
#include "lmp_runner.hpp"

using bagnold::test::numbers_after;
using bagnold::test::run_lmp;

namespace {

const std::string kGas = std::string(BAGNOLD_DECKS) + "/gas.lmp";
constexpr double kKn = 2e5;
constexpr int kNevery = 10;

struct Births {
  long births = 0;  // pairs touching at a step that were not at the step before
  long steps = 0;   // steps compared with their predecessor
};

// A LAMMPS local dump of c_pairs[1] c_pairs[2] (atom IDs), one frame per step.
Births count_births(const std::string& path) {
  std::ifstream in(path);
  Births out;
  std::set<std::pair<long, long>> previous, current;
  bool first = true;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) continue;
    for (int k = 0; k < 3; ++k) std::getline(in, line);  // step, "ITEM: NUMBER OF ENTRIES", count
    const long entries = std::stol(line);
    for (int k = 0; k < 5; ++k) std::getline(in, line);  // box bounds (4 lines), "ITEM: ENTRIES ..."
    current.clear();
    for (long e = 0; e < entries && std::getline(in, line); ++e) {
      long a = 0, b = 0;
      if (std::sscanf(line.c_str(), "%ld %ld", &a, &b) == 2) current.emplace(std::min(a, b), std::max(a, b));
    }
    if (!first) {
      ++out.steps;
      for (const auto& pair : current) out.births += previous.count(pair) ? 0 : 1;
    }
    first = false;
    std::swap(previous, current);
  }
  return out;
}

struct GasResult {
  double estimate = NAN;  // compute bagnold/coord via fix bagnold/slab, per particle per tau
  double counted = NAN;   // 2 births / (N * time)
  double expected_ratio = NAN;  // t_y / W
  double sigma = NAN;           // relative standard deviation of estimate / counted
  long births = 0;
};

GasResult run_gas(int ranks) {
  const auto run = run_lmp(kGas,
                           {{"n", "8"}, {"phi", "0.2"}, {"kn", "2e5"}, {"en", "1.0"}, {"temp", "9"}, {"nsteps", "50000"},
                            {"nevery", std::to_string(kNevery)}},
                           ranks);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  GasResult r;
  const auto gas = numbers_after(run.output, "GAS");  // atoms dt tc gamma_n first last
  if (gas.size() != 6u) {
    ADD_FAILURE() << run.output;
    return r;
  }
  const double atoms = gas[0], dt = gas[1], t_c = gas[2], gamma_n = gas[3];
  const long steps = static_cast<long>(gas[5] - gas[4]);
  const Births b = count_births(run.dir + "/contacts.txt");
  EXPECT_EQ(b.steps, steps);
  std::ifstream in(run.dir + "/gas.json");
  const auto doc = nlohmann::json::parse(in);
  // The samples span exactly the counted steps, in complete blocks.
  const long samples = doc["samples"].get<long>();
  EXPECT_EQ(samples * kNevery, steps);
  EXPECT_EQ(doc["blocks"].get<long>() * doc["block_size"].get<long>(), samples);
  EXPECT_EQ(doc["block_series"]["collision_rate"].size(), doc["blocks"].get<std::size_t>());

  const double window = bagnold::diagnostics::kYoungWindowPerContactTime * t_c;
  r.estimate = doc["collision_rate"]["mean"].get<double>();
  r.births = b.births;
  r.counted = 2.0 * static_cast<double>(b.births) / (atoms * static_cast<double>(steps) * dt);
  // The estimate is (young contacts per particle) / W averaged over the
  // samples: the young pairs seen over the run are a whole number.
  const double young_pairs = r.estimate * window * atoms * static_cast<double>(samples) / 2.0;
  EXPECT_NEAR(young_pairs, std::round(young_pairs), 1e-6 * young_pairs);
  const double t_y = bagnold::theory::young_contact_time(kKn, gamma_n, window);
  const double p = t_y / (kNevery * dt);
  EXPECT_LT(p, 1.0);  // a contact is young at one sample at most
  r.expected_ratio = t_y / window;
  r.sigma = std::sqrt((1.0 - p) / (static_cast<double>(b.births) * p));
  std::printf("%d rank(s): %ld births, %.0f young pairs seen (p = %.3f); rate counted %.4f, estimated %.4f per "
              "particle per tau; ratio %.4f, expected t_y/W = %.4f +- %.4f\n",
              ranks, b.births, young_pairs, p, r.counted, r.estimate, r.estimate / r.counted, r.expected_ratio,
              r.sigma * r.expected_ratio);
  return r;
}

}  // namespace

TEST(CollisionRate, GasEstimateMatchesCountedBirthsOnOneAndTwoRanks) {
  const GasResult one = run_gas(1);
  const GasResult two = run_gas(2);
  for (const GasResult* r : {&one, &two}) {
    ASSERT_GT(r->births, 5000) << "too few births for the tolerance";
    EXPECT_NEAR(r->estimate / r->counted, r->expected_ratio, 3.0 * r->sigma * r->expected_ratio);
  }
  EXPECT_NEAR(one.estimate / one.counted, two.estimate / two.counted,
              3.0 * std::hypot(one.sigma, two.sigma) * one.expected_ratio);
}
