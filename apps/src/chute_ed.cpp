#include "chute_ed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "bagnold/ed/checkpoint_file.hpp"
#include "bagnold/ed/error.hpp"
#include "cli_support.hpp"

namespace bagnold::apps {
namespace {

constexpr ed::CheckpointKind kChuteCheckpoint{{'B', 'G', 'N', 'L', 'D', 'E', 'C', 'H'}, "bagnold ED chute checkpoint", 1};

// The run's parameters as a checkpoint keeps them, to refuse a resume with
// others: every number but the seed, in one order for writing and reading.
std::array<double*, 16> numbers_of(EdChuteConfig& c) {
  return {&c.geometry.Lx, &c.geometry.Lz, &c.geometry.H, &c.geometry.base_cut, &c.geometry.phi_insert,
          &c.exclude, &c.theta, &c.restitution.en, &c.restitution.et, &c.tc, &c.t_equil, &c.t_sample,
          &c.block_tau, &c.sample_every, &c.u_surface, &c.max_collision_rate};
}

void put_config(ed::BinaryWriter& w, EdChuteConfig c) {
  for (const double* v : numbers_of(c)) w.put(*v);
  w.put(c.seed);
}

EdChuteConfig get_config(ed::BinaryReader& r) {
  EdChuteConfig c;
  for (double* v : numbers_of(c)) *v = r.get<double>();
  c.seed = r.get<std::uint64_t>();
  return c;
}

ed::ChuteConfig engine_config(const EdChuteConfig& c, double height) {
  ed::ChuteConfig e;
  e.theta = c.theta;
  e.restitution = c.restitution;
  e.tc = c.tc;
  e.box = {c.geometry.Lx, height, c.geometry.Lz};
  return e;
}

}  // namespace

void check_ed_chute(const EdChuteConfig& c) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw UsageError(what);
  };
  // The angle, e_n, e_t and t_c >= 0 as the engine checks them (before the
  // start is built); the rest is the run's.
  try {
    ed::check_chute_config(engine_config(c, 3.0));
  } catch (const ed::InvalidInput& e) {
    throw UsageError(e.what());
  }
  check(c.tc <= 1, fmt::format("--tc {:g}: expected 0 <= t_c <= 1 tau (0: no TC model)", c.tc));
  check(c.sample_every > 0 && c.sample_every <= c.block_tau,
        fmt::format("sample interval {:g}: expected 0 < interval <= the block length {:g} tau", c.sample_every,
                    c.block_tau));
  check(c.t_equil >= 0 && c.t_equil <= 1e5, fmt::format("--t-equil {:g}: expected 0 <= t_equil <= 1e5 tau", c.t_equil));
  check(c.t_sample >= 4 * c.block_tau && c.t_sample <= 1e5,
        fmt::format("--t-sample {:g}: expected {:g} <= t_sample <= 1e5 tau (at least 4 blocks of {:g} tau)",
                    c.t_sample, 4 * c.block_tau, c.block_tau));
  check(2 * c.exclude < c.geometry.H,
        fmt::format("exclude {:g}: the bulk is empty for H = {:g} (need 2 exclude < H)", c.exclude, c.geometry.H));
  check(c.max_collision_rate > 0, fmt::format("collision-rate limit {:g}: expected > 0", c.max_collision_rate));
}

EdChute::EdChute(const EdChuteConfig& c) : config_(c) {
  check_ed_chute(c);
  ed::ChuteStartConfig sc;
  sc.geometry = c.geometry;
  sc.theta = c.theta;
  sc.u_surface = c.u_surface;
  sc.seed = c.seed;
  const ed::ChuteStart start = ed::chute_start(sc);
  engine_ = std::make_unique<ed::ChuteEngine>(engine_config(c, start.height), start.spheres);
  t0_ = engine_->time();
  start_collisions_ = start.settle_collisions;
  attach();
}

EdChute::EdChute(const EdChuteConfig& c, const std::vector<ed::ChuteSphere>& spheres) : config_(c) {
  check_ed_chute(c);
  double top = 0.0;
  for (const auto& s : spheres) top = std::max(top, s.r.y);
  engine_ = std::make_unique<ed::ChuteEngine>(engine_config(c, std::max(top + 3.0, 3.0)), spheres);
  t0_ = engine_->time();
  attach();
}

ChuteMeasureConfig EdChute::measure_config() const {
  const auto& g = config_.geometry;
  ChuteMeasureConfig m;
  // The DE deck's slabs: one d wide from the base cut to H + 8 above it.
  m.y_lo = g.base_cut;
  m.slabs = static_cast<std::size_t>(std::llround(g.H + 8));
  m.y_hi = g.base_cut + static_cast<double>(m.slabs);
  m.bulk = {g.base_cut + config_.exclude, g.base_cut + g.H - config_.exclude};
  m.area = g.Lx * g.Lz;
  m.sample_every = config_.sample_every;
  m.block_samples = static_cast<std::size_t>(std::max(1.0, std::round(config_.block_tau / config_.sample_every)));
  m.tc = config_.tc;
  return m;
}

void EdChute::attach() {
  measure_ = std::make_unique<ChuteMeasurement>(measure_config(), *engine_);
  rate_window_start_ = engine_->time();
  rate_window_collisions_ = engine_->collisions();
}

double EdChute::time() const { return engine_->time() - t0_; }

bool write_dump_frame(std::FILE* out, const ed::ChuteEngine& engine, double time, long long step) {
  const ed::ChuteConfig& c = engine.config();
  const std::size_t n = engine.size();
  double top = c.box.y;
  for (std::size_t i = 0; i < n; ++i) top = std::max(top, engine.position(i).y + 0.5);
  int ok = std::fprintf(out, "ITEM: TIME\n%.16g\nITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\n", time, step, n);
  ok = ok >= 0 ? std::fprintf(out, "ITEM: BOX BOUNDS pp fm pp\n%-1.16e %-1.16e\n%-1.16e %-1.16e\n%-1.16e %-1.16e\n", 0.0,
                              c.box.x, c.floor_y, top, 0.0, c.box.z)
               : ok;
  ok = ok >= 0 ? std::fprintf(out, "ITEM: ATOMS id type x y z vx vy vz radius\n") : ok;
  auto wrap = [](double x, double l) { return x - l * std::floor(x / l); };
  for (std::size_t i = 0; i < n && ok >= 0; ++i) {
    const ed::Vec3 r = engine.position(i), v = engine.velocity(i);
    ok = std::fprintf(out, "%zu %d %g %g %g %g %g %g %g \n", i + 1, engine.frozen(i) ? 2 : 1, wrap(r.x, c.box.x), r.y,
                      wrap(r.z, c.box.z), v.x, v.y, v.z, 0.5);
  }
  return ok >= 0;
}

bool EdChute::advance(double dt) {
  if (finished_) return false;
  const double measure_start = t0_ + config_.t_equil;
  const auto samples = static_cast<long long>(std::llround(config_.t_sample / config_.sample_every));
  const double target = engine_->time() + dt;
  auto run_to = [&](double t) {
    if (!engine_->run(~std::uint64_t(0), t)) {
      failure_ = schema::Status::collapsed;
      reason_ = engine_->collapse_reason();
      finished_ = true;
      return false;
    }
    // The event-rate guard, over windows of one tau.
    if (engine_->time() - rate_window_start_ >= 1.0) {
      const double rate = static_cast<double>(engine_->collisions() - rate_window_collisions_) /
                          (static_cast<double>(engine_->flowing()) * (engine_->time() - rate_window_start_));
      if (rate > config_.max_collision_rate) {
        failure_ = schema::Status::failed;
        reason_ = fmt::format(
            "the collision rate exploded: {:.4g} collisions per flowing sphere per tau over t = {:.4g}..{:.4g} tau "
            "(limit {:g}): a region at rest collides every ~t_c = {:g} tau under the TC model",
            rate, rate_window_start_ - t0_, engine_->time() - t0_, config_.max_collision_rate, config_.tc);
        finished_ = true;
        return false;
      }
      rate_window_start_ = engine_->time();
      rate_window_collisions_ = engine_->collisions();
    }
    return true;
  };
  if (!measuring_) {
    // Equilibration in steps of at most a tau (the rate guard's window).
    while (engine_->time() < std::min(target, measure_start)) {
      if (!run_to(std::min({target, measure_start, engine_->time() + 1.0}))) return false;
    }
    if (engine_->time() < measure_start) return true;
    measuring_ = true;
    engine_->add_observer(measure_.get());
    measure_->start(engine_->time());
  }
  while (static_cast<long long>(measure_->samples()) < samples) {
    const double next = measure_start + static_cast<double>(measure_->samples() + 1) * config_.sample_every;
    // Stopping between samples leaves the trajectory as it is (the engine is lazy): a caller's time
    // (a checkpoint, a dump frame) is reached exactly.
    if (next > target) return target <= engine_->time() || run_to(target);
    if (!run_to(next)) return false;
    measure_->sample();
  }
  finished_ = true;
  // Hard spheres never overlap: a collision found overlapping beyond
  // round-off means a contact was missed, and the run is not one of hard
  // spheres.
  if (engine_->max_overlap_at_contact() > kMaxOverlap) {
    failure_ = schema::Status::failed;
    reason_ = fmt::format("{} collisions found the spheres overlapping, the deepest by {:.3g} d (limit {:g}): a "
                          "contact was missed, so this is not a run of hard spheres",
                          engine_->overlaps_at_contact(), engine_->max_overlap_at_contact(), kMaxOverlap);
  }
  return false;
}

void EdChute::save_checkpoint(const std::string& path) const {
  ed::BinaryWriter w;
  put_config(w, config_);
  w.put(t0_);
  w.put<std::uint8_t>(measuring_ ? 1 : 0);
  w.put(rate_window_start_);
  w.put(rate_window_collisions_);
  w.put(start_collisions_);
  engine_->save(w);
  measure_->save(w);
  ed::write_checkpoint_file(path, kChuteCheckpoint, w.bytes());
}

const ed::CheckpointKind& EdChute::checkpoint_kind() { return kChuteCheckpoint; }

std::unique_ptr<EdChute> EdChute::continue_from(const std::string& path, const EdChuteConfig& next) {
  check_ed_chute(next);
  std::uint32_t version = 0;
  const std::string payload = ed::read_checkpoint_file(path, kChuteCheckpoint, version);
  ed::BinaryReader r(payload);
  std::unique_ptr<EdChute> run(new EdChute());
  try {
    EdChuteConfig saved = get_config(r);
    saved.t_equil = next.t_equil;
    saved.t_sample = next.t_sample;
    ed::BinaryWriter a, b;
    put_config(a, saved);
    put_config(b, next);
    if (a.bytes() != b.bytes())
      throw ed::CheckpointError("it holds a chute of other parameters (theta, e_n, e_t, t_c, geometry or seed)");
    r.get<double>();         // the saved run's flow start
    r.get<std::uint8_t>();   // and its stage
    r.get<double>();         // rate window start
    r.get<std::uint64_t>();  // rate window collisions
    run->start_collisions_ = r.get<std::uint64_t>();
    run->engine_ = ed::ChuteEngine::load(r);
    // The saved measurement is read past, not kept: this run measures afresh
    // (its slabs and blocks are next's, checked equal above).
    run->config_ = next;
    ChuteMeasurement(run->measure_config(), *run->engine_).load(r);
    if (!r.at_end()) throw ed::CheckpointError("trailing data");
  } catch (const ed::CheckpointError& e) {
    throw ed::CheckpointError("checkpoint '" + path + "': " + e.what());
  }
  run->t0_ = run->engine_->time();
  run->attach();
  return run;
}

EdChute::Spheres EdChute::spheres_in(const std::string& path) {
  std::uint32_t version = 0;
  const std::string payload = ed::read_checkpoint_file(path, kChuteCheckpoint, version);
  ed::BinaryReader r(payload);
  Spheres out;
  try {
    out.config = get_config(r);
    r.get<double>();         // flow start
    r.get<std::uint8_t>();   // stage
    r.get<double>();         // rate window start
    r.get<std::uint64_t>();  // rate window collisions
    r.get<std::uint64_t>();  // collisions at the start
    const auto engine = ed::ChuteEngine::load(r);
    out.time = engine->time();
    for (std::size_t i = 0; i < engine->size(); ++i)
      out.spheres.push_back({engine->position(i), engine->velocity(i), engine->spin(i), engine->frozen(i)});
  } catch (const ed::CheckpointError& e) {
    throw ed::CheckpointError("checkpoint '" + path + "': " + e.what());
  }
  return out;
}

std::unique_ptr<EdChute> EdChute::resume(const std::string& path, const EdChuteConfig& expected) {
  std::uint32_t version = 0;
  const std::string payload = ed::read_checkpoint_file(path, kChuteCheckpoint, version);
  ed::BinaryReader r(payload);
  std::unique_ptr<EdChute> run(new EdChute());
  try {
    run->config_ = get_config(r);
    ed::BinaryWriter a, b;
    put_config(a, run->config_);
    put_config(b, expected);
    if (a.bytes() != b.bytes())
      throw ed::CheckpointError("it holds a chute of other parameters (theta, e_n, e_t, t_c, geometry, lengths or seed)");
    run->t0_ = r.get<double>();
    run->measuring_ = r.get<std::uint8_t>() != 0;
    run->rate_window_start_ = r.get<double>();
    run->rate_window_collisions_ = r.get<std::uint64_t>();
    run->start_collisions_ = r.get<std::uint64_t>();
    run->engine_ = ed::ChuteEngine::load(r);
    run->measure_ = std::make_unique<ChuteMeasurement>(run->measure_config(), *run->engine_);
    run->measure_->load(r);
    if (!r.at_end()) throw ed::CheckpointError("trailing data");
  } catch (const ed::CheckpointError& e) {
    throw ed::CheckpointError("checkpoint '" + path + "': " + e.what());
  }
  if (run->measuring_) run->engine_->add_observer(run->measure_.get());
  return run;
}

}  // namespace bagnold::apps
