// Cross-engine tests of the bagnold/ styles: the same hand-built configuration
// through bagnold-lmp and bagnold-liggghts (every diagnostic identical to
// round-off, 1 and 2 MPI ranks) and binary collisions in LIGGGHTS against the
// restitution targets and against LAMMPS (docs/liggghts.md).
//
// Reduced units d = m = 1. Every run is a subprocess in its own scratch dir.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kSource = BAGNOLD_SOURCE_DIR;
const std::string kDecks = kSource + "/tests/liggghts/decks";
const std::string kLiggghts = BAGNOLD_LIGGGHTS_EXE;
const std::string kLammps = BAGNOLD_LMP_EXE;  // empty when bagnold-lmp is not built
constexpr double kPi = 3.14159265358979323846;

struct EngineRun {
  int status = -1;
  std::string output;
};

fs::path scratch(const std::string& name) {
  fs::path dir = fs::path(BAGNOLD_BINARY_DIR) / "tests" / "liggghts_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string mpirun(int np) {
  if (np <= 1) return "";
  return "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) + " ";
}

EngineRun run_in(const fs::path& dir, const std::string& command) {
  const std::string full = "cd '" + dir.string() + "' && nice -n 5 " + command + " 2>&1";
  EngineRun r;
  FILE* p = popen(full.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  r.status = pclose(p);
  return r;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Numbers of the thermo line that starts with `step` (the line after a "Step" header).
std::vector<double> thermo_line(const std::string& output, long step) {
  std::istringstream in(output);
  std::string line;
  bool after_header = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "Step") {
      after_header = true;
      continue;
    }
    if (!after_header) continue;
    char* end = nullptr;
    const long s = std::strtol(first.c_str(), &end, 10);
    if (end == nullptr || *end != '\0' || first.empty()) {
      after_header = false;
      continue;
    }
    if (s != step) continue;
    std::vector<double> v;
    double x;
    while (words >> x) v.push_back(x);
    return v;
  }
  return {};
}

EngineRun static_run(const std::string& engine, int np, const fs::path& dir) {
  const bool lig = engine == "liggghts";
  const std::string exe = lig ? kLiggghts : kLammps;
  const std::string deck = kDecks + (lig ? "/static_liggghts.in" : "/static_lammps.in");
  return run_in(dir, mpirun(np) + exe + " -in " + deck + " -log none -var data " + kDecks +
                         "/static.data -var body " + kDecks + "/static_body.in -var out static.json");
}

void expect_same_numbers(const std::vector<double>& a, const std::vector<double>& b, double rel) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_NEAR(a[k], b[k], rel * std::fmax(1.0, std::fabs(a[k]))) << "value " << k;
}

// ---- chute ----

// The state both engines start from: inputs/liggghts/chute.liggghts in a small
// geometry (10 d x 5 d, H = 10 d, theta = 24 deg, k_n = 2e5), 5 tau of flow
// from the Bagnold-shaped start, written as a data file (base = type 2). Each
// test makes its own (the deck is deterministic: the same state), in a folder
// named after the test, so that tests run at once do not remove each other's.
const fs::path& chute_state() {
  static const fs::path state = [] {
    const fs::path dir = scratch(std::string("chute_state_") +
                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const EngineRun r = run_in(dir, kLiggghts + " -in " + kSource +
                                        "/inputs/liggghts/chute.liggghts -log none -var Lx 10 -var Lz 5 -var H 10 "
                                        "-var theta 24 -var kn 2e5 -var t_equil 5 -var t_sample 0.05 -var exclude 2 "
                                        "-var write_state 1 -var state_out state.data -var out prep.json");
    EXPECT_EQ(r.status, 0) << r.output;
    return dir / "state.data";
  }();
  return state;
}

nlohmann::json chute_run(const std::string& engine, int np, double t_sample, const std::string& tag) {
  const bool lig = engine == "liggghts";
  const fs::path dir = scratch("chute_" + engine + "_np" + std::to_string(np) + "_" + tag);
  const EngineRun r =
      run_in(dir, mpirun(np) + (lig ? kLiggghts : kLammps) + " -in " + kDecks +
                      (lig ? "/chute_liggghts.in" : "/chute_lammps.in") + " -log none -var body " + kDecks +
                      "/chute_body.in -var state " + chute_state().string() +
                      " -var theta 24 -var kn 2e5 -var H 10 -var exclude 2 -var sample_every 0.01 -var block_tau 1"
                      " -var t_sample " + std::to_string(t_sample) + " -var out chute.json");
  EXPECT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "chute.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

// Two runs from the same state diverge chaotically but sample the same flow:
// each bulk diagnostic must agree within `sigmas` combined block errors.
void expect_statistically_equal(const nlohmann::json& a, const nlohmann::json& b, const std::string& what,
                                double sigmas = 4.0) {
  for (const char* key : {"phi", "ux", "gammadot", "Bxx", "Byy", "Bzz", "Bxy", "stress_ratio", "Z", "force_ratio"}) {
    ASSERT_TRUE(a.contains(key) && b.contains(key)) << what << ": " << key;
    const double ma = a[key]["mean"].get<double>(), mb = b[key]["mean"].get<double>();
    const double ea = a[key]["err"].get<double>(), eb = b[key]["err"].get<double>();
    const double tol = sigmas * std::sqrt(ea * ea + eb * eb);
    std::printf("%-28s %-12s %10.5g +- %-9.3g vs %10.5g +- %-9.3g  (%.1f sigma)\n", what.c_str(), key, ma, ea, mb, eb,
                std::fabs(ma - mb) / std::sqrt(ea * ea + eb * eb));
    EXPECT_LE(std::fabs(ma - mb), tol) << what << ": " << key;
  }
}

// ---- binary collision analysis ----

struct Sphere {
  std::array<double, 3> x{}, v{}, w{};
};

std::map<int, Sphere> read_dump(const fs::path& path) {
  std::map<int, Sphere> out;
  std::ifstream in(path);
  std::string line;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      atoms = true;
      continue;
    }
    if (!atoms || line.empty()) continue;
    std::istringstream w(line);
    int id;
    Sphere s;
    w >> id;
    for (auto* a : {&s.x, &s.v, &s.w})
      for (double& c : *a) w >> c;
    out[id] = s;
  }
  return out;
}

using V3 = std::array<double, 3>;
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 scale(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

struct Restitution {
  double en = NAN, et = NAN;
};

// Sphere 2 (i) hits sphere 1 (j, at rest) with velocity (-speed, 0, 0),
// touching at normal n = (cos a, sin a, 0), no spin. From the final free
// flight, extrapolated back to the instant of leaving (|x_i - x_j| = d):
// e_n = -(g'.n')/(g.n), e_t = -(g'_t . t)/|g_t|, with the contact-point
// velocity g = v_i - v_j - (d/2)(w_i + w_j) x n (shared/SPEC.md).
Restitution restitution(const std::map<int, Sphere>& s, double angle_deg, double speed) {
  const double a = angle_deg * kPi / 180.0;
  const V3 n0{std::cos(a), std::sin(a), 0.0};
  const V3 g0{-speed, 0.0, 0.0};
  const double gn0 = dot(g0, n0);
  const V3 gt0 = sub(g0, scale(n0, gn0));
  const Sphere& i = s.at(2);
  const Sphere& j = s.at(1);
  const V3 dx = sub(i.x, j.x), dv = sub(i.v, j.v);
  // |dx - dv s|^2 = 1, smallest s > 0
  const double A = dot(dv, dv), B = -2.0 * dot(dx, dv), C = dot(dx, dx) - 1.0;
  const double root = std::sqrt(B * B - 4.0 * A * C);
  double back = (-B - root) / (2.0 * A);
  if (back < 0) back = (-B + root) / (2.0 * A);
  V3 n1 = sub(dx, scale(dv, back));
  n1 = scale(n1, 1.0 / std::sqrt(dot(n1, n1)));
  const V3 wsum{i.w[0] + j.w[0], i.w[1] + j.w[1], i.w[2] + j.w[2]};
  const V3 g1 = sub(dv, scale(cross(wsum, n1), 0.5));
  Restitution r;
  r.en = -dot(g1, n1) / gn0;
  const double gt = std::sqrt(dot(gt0, gt0));
  if (gt > 1e-12) {
    const V3 t = scale(gt0, 1.0 / gt);
    const V3 g1t = sub(g1, scale(n1, dot(g1, n1)));
    r.et = -dot(g1t, t) / gt;
  }
  return r;
}

Restitution collide(const std::string& engine, double angle_deg, double kn, const std::string& extra = "") {
  const bool lig = engine == "liggghts";
  const fs::path dir = scratch("collision_" + engine + "_" + std::to_string(static_cast<int>(angle_deg)) + "_" +
                               std::to_string(static_cast<long>(kn)));
  const std::string deck = lig ? kDecks + "/collision_liggghts.in" : kSource + "/tests/plugin/decks/collision.lmp";
  const EngineRun r = run_in(dir, (lig ? kLiggghts : kLammps) + " -in " + deck + " -log none -var angle " +
                                std::to_string(angle_deg) + " -var kn " + std::to_string(kn) +
                                " -var out after.txt " + extra);
  EXPECT_EQ(r.status, 0) << r.output;
  return restitution(read_dump(dir / "after.txt"), angle_deg, 1.0);
}

}  // namespace

TEST(LiggghtsStatic, EveryDiagnosticIdenticalToLammps) {
  if (kLammps.empty()) GTEST_SKIP() << "bagnold-lmp not built";
  const fs::path dl = scratch("static_lmp"), dg = scratch("static_lig");
  const EngineRun lmp = static_run("lammps", 1, dl);
  const EngineRun lig = static_run("liggghts", 1, dg);
  ASSERT_EQ(lmp.status, 0) << lmp.output;
  ASSERT_EQ(lig.status, 0) << lig.output;
  // Z, particles, P(0..2), force ratio (all, Z >= 2), particles, particles with Z >= 2;
  // young contacts per particle and collision rate at W = t_c/10 and at W = 0.06;
  // then slab-2 kinetic xx and contact xx, yy, xy, slab-3 contact yy, bulk phi, B_yy
  // (thermo, %.15g; B_yy is nan without shear, where reading stops).
  const auto a = thermo_line(lmp.output, 1), b = thermo_line(lig.output, 1);
  ASSERT_GE(a.size(), 13u) << lmp.output;
  expect_same_numbers(a, b, 1e-13);
  EXPECT_NEAR(a[0], 10.0 / 9.0, 1e-14);  // 5 contacts among 9 particles
  // Only contact 1-2 closes (overlap 0.1 at rate 2: age 0.05): young at W = 0.06, not at t_c/10.
  EXPECT_EQ(a[9], 0.0);
  EXPECT_EQ(a[10], 0.0);
  EXPECT_NEAR(a[11], 2.0 / 9.0, 1e-14);
  EXPECT_NEAR(a[12], 2.0 / 9.0 / 0.06, 1e-12);
  // The JSON summary (profiles, stresses, B_ij, Z, P(Z), force ratio): the same text.
  const std::string ja = slurp(dl / "static.json"), jb = slurp(dg / "static.json");
  ASSERT_FALSE(ja.empty());
  EXPECT_EQ(ja, jb);
}

TEST(LiggghtsStatic, TwoRanksMatchOneRank) {
  const fs::path d1 = scratch("static_lig_np1"), d2 = scratch("static_lig_np2");
  const EngineRun one = static_run("liggghts", 1, d1);
  const EngineRun two = static_run("liggghts", 2, d2);
  ASSERT_EQ(one.status, 0) << one.output;
  ASSERT_EQ(two.status, 0) << two.output;
  expect_same_numbers(thermo_line(one.output, 1), thermo_line(two.output, 1), 1e-13);
  EXPECT_EQ(slurp(d1 / "static.json"), slurp(d2 / "static.json"));
}

TEST(LiggghtsCollision, RestitutionAgainstTargetsAndLammps) {
  // Targets e_n = e_t = 0.9 with the exact-integration damping at dt = t_c/50.
  // The normal law and the integrator are the same in both engines: e_n agrees
  // with LAMMPS to 1e-9 (round-off of two different codes). The tangential
  // law differs by LIGGGHTS' lever arm R - delta/2 (LAMMPS: R), a measured,
  // documented shift of e_t (docs/liggghts.md); it must stay below 0.005 and
  // keep its sign.
  for (double kn : {2e5, 2e8}) {
    for (double angle : {0.0, 30.0, 60.0}) {
      const Restitution g = collide("liggghts", angle, kn);
      std::printf("LIGGGHTS kn %.0e angle %2.0f: e_n = %.6f e_t = %.6f\n", kn, angle, g.en, g.et);
      EXPECT_NEAR(g.en, 0.9, 2e-3) << "angle " << angle;
      if (angle > 0) {
        EXPECT_NEAR(g.et, 0.9, 1e-2) << "angle " << angle;
      }
      if (kLammps.empty()) continue;
      const Restitution l = collide("lammps", angle, kn);
      std::printf("LAMMPS   kn %.0e angle %2.0f: e_n = %.6f e_t = %.6f\n", kn, angle, l.en, l.et);
      if (angle == 0) {
        EXPECT_NEAR(g.en, l.en, 1e-9);
      } else {
        EXPECT_NEAR(g.en, l.en, 1e-3);
        EXPECT_GT(g.et, l.et);
        EXPECT_LT(g.et - l.et, 5e-3);
      }
    }
  }
}

TEST(LiggghtsChute, SameStateSameStatisticsInBothEnginesOnOneAndTwoRanks) {
  // 6 tau of sampling (6 blocks of 1 tau) per run, from the same state.
  constexpr double kSample = 6.0;
  const auto lig1 = chute_run("liggghts", 1, kSample, "short");
  const auto lig2 = chute_run("liggghts", 2, kSample, "short");
  ASSERT_TRUE(lig1.contains("status") && lig2.contains("status"));
  // Same document layout in every run (the keys `bagnold chute` parses).
  for (const auto& [key, value] : lig1.items()) EXPECT_TRUE(lig2.contains(key)) << key;
  expect_statistically_equal(lig1, lig2, "LIGGGHTS 1 vs 2 ranks");
  if (kLammps.empty()) GTEST_SKIP() << "bagnold-lmp not built: cross-engine part skipped";
  const auto lmp1 = chute_run("lammps", 1, kSample, "short");
  const auto lmp2 = chute_run("lammps", 2, kSample, "short");
  for (const auto& [key, value] : lmp1.items()) EXPECT_TRUE(lig1.contains(key)) << key;
  for (const auto& [key, value] : lig1.items()) EXPECT_TRUE(lmp1.contains(key)) << key;
  expect_statistically_equal(lmp1, lig1, "LAMMPS vs LIGGGHTS, 1 rank");
  expect_statistically_equal(lmp2, lig2, "LAMMPS vs LIGGGHTS, 2 ranks");
}

// Every sphere's force, step by step, over the first steps from the chute
// state (steps_body.in; k_n = 2e5, dt = t_c/50). Both engines read the same
// positions, velocities and spins, and every spring starts at zero; the one
// model difference, LIGGGHTS' lever arm R - delta/2 (delta/d ~ 1e-3 at this
// k_n), makes the forces differ by ~2e-5 of the largest at steps 0 and 1
// (the test allows 1e-4), and from there that difference grows smoothly
// (measured: by at most 1.5x a step over steps 2-20). A contact that starts
// with the spring of an earlier contact of the same pair (LIGGGHTS' default
// contact_distance_factor 1; bagnold/silbert sets 1.01) jumps by k_t |xi|:
// measured 390x in one step (step 14). The test allows 2x a step.
std::map<long, std::vector<std::array<double, 4>>> force_frames(const fs::path& dump) {
  std::map<long, std::vector<std::array<double, 4>>> out;  // step -> (id, fx, fy, fz), sorted by id
  std::ifstream in(dump);
  std::string line;
  long step = -1;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      std::getline(in, line);
      step = std::stol(line);
      continue;
    }
    if (line.rfind("ITEM:", 0) == 0 || step < 0) continue;
    std::istringstream w(line);
    double id, x, y, z, fx, fy, fz;
    if (w >> id >> x >> y >> z >> fx >> fy >> fz) out[step].push_back({id, fx, fy, fz});
  }
  return out;
}

TEST(LiggghtsChute, SameStateSameForcesStepByStep) {
  if (kLammps.empty()) GTEST_SKIP() << "bagnold-lmp not built";
  constexpr int kSteps = 20;
  std::map<std::string, std::map<long, std::vector<std::array<double, 4>>>> frames;
  for (const std::string engine : {"lammps", "liggghts"}) {
    const fs::path dir = scratch("steps_" + engine);
    const EngineRun r = run_in(dir, (engine == "liggghts" ? kLiggghts : kLammps) + " -in " + kDecks + "/steps_" +
                                        engine + ".in -log none -var body " + kDecks + "/steps_body.in -var state " +
                                        chute_state().string() + " -var theta 24 -var kn 2e5 -var nsteps " +
                                        std::to_string(kSteps) + " -var out forces.dump");
    ASSERT_EQ(r.status, 0) << r.output;
    frames[engine] = force_frames(dir / "forces.dump");
    ASSERT_EQ(frames[engine].size(), static_cast<std::size_t>(kSteps + 1)) << engine;
  }
  double previous = 0;
  int k = 0;
  for (const auto& [step, a] : frames["lammps"]) {
    ASSERT_TRUE(frames["liggghts"].count(step)) << "LIGGGHTS dumped no step " << step;
    const auto& b = frames["liggghts"].at(step);
    ASSERT_EQ(a.size(), b.size());
    double diff = 0, largest = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i][0], b[i][0]);
      for (int c = 1; c <= 3; ++c)
        diff = std::max(diff, std::fabs(a[i][c] - b[i][c])), largest = std::max(largest, std::fabs(a[i][c]));
    }
    std::printf("step +%2d: largest force difference %.3e (%.2e of the largest force)\n", k, diff, diff / largest);
    if (k <= 1) EXPECT_LT(diff / largest, 1e-4) << "the engines' forces differ beyond the lever arm at step +" << k;
    else EXPECT_LE(diff, 2 * previous) << "a force difference jumped at step +" << k;
    previous = diff;
    ++k;
  }
}

// Each bad argument gets its own message naming the style, the argument and
// its valid range, also on 2 ranks (where LIGGGHTS ends the job by MPI_Abort).
TEST(LiggghtsStyles, BadArgumentsNameTheArgument) {
  struct Case {
    std::string line, message;
  };
  const std::vector<Case> cases = {
      {"bagnold/silbert kn -1 en 0.9", "bagnold/silbert: kn = -1 must be > 0"},
      {"bagnold/silbert kn 2e5 en 0.9 xmu 1e5", "xmu = 1e5 must be in (0, 1e4]"},
      {"bagnold/silbert kn 2e5", "missing required keyword en"},
      {"compute c all bagnold/coord zmax 0", "compute bagnold/coord: zmax = 0 must be in [1, 100]"},
      {"compute c all bagnold/forceratio ylo 3 yhi 1", "ylo = 3 must be below yhi = 1"},
      {"compute c all bagnold/coord frobnicate 1", "unknown keyword frobnicate (valid: ylo yhi zmax window)"},
      {"compute c all bagnold/coord window 0", "compute bagnold/coord: window = 0 must be a time > 0"},
      {"fix s all bagnold/slab 0 0 6 6", "fix bagnold/slab: Nevery = 0 must be >= 1"},
      {"fix s all bagnold/slab 1 0 6 6 block x", "block = x is not an integer"},
      {"fix s all bagnold/slab 1 0 6 6 bulk 20 30", "fix bagnold/slab: bulk 20 30 contains no slab of the slab grid"},
      {"fix s all bagnold/slab 1 0 6 6", "fix bagnold/slab: exclude = 10 leaves no slab of the slab grid"},
      {"fix s all bagnold/slab 1 0 inf 6", "fix bagnold/slab: yhi = inf must be a finite height"},
      {"fix s all bagnold/slab 1 0 6 100000000", "nslab = 100000000 is outside 1 <= nslab <= 100000"},
      {"fix s all bagnold/slab 1 0 6 6 bulk 0 6 file /nonexistent/bagnold/slab.json",
       "fix bagnold/slab: file = /nonexistent/bagnold/slab.json cannot be written"},
      {"bagnold/silbert kn inf en 0.9", "bagnold/silbert: kn = inf must be a finite number"},
      {"bagnold/silbert kn 2e5 en nan", "bagnold/silbert: en = nan must be a finite number"},
      {"bagnold/silbert kn 2e5 en 0.9 dt_fraction inf", "dt_fraction = inf must be a finite number"},
      {"bagnold/silbert kn 2e5 en 0.9 kt_ratio 2/0", "kt_ratio 2/0 divides by zero"},
      {"compute c all bagnold/coord window nan", "compute bagnold/coord: window = nan must be a time > 0"},
      {"fix s all bagnold/slab 1 0 6 6 exclude inf", "fix bagnold/slab: exclude = inf must be a finite distance >= 0"},
      {"fix s all bagnold/slab 1 0 6 -5", "nslab = -5 is outside 1 <= nslab <= 100000"},
      {"fix s all bagnold/slab -1 0 6 6", "fix bagnold/slab: Nevery = -1 must be >= 1"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const fs::path dir = scratch("bad_" + std::to_string(k++));
    std::ofstream(dir / "bad.in") << "units lj\natom_style sphere\natom_modify map array\nboundary p f p\n"
                                     "newton off\ncommunicate single vel yes\nread_data "
                                  << kDecks << "/static.data\n"
                                  << (c.line.rfind("bagnold/silbert", 0) == 0 ? "" : "bagnold/silbert kn 2e5 en 0.9\n")
                                  << c.line << "\n";
    const int np = k == 1 ? 2 : 1;
    const EngineRun r = run_in(dir, mpirun(np) + kLiggghts + " -in bad.in -log none");
    EXPECT_NE(r.status, 0) << c.line;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.line << "\n" << r.output;
  }
}

namespace {
// inputs/liggghts/chute.liggghts with the variables `bagnold chute` passes for
// --preset quick (10 d x 5 d, H = 20 d, bulk excludes 5 d, block 3 tau).
nlohmann::json production_chute(int np, double t_equil, double t_sample, const std::string& tag) {
  const fs::path dir = scratch("deck_" + tag);
  const EngineRun r = run_in(
      dir, mpirun(np) + kLiggghts + " -in " + kSource + "/inputs/liggghts/chute.liggghts -log log.liggghts" +
               " -var theta 24 -var kn 200000 -var en 0.9 -var et 0.9 -var Lx 10 -var Lz 5 -var H 20 -var exclude 5"
               " -var block_tau 3 -var dt_fraction 50 -var calibrated no -var u_surface -1 -var t_equil " +
               std::to_string(t_equil) + " -var t_sample " + std::to_string(t_sample) + " -var out chute.json");
  EXPECT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "chute.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

void expect_bagnold_chute_keys(const nlohmann::json& doc) {
  // What apps/src/cmd_chute.cpp reads from the fix bagnold/slab summary.
  for (const char* k : {"status", "phi", "ux", "gammadot", "Bxx", "Byy", "Bzz", "Bxy", "Z", "force_ratio",
                        "force_ratio_multi", "stress_ratio", "surface", "bulk", "samples", "time_sampled", "profile",
                        "P_Z"})
    EXPECT_TRUE(doc.contains(k)) << k;
  for (const char* k : {"phi", "gammadot", "Bxx", "Byy", "Bzz", "Bxy", "Z", "force_ratio"}) {
    ASSERT_TRUE(doc[k]["mean"].is_number()) << k;
    EXPECT_TRUE(std::isfinite(doc[k]["mean"].get<double>())) << k;
  }
  EXPECT_EQ(doc["profile"]["y"].size(), 28u);  // nslab = H + 8
}
}  // namespace

TEST(LiggghtsChuteDeck, QuickGeometryWritesTheSummaryBagnoldChuteReads) {
  // Shortened (10 + 12 tau, ~30 s): the deck's stages all run and the summary is complete.
  const auto doc = production_chute(1, 10, 12, "quick_short");
  expect_bagnold_chute_keys(doc);
  const double phi = doc["phi"]["mean"].get<double>();
  EXPECT_GT(phi, 0.45);
  EXPECT_LT(phi, 0.62);
  EXPECT_GT(doc["gammadot"]["mean"].get<double>(), 0.05);  // flowing at 24 deg
}

// Slow (ctest -L slow): the full quick preset on 2 ranks, 40 + 30 tau.
TEST(LiggghtsChuteDeck, DISABLED_QuickPresetTwoRanks) {
  const auto doc = production_chute(2, 40, 30, "quick_np2");
  expect_bagnold_chute_keys(doc);
  const std::string status = doc["status"].get<std::string>();
  EXPECT_TRUE(status == "steady" || status == "accelerating") << status;
  const double ratio = doc["stress_ratio"]["mean"].get<double>();
  std::printf("quick preset, 2 ranks: status %s, B_xy/B_yy = %.4f +- %.4f (tan 24 = 0.4452)\n", status.c_str(),
              ratio, doc["stress_ratio"]["err"].get<double>());
  EXPECT_NEAR(ratio, std::tan(24.0 * kPi / 180.0), 0.1);
}
