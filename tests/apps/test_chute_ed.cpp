// The ED chute's measurement (apps/src/chute_ed_measure.hpp) against the
// momentum balance of the chute, slab by slab (shared/SPEC.md, "ED chute"):
//   sigma_yy(y) = -cos(theta) * (weight per area above y)             always,
//   -sigma_xy(y) = int_y^inf rho (g sin(theta) - du_x/dt) dy'          always,
// which in a steady flow is sigma_xy = tan(theta) sigma_yy. The collisional
// parts come from the impulses alone, so this tests them independently of
// any other code. Tolerances: 4 block errors of each slab's difference
// (20 bulk slabs: a false alarm is < 1e-3), plus the propagated error of the
// fitted acceleration. Also: a resumed ED chute is bitwise the uninterrupted
// one, and a region at rest stops the run with its numbers.
#include <gtest/gtest.h>
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bagnold/diagnostics/slab.hpp"
#include "bagnold/ed/checkpoint_file.hpp"
#include "bagnold/schema/estimate.hpp"
#include "chute_ed.hpp"
#include "chute_run.hpp"
#include "cli_support.hpp"
#include "de_launch.hpp"

namespace bagnold::apps {
namespace {

constexpr double kPi = 3.14159265358979323846;

EdChuteConfig quick(double theta) {
  EdChuteConfig c;
  c.geometry = {10, 5, 20};
  c.exclude = 5;
  c.theta = theta;
  c.tc = 1.5717e-4;  // t_c of k_n = 2e8
  c.t_equil = 30;
  c.t_sample = 72;
  c.block_tau = 3;
  c.seed = 11;
  return c;
}

// Least-squares slope of values against 0, 1, 2, ... and its standard error.
void slope(const std::vector<double>& v, double& b, double& err) {
  const double n = static_cast<double>(v.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double x = static_cast<double>(k);
    sx += x, sy += v[k], sxx += x * x, sxy += x * v[k];
  }
  const double d = n * sxx - sx * sx;
  b = (n * sxy - sx * sy) / d;
  const double a = (sy - b * sx) / n;
  double ss = 0;
  for (std::size_t k = 0; k < v.size(); ++k) ss += std::pow(v[k] - a - b * static_cast<double>(k), 2);
  err = std::sqrt(ss / (n - 2) * n / d);
}

TEST(EdChuteForceBalance, StressesCarryTheWeightSlabBySlab) {
  const EdChuteConfig c = quick(23);
  EdChute run(c);
  while (run.advance(5.0)) {
  }
  ASSERT_EQ(run.failure(), schema::Status::running) << run.reason();
  const auto& grid = run.measurement().grid();
  const auto state = run.measurement().averager().state();
  const std::size_t nb = state.block_fields.size(), ns = grid.slabs;
  ASSERT_GE(nb, 20u);
  const double w = grid.width(), th = c.theta * kPi / 180.0, block_tau = c.block_tau;
  auto field = [&](std::size_t b, std::size_t s) {
    return diagnostics::SlabFields::unflatten(&state.block_fields[b][s * diagnostics::SlabFields::kValues]);
  };
  // The acceleration of each slab's mean velocity, from its block means.
  std::vector<double> accel(ns), accel_err(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    std::vector<double> u;
    for (std::size_t b = 0; b < nb; ++b) u.push_back(field(b, s).u[0]);
    slope(u, accel[s], accel_err[s]);
    accel[s] /= block_tau;
    accel_err[s] /= block_tau;
    if (!std::isfinite(accel[s])) accel[s] = accel_err[s] = 0;
  }
  // Per block: each bulk slab's difference, and the bulk's ratios
  // sum sigma / sum expected (pooled over the slabs: the sharper test).
  std::vector<std::vector<double>> dy(ns), dx(ns);
  std::vector<double> ry, rx;
  double accel_ratio_err = 0;
  int tested = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    double syy = 0, wy = 0, sxy = 0, wx = 0, wx_err = 0;
    for (std::size_t s = 0; s < ns; ++s) {
      const double y = grid.center(s);
      if (!(y > c.geometry.base_cut + c.exclude && y < c.geometry.base_cut + c.geometry.H - c.exclude)) continue;
      if (b == 0) ++tested;
      double above = 0, above_x = 0, above_x_err = 0;  // per area, above the slab centre (half its own slab)
      for (std::size_t k = s; k < ns; ++k) {
        const double part = (k == s ? 0.5 : 1.0) * field(b, k).density * w;
        above += part;
        above_x += part * (std::sin(th) - accel[k]);
        above_x_err += part * accel_err[k];
      }
      const auto f = field(b, s);
      const double pyy = f.p_kin[1] + f.p_con[1], pxy = f.p_kin[3] + f.p_con[3];
      dy[s].push_back(pyy - std::cos(th) * above);
      dx[s].push_back(-pxy - above_x);
      syy += pyy, wy += std::cos(th) * above, sxy += -pxy, wx += above_x, wx_err += above_x_err;
    }
    ry.push_back(syy / wy);
    rx.push_back(sxy / wx);
    accel_ratio_err = wx_err / wx;
  }
  for (std::size_t s = 0; s < ns; ++s) {
    if (dy[s].empty()) continue;
    const auto ey = schema::block_estimate(dy[s]), ex = schema::block_estimate(dx[s]);
    EXPECT_LT(std::fabs(ey.mean), 4 * ey.error) << "sigma_yy - weight at y = " << grid.center(s) << ": " << ey.mean
                                                << " +- " << ey.error;
    EXPECT_LT(std::fabs(ex.mean), 4 * ex.error + 4 * accel_ratio_err * std::fabs(ex.mean))
        << "-sigma_xy - (g sin - du/dt) mass at y = " << grid.center(s) << ": " << ex.mean << " +- " << ex.error;
  }
  const auto ey = schema::block_estimate(ry), ex = schema::block_estimate(rx);
  EXPECT_LT(std::fabs(ey.mean - 1), 4 * ey.error) << "bulk sigma_yy / weight = " << ey.mean << " +- " << ey.error;
  EXPECT_LT(std::fabs(ex.mean - 1), 4 * std::hypot(ex.error, accel_ratio_err))
      << "bulk -sigma_xy / (g sin - du/dt) mass = " << ex.mean << " +- " << ex.error << " (acceleration "
      << accel_ratio_err << ")";
  // The sharpness this run has: an error of 3 % (sigma_yy) or 4 % (sigma_xy)
  // in the stress must show (measured: scaling the collisional part by 1.04
  // moves the bulk sigma_yy ratio by 5 of its errors).
  EXPECT_LT(4 * ey.error, 0.03);
  EXPECT_LT(4 * std::hypot(ex.error, accel_ratio_err), 0.045);
  EXPECT_EQ(tested, 10);
  std::printf("bulk sigma_yy/weight %.5f +- %.5f, -sigma_xy/(g sin - du/dt) mass %.5f +- %.5f (acceleration %.5f)\n",
              ey.mean, ey.error, ex.mean, ex.error, accel_ratio_err);
}

// A small chute at 24 deg whose measurement starts at t = 4 (6 x 4 d, 10 d high).
EdChuteConfig small_chute() {
  EdChuteConfig c = quick(24);
  c.geometry = {6, 4, 10};
  c.exclude = 3;
  c.t_equil = 4;
  c.t_sample = 12;
  return c;
}

TEST(EdChute, ResumedRunIsBitwiseTheUninterruptedOne) {
  const EdChuteConfig c = small_chute();
  const std::string path = (std::filesystem::temp_directory_path() / "bagnold_test_edchute.ckpt").string();
  EdChute a(c);
  a.advance(6.0);  // into the measurement
  a.save_checkpoint(path);
  while (a.advance(5.0)) {
  }
  auto b = EdChute::resume(path, c);
  while (b->advance(5.0)) {
  }
  EXPECT_EQ(a.json(), b->json());
  EXPECT_EQ(a.engine().collisions(), b->engine().collisions());
  EdChuteConfig other = c;
  other.theta = 23;
  EXPECT_THROW(EdChute::resume(path, other), ed::CheckpointError);
  std::remove(path.c_str());
}

// The sample numbers of a checkpoint's measurement are checked as they are
// read: a first sample after the last made json() compute last - first in
// long long and overflow (found by fuzz_ed_chute_checkpoint under UBSan;
// corpus/ed_chute_checkpoint/finding-ubsan-sample-numbers).
TEST(EdChute, InconsistentSampleNumbersAreRefused) {
  const EdChuteConfig c = small_chute();
  const std::string path = (std::filesystem::temp_directory_path() / "bagnold_test_edchute_samples.ckpt").string();
  EdChute a(c);
  a.advance(6.0);
  a.save_checkpoint(path);
  std::uint32_t version = 0;
  std::string payload = ed::read_checkpoint_file(path, EdChute::checkpoint_kind(), version);
  // The payload ends with the measurement's first, last and count.
  const long long first = 4000000000000000000LL, last = -4000000000000000000LL;
  std::memcpy(payload.data() + payload.size() - 24, &first, 8);
  std::memcpy(payload.data() + payload.size() - 16, &last, 8);
  ed::write_checkpoint_file(path, EdChute::checkpoint_kind(), payload);
  try {
    EdChute::resume(path, c);
    FAIL() << "a first sample after the last was accepted";
  } catch (const ed::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("sample numbers first 4000000000000000000, last -4000000000000000000 of"),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace bagnold::apps

namespace bagnold::apps {
namespace {

// Below the angle of repose the layer comes to rest, and under the TC model
// a sphere at rest on others collides every ~t_c: the run stops with status
// failed and the rate in its reason instead of stalling.
TEST(EdChute, ALayerAtRestStopsWithItsCollisionRate) {
  EdChuteConfig c;
  c.geometry = {6, 4, 8};
  c.exclude = 2;
  c.theta = 5;
  c.tc = 1e-3;
  c.t_equil = 40;
  c.t_sample = 12;
  c.u_surface = 0;
  c.max_collision_rate = 500;
  EdChute run(c);
  while (run.advance(5.0)) {
  }
  EXPECT_EQ(run.failure(), schema::Status::failed);
  EXPECT_NE(run.reason().find("the collision rate exploded"), std::string::npos) << run.reason();
  EXPECT_NE(run.reason().find("limit 500"), std::string::npos) << run.reason();
  EXPECT_LT(run.time(), c.t_equil);
}


// A DE chute started from an ED chute's checkpoint (--ed-state-in): the data
// file the DE decks read holds the checkpoint's spheres, the frozen base as
// type 2 and the flowing spheres as type 1 in the checkpoint's order, with
// their positions, velocities and spins to the last digit (17 significant),
// in the box of its geometry; a checkpoint of another angle or geometry is
// refused, naming the value.
TEST(EdChute, CheckpointSpheresBecomeTheDeStateDataFile) {
  namespace fs = std::filesystem;
  const EdChuteConfig c = small_chute();
  const fs::path dir = fs::temp_directory_path() / ("bagnold_test_edstate_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "ed.ckpt").string();
  EdChute a(c);
  a.advance(6.0);
  a.save_checkpoint(path);
  const auto s = EdChute::spheres_in(path);
  ASSERT_EQ(s.spheres.size(), a.engine().size());

  chute::ChuteOptions o;
  o.theta = c.theta;
  o.en = c.restitution.en;
  o.et = c.restitution.et;
  o.ed_state_in = path;
  o.preset = "small";
  chute::ChutePlan plan;
  plan.preset = {c.geometry.Lx, c.geometry.Lz, c.geometry.H, c.exclude, 0, 12, 3, 0};
  plan.from_state = plan.from_ed_state = true;
  chute::check_ed_state_matches(o, plan);
  const RunDir run((dir / "run").string(), true, "x");
  chute::write_state_data(o, plan, run);

  std::ifstream in(dir / "run" / "state.data");
  std::string line;
  std::size_t atoms = 0;
  double xhi = 0, zhi = 0;
  while (std::getline(in, line) && line != "Atoms") {
    if (line.find(" atoms") != std::string::npos) atoms = std::stoul(line);
    if (line.find("xlo xhi") != std::string::npos) std::sscanf(line.c_str(), "%*f %lf", &xhi);
    if (line.find("zlo zhi") != std::string::npos) std::sscanf(line.c_str(), "%*f %lf", &zhi);
  }
  ASSERT_EQ(atoms, s.spheres.size());
  EXPECT_EQ(xhi, c.geometry.Lx);
  EXPECT_EQ(zhi, c.geometry.Lz);
  // Base first, then the flowing spheres, each group in the checkpoint's order.
  std::vector<const ed::ChuteSphere*> order;
  for (bool frozen : {true, false})
    for (const auto& sp : s.spheres)
      if (sp.frozen == frozen) order.push_back(&sp);
  std::getline(in, line);  // blank
  for (std::size_t k = 0; k < atoms; ++k) {
    std::getline(in, line);
    std::size_t id = 0;
    int type = 0;
    double diameter = 0, density = 0, x = 0, y = 0, z = 0;
    std::sscanf(line.c_str(), "%zu %d %lf %lf %lf %lf %lf", &id, &type, &diameter, &density, &x, &y, &z);
    ASSERT_EQ(id, k + 1);
    EXPECT_EQ(type, order[k]->frozen ? 2 : 1);
    EXPECT_EQ(diameter, 1.0);
    EXPECT_EQ(x, order[k]->r[0]);
    EXPECT_EQ(y, order[k]->r[1]);
    EXPECT_EQ(z, order[k]->r[2]);
  }
  while (std::getline(in, line) && line != "Velocities") {
  }
  std::getline(in, line);  // blank
  for (std::size_t k = 0; k < atoms; ++k) {
    std::getline(in, line);
    std::size_t id = 0;
    double v[6] = {};
    std::sscanf(line.c_str(), "%zu %lf %lf %lf %lf %lf %lf", &id, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(v[a], order[k]->v[a]) << "sphere " << id;
      EXPECT_EQ(v[3 + a], order[k]->w[a]) << "sphere " << id;
    }
  }
  chute::ChuteOptions other = o;
  other.theta = 25;
  try {
    chute::check_ed_state_matches(other, plan);
    FAIL() << "a checkpoint at 24 deg was taken for 25";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("theta = 24, not 25 of --theta"), std::string::npos) << e.what();
  }
  // Every other parameter the checkpoint fixes, each named with its flag.
  const auto refused = [&](const chute::ChuteOptions& opt, const chute::ChutePlan& pl, const std::string& message) {
    try {
      chute::check_ed_state_matches(opt, pl);
      ADD_FAILURE() << "not refused: " << message;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  chute::ChuteOptions en = o, et = o;
  en.en = 0.8;
  et.et = 0.7;
  refused(en, plan, "e_n = 0.9, not 0.8 of --en");
  refused(et, plan, "e_t = 0.9, not 0.7 of --et");
  chute::ChutePlan deeper = plan, wider = plan, thicker = plan;
  deeper.preset.H = 20;
  wider.preset.Lx = c.geometry.Lx + 2;
  thicker.preset.Lz = c.geometry.Lz + 1;
  refused(o, deeper, "H = " + fmt::format("{:g}", c.geometry.H) + ", not 20 of --preset small");
  refused(o, wider, "L_x = " + fmt::format("{:g}, not {:g}", c.geometry.Lx, c.geometry.Lx + 2));
  refused(o, thicker, "L_z = " + fmt::format("{:g}, not {:g}", c.geometry.Lz, c.geometry.Lz + 1));
  chute::ChuteOptions foreign = o;
  foreign.ed_state_in = (dir / "run" / "state.data").string();
  try {
    chute::check_ed_state_matches(foreign, plan);
    FAIL() << "a data file was taken for a checkpoint";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("expected an ED chute checkpoint"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bagnold::apps
