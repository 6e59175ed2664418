// Slab profiles and Bagnold coefficients on hand-built configurations.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/slab.hpp"
#include "bagnold/diagnostics/slab_output.hpp"
#include "bagnold/diagnostics/slab_recorder.hpp"
#include "bagnold/diagnostics/style_args.hpp"

namespace bd = bagnold::diagnostics;

namespace {
constexpr double kPi = 3.14159265358979323846;

bd::Particle particle(double y, bd::Vec3 v, double mass = 1.0) {
  bd::Particle p;
  p.x = {0.3, y, 0.2};
  p.v = v;
  p.mass = mass;
  return p;
}

bd::SlabGrid grid(std::size_t n, double lo, double hi, double area) {
  bd::SlabGrid g;
  g.y_lo = lo;
  g.y_hi = hi;
  g.slabs = n;
  g.area = area;
  return g;
}
}  // namespace

TEST(SlabGrid, IndexAndPeriodicWrap) {
  auto g = grid(4, 0.0, 4.0, 1.0);
  EXPECT_EQ(g.index(0.0), 0);
  EXPECT_EQ(g.index(3.999), 3);
  EXPECT_EQ(g.index(4.0), -1);
  EXPECT_EQ(g.index(-0.1), -1);
  g.y_period = 4.0;
  EXPECT_EQ(g.index(-0.5), 3);  // ghost image below the box
  EXPECT_EQ(g.index(4.5), 0);
}

TEST(Slab, KineticStressUsesPeculiarVelocities) {
  // Slab 0 holds two particles moving with mean flow (2, 0, 0) plus +-(0, 1, 0).
  auto g = grid(2, 0.0, 2.0, 5.0);
  std::vector<bd::Particle> ps{particle(0.5, {2.0, 1.0, 0.0}), particle(0.7, {2.0, -1.0, 0.0}),
                               particle(1.5, {3.0, 0.0, 0.0}, 2.0)};
  const auto sums = bd::sample_slabs(g, ps, ps.size(), {});
  const auto f = bd::to_fields(g, sums);
  const double vol = 5.0;
  EXPECT_DOUBLE_EQ(f[0].u[0], 2.0);
  EXPECT_DOUBLE_EQ(f[0].u[1], 0.0);
  EXPECT_DOUBLE_EQ(f[0].p_kin[1], 2.0 / vol);  // sum m c_y c_y = 2
  EXPECT_NEAR(f[0].p_kin[0], 0.0, 1e-15);      // the mean flow does not count
  EXPECT_DOUBLE_EQ(f[0].phi, 2 * (kPi / 6) / vol);
  EXPECT_DOUBLE_EQ(f[1].density, 2.0 / vol);
  EXPECT_NEAR(f[1].p_kin[0], 0.0, 1e-15);  // one particle: no fluctuation
}

TEST(Slab, ContactVirialSplitsHalvesAndSumsToTotal) {
  // Contact between particles in slabs 0 and 1; branch x_i - x_j, force on i.
  auto g = grid(3, 0.0, 3.0, 2.0);
  std::vector<bd::Particle> ps{particle(1.2, {}), particle(0.4, {}), particle(2.5, {})};
  bd::Contact c;
  c.i = 0;
  c.j = 1;
  c.branch = {0.1, 0.8, -0.2};
  c.force = {3.0, 50.0, 1.0};
  bd::Contact c2;
  c2.i = 2;
  c2.j = 0;
  c2.branch = {0.0, 1.3, 0.0};
  c2.force = {-2.0, 20.0, 0.5};
  const auto sums = bd::sample_slabs(g, ps, ps.size(), {c, c2});
  const auto f = bd::to_fields(g, sums);
  const double vol = g.volume();
  // yy component: contact 1 gives 0.8*50 = 40 shared by slabs 1 (i) and 0 (j); contact 2 gives 26 shared by 2 and 1.
  EXPECT_DOUBLE_EQ(f[0].p_con[1] * vol, 20.0);
  EXPECT_DOUBLE_EQ(f[1].p_con[1] * vol, 20.0 + 13.0);
  EXPECT_DOUBLE_EQ(f[2].p_con[1] * vol, 13.0);
  // Sum over slabs = total virial sum_c b (x) F, every component (the LAMMPS pair virial).
  const bd::Contact both[2] = {c, c2};
  const int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 6; ++k) {
    double total = 0.0, slabs = 0.0;
    for (const auto& cc : both) total += cc.branch[ia[k]] * cc.force[ib[k]];
    for (const auto& ff : f) slabs += ff.p_con[k] * vol;
    EXPECT_NEAR(slabs, total, 1e-12) << "component " << k;
  }
}

TEST(Slab, UnselectedParticlesAndGhostFlagsContributeNothing) {
  auto g = grid(1, 0.0, 1.0, 1.0);
  std::vector<bd::Particle> ps{particle(0.5, {1, 0, 0}), particle(0.5, {1, 0, 0})};
  ps[1].selected = false;
  bd::Contact c;
  c.i = 0;
  c.j = 1;
  c.branch = {0, 1, 0};
  c.force = {0, 4, 0};
  c.tally_i = false;
  const auto f = bd::to_fields(g, bd::sample_slabs(g, ps, ps.size(), {c}));
  EXPECT_DOUBLE_EQ(f[0].density, 1.0);
  EXPECT_DOUBLE_EQ(f[0].p_con[1], 0.0);
}

TEST(Profile, UniformShearGivesBagnoldCoefficients) {
  // u_x = 0.5 y, P_yy = 2, P_xy = -0.25 everywhere: gammadot = 0.5, B_yy = 8, B_xy = 1.
  auto g = grid(10, 0.0, 10.0, 1.0);
  std::vector<bd::SlabFields> fields(10);
  for (std::size_t s = 0; s < 10; ++s) {
    fields[s].phi = 0.55;
    fields[s].u = {0.5 * g.center(s), 0, 0};
    fields[s].p_con = {1.5, 1.8, 1.2, -0.2, 0, 0};
    fields[s].p_kin = {0.3, 0.2, 0.2, -0.05, 0, 0};
  }
  const auto prof = bd::make_profile(g, fields);
  for (const auto& p : prof) {
    EXPECT_NEAR(p.gammadot, 0.5, 1e-12);
    EXPECT_NEAR(p.byy, 8.0, 1e-10);
    EXPECT_NEAR(p.bxy, 1.0, 1e-10);
  }
  const auto b = bd::bulk_values(prof, {2.0, 8.0});
  EXPECT_NEAR(b.bxx, 7.2, 1e-10);
  EXPECT_NEAR(b.bzz, 5.6, 1e-10);
  EXPECT_NEAR(b.stress_ratio, 0.125, 1e-12);
  EXPECT_NEAR(b.phi, 0.55, 1e-12);
}

TEST(Profile, BagnoldProfileGivesConstantB) {
  // Bagnold: gammadot ∝ (h - y)^1/2 and P ∝ (h - y): B uniform, and the bulk B
  // = <P>/<gammadot^2> recovers it (here to the finite-difference error, 1 %).
  const double h = 40.0, a = 0.1, byy = 20.0;
  auto g = grid(40, 0.0, 40.0, 1.0);
  std::vector<bd::SlabFields> fields(40);
  for (std::size_t s = 0; s < 40; ++s) {
    const double y = g.center(s);
    fields[s].u = {(2.0 / 3.0) * a * (std::pow(h, 1.5) - std::pow(h - y, 1.5)), 0, 0};
    fields[s].p_con[1] = byy * a * a * (h - y);
  }
  const auto b = bd::bulk_values(bd::make_profile(g, fields), {10.0, 30.0});
  EXPECT_NEAR(b.byy / byy, 1.0, 0.01);
}

TEST(Profile, NoShearGivesNaNNotInfinity) {
  auto g = grid(3, 0.0, 3.0, 1.0);
  std::vector<bd::SlabFields> fields(3);
  const auto prof = bd::make_profile(g, fields);
  EXPECT_TRUE(std::isnan(prof[1].byy));
  EXPECT_TRUE(std::isnan(bd::bulk_values(prof, {}).byy));
}

TEST(Profile, FreeSurfaceAtHalfMaximum) {
  auto g = grid(6, 0.0, 6.0, 1.0);
  std::vector<bd::SlabFields> fields(6);
  const double phi[6] = {0.6, 0.6, 0.6, 0.4, 0.2, 0.0};
  for (int s = 0; s < 6; ++s) fields[s].phi = phi[s];
  // 0.3 is crossed between centres 3.5 (0.4) and 4.5 (0.2): at 4.0.
  EXPECT_NEAR(bd::free_surface(bd::make_profile(g, fields)), 4.0, 1e-12);
}

// fix bagnold/slab's bulk (slab_output.hpp): exclude above the base and below
// the free surface, or the range the user gave.
TEST(Profile, BulkRangeFromFreeSurfaceOrGiven) {
  auto g = grid(6, 0.0, 6.0, 1.0);
  std::vector<bd::SlabFields> fields(6);
  const double phi[6] = {0.6, 0.6, 0.6, 0.4, 0.2, 0.0};
  for (int s = 0; s < 6; ++s) fields[s].phi = phi[s];
  const auto prof = bd::make_profile(g, fields);
  const auto derived = bd::slab_bulk_range(g, false, {}, 1.0, prof);
  EXPECT_NEAR(derived.lo, 1.0, 1e-12);
  EXPECT_NEAR(derived.hi, 3.0, 1e-12);  // surface 4.0 - 1.0
  const auto given = bd::slab_bulk_range(g, true, {0.5, 2.5}, 1.0, prof);
  EXPECT_EQ(given.lo, 0.5);
  EXPECT_EQ(given.hi, 2.5);
  EXPECT_EQ(bd::slab_profile_column(prof[3], 1), 0.4);  // column 1 is phi
  EXPECT_EQ(bd::flow_status_code(bd::Status::accelerating), 2);
}

namespace {
// One globally summed sample of a uniformly sheared slab pack with bulk velocity offset u0.
bd::SlabSums sheared_sample(const bd::SlabGrid& g, double u0, double rate, double force_scale = 1.0, double vy = 0.0) {
  std::vector<bd::Particle> ps;
  for (std::size_t s = 0; s < g.slabs; ++s)
    for (int k = 0; k < 4; ++k)
      ps.push_back(particle(g.center(s), {u0 + rate * g.center(s) + (k % 2 ? 0.1 : -0.1), k % 2 ? vy : -vy, 0}));
  std::vector<bd::Contact> cs;
  for (std::size_t k = 0; k + 4 < ps.size(); ++k) {
    bd::Contact c;
    c.i = static_cast<int>(k + 4);
    c.j = static_cast<int>(k);
    c.branch = {0.2, 1.0, 0.0};
    c.force = {-1.0 * force_scale, 2.0 * force_scale, 0.0};
    cs.push_back(c);
  }
  return bd::sample_slabs(g, ps, ps.size(), cs);
}
}  // namespace

TEST(SlabAverager, StatusSteadyAcceleratingNoFlow) {
  auto g = grid(10, 0.0, 10.0, 4.0);
  bd::SlabAverager steady(g, {2.0, 8.0}, 5), accel(g, {2.0, 8.0}, 5), still(g, {2.0, 8.0}, 5);
  for (int k = 0; k < 50; ++k) {
    steady.add(sheared_sample(g, 1.0 + 0.01 * ((k * 7) % 3 - 1), 0.5));
    accel.add(sheared_sample(g, 1.0 + 0.1 * k, 0.5));
    still.add(sheared_sample(g, 0.0, 0.0));
  }
  EXPECT_EQ(steady.blocks(), 10u);
  const auto s = steady.summary();
  EXPECT_EQ(s.status, bd::Status::steady);
  EXPECT_NEAR(s.gammadot.mean, 0.5, 1e-9);
  EXPECT_TRUE(std::isfinite(s.byy.mean));
  EXPECT_EQ(accel.summary().status, bd::Status::accelerating);
  EXPECT_EQ(still.summary().status, bd::Status::no_flow);

  bd::SlabAverager short_run(g, {2.0, 8.0}, 100);
  short_run.add(sheared_sample(g, 1.0, 0.5));
  EXPECT_EQ(short_run.summary().status, bd::Status::no_steady_state);
}

// Each slab's block errors against a closed form: every sample's contact
// forces are scaled by an independent Gaussian factor f (mean 1, sd s), so
// each slab's P_con_yy is c f and its B_yy = (P_kin_yy + c f) / gammadot^2;
// the error of the slab's mean B_yy over N samples is c s / (sqrt(N)
// gammadot^2). The estimate of an error from n blocks scatters by
// 1/sqrt(2(n-1)) relative; the tolerance is 4 of those. phi is constant:
// its error is 0. The stress ratio -P_xy/P_yy of a scaled force is constant
// in f only up to the kinetic part: its error is |r'(1)| s / sqrt(N) to first
// order in the block means' scatter.
TEST(SlabAverager, SlabErrorsMatchTheClosedFormOfIndependentSamples) {
  const auto g = grid(10, 0.0, 10.0, 4.0);
  const double rate = 0.5, sd = 0.2;
  const std::size_t block = 5, samples = 2000;
  bd::SlabAverager avg(g, {2.0, 8.0}, block);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> f(1.0, sd);
  // v_y = +-0.3 gives the slabs a kinetic P_yy, so that the stress ratio depends on f.
  const double vy = 0.3;
  for (std::size_t k = 0; k < samples; ++k) avg.add(sheared_sample(g, 1.0, rate, f(rng), vy));
  const auto one = bd::to_fields(g, sheared_sample(g, 1.0, rate, 1.0, vy));
  const auto zero = bd::to_fields(g, sheared_sample(g, 1.0, rate, 0.0, vy));
  const auto err = avg.slab_errors();
  ASSERT_EQ(err.size(), g.slabs);
  const double blocks = static_cast<double>(samples / block);
  const double tol = 4.0 / std::sqrt(2.0 * (blocks - 1.0));
  for (std::size_t s = 2; s + 2 < g.slabs; ++s) {  // interior slabs: full contact sets, two-sided gammadot
    const double c = one[s].p_con[1] - zero[s].p_con[1];
    ASSERT_GT(c, 0.0);
    const double expected = c * sd / std::sqrt(static_cast<double>(samples)) / (rate * rate);
    EXPECT_NEAR(err[s].byy / expected, 1.0, tol) << "slab " << s;
    EXPECT_NEAR(err[s].phi, 0.0, 1e-12) << "slab " << s;
    EXPECT_NEAR(err[s].gammadot, 0.0, 1e-9) << "slab " << s;
    // The stress ratio r(f) = -(k_xy + c_xy f) / (k_yy + c_yy f), k the f-free (kinetic) part: to first
    // order its error is |r'(1)| s / sqrt(N).
    const double kxy = zero[s].p_kin[3] + zero[s].p_con[3], kyy = zero[s].p_kin[1] + zero[s].p_con[1];
    const double cxy = one[s].p_con[3] - zero[s].p_con[3];
    const double dr = -(cxy * (kyy + c) - (kxy + cxy) * c) / ((kyy + c) * (kyy + c));
    ASSERT_GT(std::fabs(dr), 0.0) << "slab " << s;
    EXPECT_NEAR(err[s].stress_ratio / (std::fabs(dr) * sd / std::sqrt(static_cast<double>(samples))), 1.0, tol)
        << "slab " << s;
  }
  bd::SlabAverager one_block(g, {2.0, 8.0}, 100);
  for (int k = 0; k < 100; ++k) one_block.add(sheared_sample(g, 1.0, rate));
  EXPECT_TRUE(std::isnan(one_block.slab_errors()[4].byy));  // one block: no error
}

TEST(StyleArgs, SlabFixArgumentsDefaultsAndMessages) {
  const std::string who = "fix bagnold/slab";
  const auto a = bd::parse_slab_fix_args(who, {"10", "2", "50", "48", "coord", "c_z", "forceratio", "fr", "file",
                                               "out.json"});
  EXPECT_EQ(a.nevery, 10);
  EXPECT_EQ(a.y_lo, 2.0);
  EXPECT_EQ(a.y_hi, 50.0);
  EXPECT_EQ(a.slabs, 48);
  EXPECT_FALSE(a.bulk_given);
  EXPECT_EQ(a.exclude, 10.0);
  EXPECT_EQ(a.block_size, 100);
  EXPECT_EQ(a.coord_id, "z");  // c_ prefix dropped
  EXPECT_EQ(a.forceratio_id, "fr");
  EXPECT_EQ(a.file, "out.json");
  auto message = [&](const std::vector<std::string>& args) {
    try {
      bd::parse_slab_fix_args(who, args);
    } catch (const bd::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"1", "0", "4"}),
            "fix bagnold/slab: expected 'fix ID group bagnold/slab Nevery ylo yhi nslab [keywords]', got 6 arguments");
  EXPECT_EQ(message({"0", "0", "4", "4"}), "fix bagnold/slab: Nevery = 0 must be >= 1");
  EXPECT_EQ(message({"1", "0", "4", "4", "bulk", "3", "1"}), "fix bagnold/slab: bulk lo = 3 must be below bulk hi = 1");
  EXPECT_EQ(message({"1", "0", "4", "4", "block", "x"}), "fix bagnold/slab: block = x is not an integer");
  EXPECT_EQ(message({"1", "0", "4", "4", "wibble", "2"}),
            "fix bagnold/slab: unknown keyword wibble (valid: bulk exclude block coord forceratio file)");
  // A bulk that holds no slab centre would average nothing (NaN every step).
  EXPECT_EQ(message({"1", "0", "12", "12", "bulk", "20", "30"}),
            "fix bagnold/slab: bulk 20 30 contains no slab of the slab grid ylo = 0 .. yhi = 12 "
            "(12 slabs, centres 0.5 .. 11.5)");
  EXPECT_EQ(message({"1", "0", "12", "12"}),
            "fix bagnold/slab: exclude = 10 leaves no slab of the slab grid ylo = 0 .. yhi = 12 (12 slabs, centres "
            "0.5 .. 11.5) for the bulk (ylo + exclude = 10, yhi - exclude = 2): give a smaller exclude or bulk lo hi");
  EXPECT_EQ(message({"1", "0", "12", "12", "exclude", "5.4"}), "no error");  // centre 5.5 in [5.4, 6.6)
  EXPECT_EQ(message({"1", "0", "12", "12", "exclude", "5.6"}).substr(0, 38), "fix bagnold/slab: exclude = 5.6 leaves");
  EXPECT_EQ(message({"1", "-inf", "4", "4"}), "fix bagnold/slab: ylo = -inf must be a finite height");
  EXPECT_EQ(message({"1", "0", "4", "4", "bulk", "0", "inf"}), "fix bagnold/slab: bulk 0 inf must be two finite heights");
  EXPECT_EQ(message({"1", "0", "4", "100001"}), "fix bagnold/slab: nslab = 100001 is outside 1 <= nslab <= 100000");
  EXPECT_EQ(message({"1", "0", "4", "100000", "exclude", "0"}), "no error");
}

// The free surface can leave no bulk even when the grid does: the recorder
// refuses to average an empty bulk rather than report NaN.
TEST(SlabRecorder, BulkEmptiedByTheSurfaceIsRefused) {
  const auto args = bd::parse_slab_fix_args("fix bagnold/slab", {"1", "0", "40", "40", "block", "2"});
  bd::SlabRecorder rec(args);
  rec.set_box(6.0, 0.0);
  bd::SlabSums sums(40);
  for (int k = 0; k < 12; ++k) sums.add_particle(k % 2, particle(0.5 + k % 2, {0.2, 0.0, 0.0}));
  rec.add_slabs(sums, 1);
  rec.add_slabs(sums, 2);
  try {
    rec.vector(0);
    ADD_FAILURE() << "an empty bulk was averaged";
  } catch (const bd::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("fix bagnold/slab: the bulk below the free surface is empty: ylo + exclude "
                                         "= 10 is not below surface - exclude = "),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(rec.json(0.01), bd::ArgumentError);
}

// The recorder is what both engines' fixes expose: its vector and array are
// the slab_output functions of its averager, and its JSON the core's slab_json.
TEST(SlabRecorder, OutputsFollowTheSamples) {
  const auto args = bd::parse_slab_fix_args("fix bagnold/slab", {"1", "0", "4", "4", "block", "2", "exclude", "0"});
  bd::SlabRecorder rec(args);
  rec.set_box(6.0, 0.0);
  EXPECT_EQ(rec.grid().area, 6.0);
  EXPECT_EQ(rec.vector(8), 0.0);  // samples
  bd::SlabSums sums(4);
  sums.add_particle(1, particle(1.5, {0.2, 0.0, 0.0}));
  rec.add_slabs(sums, 100);
  rec.add_slabs(sums, 101);
  EXPECT_EQ(rec.vector(8), 2.0);
  // slab 1 (1 <= y < 2) holds one sphere of volume pi/6 in a slab of volume 6.
  EXPECT_NEAR(rec.array(1, 1), kPi / 6.0 / 6.0, 1e-15);
  EXPECT_NEAR(rec.array(1, 3), 0.2, 1e-15);  // u_x
  const auto json = nlohmann::json::parse(rec.json(0.01));
  EXPECT_EQ(json.at("samples"), 2) << json;
  // Once sampled, set_box no longer rebuilds the averager.
  rec.set_box(12.0, 0.0);
  EXPECT_EQ(rec.vector(8), 2.0);
}

// The coupled coord compute's collision rate (its vector's last entry) is
// block-averaged beside Z; P(Z) is read from the entries before the tail.
// Unmeasured (NaN) rates give null, never a number.
TEST(SlabRecorder, CollisionRateBesideZ) {
  const auto args = bd::parse_slab_fix_args("fix bagnold/slab", {"1", "0", "4", "4", "block", "2", "exclude", "0", "coord", "c"});
  auto json_for = [&](const std::vector<double>& rates) -> std::string {
    bd::SlabRecorder rec(args);
    rec.set_box(6.0, 0.0);
    bd::SlabSums sums(4);
    sums.add_particle(1, particle(1.5, {0.2, 0.0, 0.0}));
    long long step = 0;
    for (double rate : rates) {
      // zmax 2: Z, particles, P(0), P(1), P(2), young per particle, rate.
      const std::vector<double> v{1.0, 4.0, 0.25, 0.5, 0.25, 0.5 * rate, rate};
      EXPECT_EQ(static_cast<int>(v.size()), bd::coordination_vector_size(2));
      rec.add_slabs(sums, ++step);
      rec.add_coordination(v.data(), static_cast<int>(v.size()));
    }
    return rec.json(0.01);
  };
  using nlohmann::json;
  const json measured = json::parse(json_for({1.0, 2.0, 3.0, 4.0}));
  EXPECT_EQ(measured.at("Z"), (json{{"mean", 1.0}, {"err", 0.0}, {"blocks", 2}})) << measured;
  EXPECT_EQ(measured.at("P_Z"), (json{0.25, 0.5, 0.25})) << measured;
  EXPECT_EQ(measured.at("collision_rate"), (json{{"mean", 2.5}, {"err", 1.0}, {"blocks", 2}})) << measured;
  EXPECT_EQ(measured.at("block_series").at("Z"), (json{1.0, 1.0})) << measured;
  EXPECT_EQ(measured.at("block_series").at("collision_rate"), (json{1.5, 3.5})) << measured;

  const double nan = std::nan("");
  const json unmeasured = json::parse(json_for({nan, nan, nan, nan}));
  EXPECT_EQ(unmeasured.at("collision_rate"), (json{{"mean", nullptr}, {"err", nullptr}, {"blocks", 0}})) << unmeasured;
  EXPECT_EQ(unmeasured.at("block_series").at("collision_rate"), (json{nullptr, nullptr})) << unmeasured;
}

// Before the first block, and with nothing to divide by (no shear in the one
// sample), the global vector holds 0, not NaN (LAMMPS' convention for a
// value not yet computed), with status 3 (no-steady-state: too few blocks).
TEST(SlabOutput, VectorBeforeTheFirstBlockIsZeroNotNan) {
  bd::SlabGrid grid;
  grid.y_lo = 0;
  grid.y_hi = 12;
  grid.slabs = 6;
  grid.area = 10;
  bd::SlabAverager averager(grid, bd::YRange{2, 8}, 2);
  const auto empty = bd::slab_bulk_vector(averager, averager.profile());
  for (int k = 0; k < 8; ++k) EXPECT_EQ(empty[k], 0.0) << "element " << k + 1 << " with no sample";
  EXPECT_EQ(empty[8], 0.0);
  EXPECT_EQ(empty[9], 3.0);
  std::vector<bd::Particle> resting;
  for (int k = 0; k < 12; ++k) resting.push_back({{double(k % 3), 0.5 + k, 1.0}, {0, 0, 0}});
  averager.add(bd::sample_slabs(grid, resting, resting.size(), {}));
  const auto one = bd::slab_bulk_vector(averager, averager.profile());
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(std::isfinite(one[k])) << "element " << k + 1;
  EXPECT_GT(one[0], 0.0);  // phi is measured
  EXPECT_EQ(one[4], 0.0);  // B_yy: no shear yet
  EXPECT_EQ(one[7], 0.0);  // stress ratio: no stress yet
  EXPECT_EQ(one[8], 1.0);
  EXPECT_EQ(one[9], 3.0);
}
