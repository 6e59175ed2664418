#include "bagnold/ed/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "bagnold/ed/error.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {
namespace {

int wrap_index(int c, int n) { return c < 0 ? c + n : (c >= n ? c - n : c); }

}  // namespace

void check_restitution(double en, double et) {
  if (!(en > 0.0 && en <= 1.0))
    throw InvalidInput("e_n = " + schema::format_number(en) + " is outside the valid range 0 < e_n <= 1");
  if (!(et >= -1.0 && et <= 1.0))
    throw InvalidInput("e_t = " + schema::format_number(et) + " is outside the valid range -1 <= e_t <= 1");
}

void check_config(const EngineConfig& c, std::size_t n) {
  const auto& e = c.restitution;
  if (!(e.en > 0.0 && e.en <= 1.0))
    throw InvalidInput("e_n = " + schema::format_number(e.en) + " is outside the valid range 0 < e_n <= 1");
  if (!(e.et >= -1.0 && e.et <= 1.0))
    throw InvalidInput("e_t = " + schema::format_number(e.et) + " is outside the valid range -1 <= e_t <= 1");
  if (!(c.shear >= 0.0 && std::isfinite(c.shear)))
    throw InvalidInput("shear rate = " + schema::format_number(c.shear) + " is outside the valid range >= 0");
  if (!(c.tc >= 0.0 && std::isfinite(c.tc)))
    throw InvalidInput("TC duration = " + schema::format_number(c.tc) + " is outside the valid range >= 0");
  if (n < 2) throw InvalidInput("n = " + std::to_string(n) + " particles: need at least 2");
  if (n > (std::size_t(1) << 31)) throw InvalidInput("n = " + std::to_string(n) + " is above 2^31");
  // Cells of side >= d; the neighbour search needs >= 4 cells per side so no
  // pair is seen through two images, and >= 6 in x under shear (four shifted
  // cells across the sheared boundary).
  const char* axis[3] = {"L_x", "L_y", "L_z"};
  for (int k = 0; k < 3; ++k) {
    const double minimum = (k == 0 && c.shear > 0.0) ? 6.0 : 4.0;
    if (!(c.box[k] >= minimum) || !std::isfinite(c.box[k]))
      throw InvalidInput(std::string("box side ") + axis[k] + " = " + schema::format_number(c.box[k]) +
                         " d is too small for the cell lists (valid: >= " + schema::format_number(minimum) +
                         " d); use more particles");
  }
}

std::string ValidationReport::describe() const {
  std::string s;
  for (const auto& p : problems) s += p + "; ";
  if (s.empty()) s = "ok";
  return s;
}

Engine::Engine(const EngineConfig& config, const std::vector<ParticleState>& particles)
    : config_(config), le_{config.box, config.shear} {
  check_config(config_, particles.size());
  const std::size_t n = particles.size();
  p_.resize(n);
  c_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 r = particles[i].r;
    for (int k = 0; k < 3; ++k) {
      r[k] -= config_.box[k] * std::floor(r[k] / config_.box[k]);
      if (r[k] >= config_.box[k]) r[k] -= config_.box[k];
    }
    p_[i] = {r, particles[i].v, 0.0, 0, -1};
    c_[i].w = particles[i].w;
  }
  ev_.assign(n, Pending{});
  build_cells();
  queue_ = make_event_queue(config_.queue);
  tree_ = dynamic_cast<TournamentTreeQueue*>(queue_.get());
  queue_->reset(n + 1);
  for (std::size_t i = 0; i < n; ++i) predict(i);
  schedule_phase_event();
}

void Engine::build_cells() {
  const std::size_t n = p_.size();
  for (int k = 0; k < 3; ++k) {
    nc_[k] = std::max(1, static_cast<int>(std::floor(config_.box[k])));
    cw_[k] = config_.box[k] / nc_[k];
  }
  ncells_ = static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2];
  allocate_cells(8);  // count + 7 members (half a 64-byte line); grown if a cell fills up
  for (auto& q : p_) q.cell = -1;
  for (auto& c : c_) c.cc = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k)
      c_[i].cc[k] = std::clamp(static_cast<int>(std::floor(p_[i].r[k] / cw_[k])), 0, nc_[k] - 1);
    insert_in_cell(i, cell_index(c_[i].cc[0], c_[i].cc[1], c_[i].cc[2]));
  }
}

// A cell block holds its members newest first (insertion at the front): the
// order of the head-inserted linked lists of the first version, so the event
// sequence (including exact ties and the order of advances) is unchanged,
// with contiguous members instead of a pointer chain.
void Engine::grow_cells() {
  const std::size_t old_stride = stride_;
  std::vector<std::int32_t> old;
  old.swap(cells_);
  const std::int32_t* from = aligned_cells(old);
  allocate_cells(2 * old_stride);
  for (std::size_t c = 0; c < ncells_; ++c)
    std::copy(from + c * old_stride, from + (c + 1) * old_stride, cell_block(static_cast<int>(c)));
}

void Engine::insert_in_cell(std::size_t i, int cell) {
  std::int32_t* b = cell_block(cell);
  if (static_cast<std::size_t>(b[0]) + 1 >= stride_) {
    grow_cells();
    b = cell_block(cell);
  }
  for (std::int32_t k = b[0]; k >= 1; --k) b[k + 1] = b[k];
  b[1] = static_cast<std::int32_t>(i);
  ++b[0];
  p_[i].cell = cell;
}

void Engine::remove_from_cell(std::size_t i) {
  std::int32_t* b = cell_block(p_[i].cell);
  const auto ii = static_cast<std::int32_t>(i);
  const std::int32_t count = b[0];
  std::int32_t k = 0;
  while (k < count && b[1 + k] != ii) ++k;
  for (; k + 1 < count; ++k) b[1 + k] = b[2 + k];
  if (count > 0) --b[0];
}

double Engine::lees_edwards_offset() const { return le_.offset(now_); }

Vec3 Engine::position(std::size_t i) const { return p_[i].r + p_[i].v * (now_ - p_[i].t); }

Vec3 Engine::peculiar_velocity(std::size_t i) const {
  Vec3 c = p_[i].v;
  c.x -= config_.shear * (position(i).y - 0.5 * config_.box.y);
  return c;
}

void Engine::relative(std::size_t i, std::size_t j, double t, Vec3& dr, Vec3& dv) const {
  const Particle& a = p_[i];
  const Particle& b = p_[j];
  dr = (a.r + a.v * (t - a.t)) - (b.r + b.v * (t - b.t));
  dv = a.v - b.v;
  le_.minimum_image(dr, &dv, [&] { return std::fmod(config_.shear * config_.box.y * t, config_.box.x); });
}

std::vector<Vec3> Engine::positions() const {
  std::vector<Vec3> r(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) r[i] = position(i);
  return r;
}

Vec3 Engine::minimum_image(Vec3 dr, double offset) const {
  // The same steps as relative() (one fmod for all pairs instead of one each).
  le_.minimum_image(dr, nullptr, [offset] { return offset; });
  return dr;
}

Vec3 Engine::separation(std::size_t i, std::size_t j) const {
  Vec3 dr, dv;
  relative(i, j, now_, dr, dv);
  return dr;
}

double Engine::pair_time(std::size_t i, std::size_t j) const {
  Vec3 dr, dv;
  relative(i, j, now_, dr, dv);
  const double b = dot(dr, dv);
  if (b >= 0.0) return kNever;
  const double c = norm2(dr) - 1.0;
  if (c <= 0.0) return 0.0;  // touching (round-off) and approaching
  const double v2 = norm2(dv);
  const double disc = b * b - v2 * c;
  if (disc <= 0.0) return kNever;
  return c / (-b + std::sqrt(disc));  // the stable root of v2 t^2 + 2 b t + c = 0
}

template <class F>
void Engine::for_each_neighbor(std::size_t i, F&& f) const {
  const int cx = c_[i].cc[0], cy = c_[i].cc[1], cz = c_[i].cc[2];
  const bool sheared = config_.shear != 0.0;
  const int phase = sheared ? static_cast<int>(phase_count_ % nc_[0]) : 0;
  for (int dy = -1; dy <= 1; ++dy) {
    int ny = cy + dy;
    int first_x = cx - 1, nx_count = 3;
    if (ny < 0) {
      ny += nc_[1];
      if (sheared) first_x = cx + phase - 1, nx_count = 4;  // lower image, shifted by -delta
    } else if (ny >= nc_[1]) {
      ny -= nc_[1];
      if (sheared) first_x = cx - phase - 2, nx_count = 4;  // upper image, shifted by +delta
    }
    for (int dz = -1; dz <= 1; ++dz) {
      const int nz = wrap_index(cz + dz, nc_[2]);
      for (int a = 0; a < nx_count; ++a) {
        int nx = (first_x + a) % nc_[0];
        if (nx < 0) nx += nc_[0];
        const std::int32_t* b = cell_block(cell_index(nx, ny, nz));
        for (std::int32_t k = 1; k <= b[0]; ++k)
          if (static_cast<std::size_t>(b[k]) != i) f(static_cast<std::size_t>(b[k]));
      }
    }
  }
}

double Engine::offset_for_cells() const {
  // delta(now) unwrapped by whole periods of L_x in step with the phase count,
  // so that it always lies in the phase's cell-width window [k w, (k+1) w)
  // (a plain fmod could wrap early by round-off and misplace images by L_x).
  const double unwrapped = config_.shear * config_.box.y * now_;
  return unwrapped - static_cast<double>(phase_count_ / nc_[0]) * config_.box.x;
}

// predict() in its steps, each inlined into it: the engine's hot path, where
// calls would reload what the steps share from registers (docs/performance.md,
// "Restructuring: predict in steps").
//
// The next cell-face crossing of sphere i (its earliest event unless a
// collision comes first).
[[gnu::always_inline]] inline Engine::Pending Engine::crossing_event(std::size_t i, double& best_dt) const {
  const Particle& q = p_[i];
  Pending best;
  for (int k = 0; k < 3; ++k) {
    const double v = q.v[k];
    double dt = kNever;
    if (v > 0.0)
      dt = ((c_[i].cc[k] + 1) * cw_[k] - q.r[k]) / v;
    else if (v < 0.0)
      dt = (c_[i].cc[k] * cw_[k] - q.r[k]) / v;
    if (dt < 0.0) dt = 0.0;
    if (dt < best_dt) {
      best_dt = dt;
      best.kind = EventKind::cell_crossing;
      best.face = static_cast<std::int8_t>(2 * k + (v > 0.0 ? 1 : 0));
    }
  }
  return best;
}

// The 27 cells around sphere i (30 across the sheared boundary), each with
// the explicit image shift S of its spheres (position r_j + S, velocity
// v_j + sv e_x): base = r_i - S and v_i,x - sv, so that no minimum-image
// rounding is needed per pair.
[[gnu::always_inline]] inline void Engine::visit_neighbour_cells(std::size_t i, Neighbourhood& nb) const {
  const int cx = c_[i].cc[0], cy = c_[i].cc[1], cz = c_[i].cc[2];
  const bool sheared = le_.sheared();
  const int phase = sheared ? static_cast<int>(phase_count_ % nc_[0]) : 0;
  const double delta = sheared ? offset_for_cells() : 0.0;
  const double boundary_speed = le_.boundary_speed();
  const Vec3& L = config_.box;
  const Vec3 ri = p_[i].r, vi = p_[i].v;
  nb.ncell = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    int ny = cy + dy;
    int first_x = cx - 1, nx_count = 3;
    double sy = 0.0, sx0 = 0.0, svx = 0.0;
    if (ny < 0) {
      ny += nc_[1];
      sy = -L.y;
      if (sheared) first_x = cx + phase - 1, nx_count = 4, sx0 = -delta, svx = -boundary_speed;
    } else if (ny >= nc_[1]) {
      ny -= nc_[1];
      sy = L.y;
      if (sheared) first_x = cx - phase - 2, nx_count = 4, sx0 = delta, svx = boundary_speed;
    }
    for (int dz = -1; dz <= 1; ++dz) {
      int nz = cz + dz;
      double sz = 0.0;
      if (nz < 0) nz += nc_[2], sz = -L.z;
      else if (nz >= nc_[2]) nz -= nc_[2], sz = L.z;
      const double vrelx = vi.x - svx;
      const int ncx = nc_[0];
      for (int a = 0; a < nx_count; ++a) {
        const int rx = first_x + a;
        // rx lies in [-ncx - 1, 2 ncx + 1): wrap without a division.
        int nx = rx;
        while (nx < 0) nx += ncx;
        while (nx >= ncx) nx -= ncx;
        const double sx = sx0 + static_cast<double>(rx - nx) * cw_[0];
        const int cell = nb.ncell++;
        nb.base_x[cell] = ri.x - sx;
        nb.base_y[cell] = ri.y - sy;
        nb.base_z[cell] = ri.z - sz;
        nb.vrel_x[cell] = vrelx;
        nb.blocks[cell] = cell_block(cell_index(nx, ny, nz));
        __builtin_prefetch(nb.blocks[cell]);  // all blocks requested before the first is read
      }
    }
  }
}

// The members of the visited cells into one candidate array, with the index
// of their cell; a fixed-length copy per cell, so no data-dependent branch.
// Returns the number of candidates.
[[gnu::always_inline]] inline std::size_t Engine::gather_candidates(const Neighbourhood& nb) {
  const std::size_t need = 30 * stride_ + kGather;
  if (cand_.size() < need) {
    cand_.resize(need);
    cand_cell_.resize(need);
    surv_j_.resize(need);
    surv_bb_.resize(need);
    surv_c_.resize(need);
    surv_v2_.resize(need);
  }
  std::uint32_t* cand = cand_.data();
  std::uint8_t* cand_cell = cand_cell_.data();
  std::size_t m = 0;
  for (int cell = 0; cell < nb.ncell; ++cell) {
    const std::int32_t* blk = nb.blocks[cell];
    const auto count = static_cast<std::size_t>(blk[0]);
    std::memcpy(cand + m, blk + 1, kGather * sizeof(std::uint32_t));
    std::memset(cand_cell + m, cell, kGather);
    for (std::size_t k = kGather; k < count; ++k) {  // rare: a crowded cell
      cand[m + k] = static_cast<std::uint32_t>(blk[1 + k]);
      cand_cell[m + k] = static_cast<std::uint8_t>(cell);
    }
    m += count;
  }
  return m;
}

// Branch-free over the m candidates: b = dr.dv, c = |dr|^2 - 1; keeps the
// approaching ones that the bound dt >= c/(-2b) does not already rule out
// against bound_dt (the crossing time). Everything this drops, the exact test
// (with the running best, never larger) would drop too, so the result is
// that of one exact pass. Returns the number of survivors.
[[gnu::always_inline]] inline std::size_t Engine::screen_candidates(std::size_t i, const Neighbourhood& nb, std::size_t m, double bound_dt) {
  const std::uint32_t* cand = cand_.data();
  const std::uint8_t* cand_cell = cand_cell_.data();
  // Large N: the candidates' records are scattered in memory; request them
  // all before the arithmetic so the misses overlap.
  if (p_.size() > kPrefetchAbove)
    for (std::size_t k = 0; k < m; ++k) {
      __builtin_prefetch(&p_[cand[k]]);  // one aligned line per record
    }
  const Vec3 vi = p_[i].v;
  const double now = now_;
  std::size_t ns = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t j = cand[k];
    const Particle& b = p_[j];
    const std::uint8_t cell = cand_cell[k];
    const double tau = now - b.t;
    const Vec3 dv{nb.vrel_x[cell] - b.v.x, vi.y - b.v.y, vi.z - b.v.z};
    const Vec3 dr{nb.base_x[cell] - b.r.x - b.v.x * tau, nb.base_y[cell] - b.r.y - b.v.y * tau,
                  nb.base_z[cell] - b.r.z - b.v.z * tau};
    const double bb = dot(dr, dv);
    const double c = norm2(dr) - 1.0;
    surv_j_[ns] = j;
    surv_bb_[ns] = bb;
    surv_c_[ns] = c;
    surv_v2_[ns] = norm2(dv);
    const bool keep = (j != i) & !(bb >= 0.0) & !((c > 0.0) & (c >= -2.0 * bb * bound_dt));
    ns += keep ? 1 : 0;
  }
  return ns;
}

// The exact prediction over the ns survivors, in candidate order: the
// earliest contact before best_dt (lowered to it); returns its partner, or
// `none` when no survivor collides first.
[[gnu::always_inline]] inline std::size_t Engine::nearest_collision(std::size_t ns, double& best_dt, std::size_t none) const {
  std::size_t partner = none;
  for (std::size_t k = 0; k < ns; ++k) {
    const double bb = surv_bb_[k], c = surv_c_[k];
    double dt = 0.0;
    if (c > 0.0) {
      // dt >= c / (-2 b): skip the square root when that bound already loses.
      if (c >= -2.0 * bb * best_dt) continue;
      const double disc = bb * bb - surv_v2_[k] * c;
      if (disc <= 0.0) continue;
      dt = c / (-bb + std::sqrt(disc));
    }
    if (dt < best_dt) {
      best_dt = dt;
      partner = surv_j_[k];
    }
  }
  return partner;
}

void Engine::predict(std::size_t i) {
  double best_dt = kNever;
  Pending best = crossing_event(i, best_dt);
  Neighbourhood nb;
  visit_neighbour_cells(i, nb);
  const std::size_t m = gather_candidates(nb);
  const std::size_t ns = screen_candidates(i, nb, m, best_dt);
  const std::size_t partner = nearest_collision(ns, best_dt, i);
  if (partner != i) {
    best.kind = EventKind::collision;
    best.partner = static_cast<std::uint32_t>(partner);
    best.partner_count = p_[partner].count;
  }
  best.time = now_ + best_dt;
  ev_[i] = best;
  queue_update(i, best.time);
}

void Engine::schedule_phase_event() {
  const std::size_t slot = p_.size();
  if (config_.shear == 0.0) {
    queue_update(slot, kNever);
    return;
  }
  queue_update(slot, static_cast<double>(phase_count_ + 1) * cw_[0] / (config_.shear * config_.box.y));
}

void Engine::process_phase_change() {
  ++phase_count_;
  // Every particle in the two boundary rows sees a new set of cells across the
  // boundary: re-predict them all.
  std::vector<std::size_t> boundary;
  for (int row : {0, nc_[1] - 1})
    for (int x = 0; x < nc_[0]; ++x)
      for (int z = 0; z < nc_[2]; ++z)
        for (const std::int32_t *b = cell_block(cell_index(x, row, z)), *m = b + 1; m <= b + b[0]; ++m)
          boundary.push_back(static_cast<std::size_t>(*m));
  for (std::size_t i : boundary) {
    advance(i);
    predict(i);
  }
  schedule_phase_event();
}

void Engine::process_crossing(std::size_t i) {
  advance(i);
  Particle& q = p_[i];
  const int axis = ev_[i].face / 2;
  const int dir = (ev_[i].face % 2) ? 1 : -1;
  auto& c = c_[i].cc;
  c[axis] += dir;
  const Vec3& L = config_.box;
  if (c[axis] == nc_[axis] || c[axis] < 0) {
    const double s = c[axis] < 0 ? 1.0 : -1.0;  // +1: re-enter at the top
    c[axis] = c[axis] < 0 ? nc_[axis] - 1 : 0;
    q.r[axis] += s * L[axis];
    if (axis == 1 && config_.shear != 0.0) {
      // Leaving through the top (s = -1) puts the particle into the lower
      // image frame: x -= delta, v_x -= gammadot L_y.
      boundary_px_ += le_.cross_y(q.r, q.v, s, lees_edwards_offset());
      c[0] = std::clamp(static_cast<int>(std::floor(q.r.x / cw_[0])), 0, nc_[0] - 1);
    }
  }
  remove_from_cell(i);
  insert_in_cell(i, cell_index(c[0], c[1], c[2]));
  ++crossings_;
  predict(i);
}

void Engine::process_collision(std::size_t i) {
  const std::size_t j = ev_[i].partner;
  if (p_[j].count != ev_[i].partner_count) {  // j has collided since: re-predict
    ++stale_;
    advance(i);
    predict(i);
    return;
  }
  advance(i);
  advance(j);
  Vec3 dr, dv;
  relative(i, j, now_, dr, dv);
  const double r = norm(dr);
  const Vec3 n = dr * (1.0 / r);
  if (r < 1.0 - 1e-9) {
    ++overlaps_;
    max_overlap_ = std::max(max_overlap_, 1.0 - r);
  }
  Restitution e = config_.restitution;
  bool tc = false;
  if (config_.tc > 0.0 &&
      (now_ - c_[i].last < config_.tc || now_ - c_[j].last < config_.tc)) {
    e = Restitution{1.0, -1.0};
    tc = true;
  }
  Vec3& wi = c_[i].w;
  Vec3& wj = c_[j].w;
  const Vec3 J = collision_impulse(n, e, dv, wi, wj);
  const Vec3 dw = spin_change(n, J);
  const Vec3 dv_after = dv + 2.0 * J;
  const double energy_loss =
      0.25 * (norm2(dv) - norm2(dv_after)) +
      0.5 * kMomentOfInertia * (norm2(wi) + norm2(wj) - norm2(wi + dw) - norm2(wj + dw));
  p_[i].v += J;
  p_[j].v -= J;
  wi += dw;
  wj += dw;
  for (std::size_t k : {i, j}) {
    c_[k].rapid = (now_ - c_[k].last < config_.collapse_interval) ? c_[k].rapid + 1 : 0;
    c_[k].last = now_;
    ++p_[k].count;
    if (c_[k].rapid >= config_.collapse_count && !collapsed_) {
      collapsed_ = true;
      collapse_reason_ = "inelastic collapse: particle " + std::to_string(k) + " had " +
                         std::to_string(c_[k].rapid) + " consecutive collisions less than " +
                         schema::format_number(config_.collapse_interval) + " apart at t = " + schema::format_number(now_);
    }
  }
  ++collisions_;
  if (!observers_.empty()) {
    const CollisionRecord rec{now_, i, j, dr, n, J, energy_loss, tc};
    for (auto* o : observers_) o->on_collision(rec);
  }
  predict(i);
  predict(j);
}

bool Engine::run(std::uint64_t max_collisions, double t_stop) {
  const std::size_t phase_slot = p_.size();
  while (!collapsed_ && collisions_ < max_collisions) {
    const std::size_t slot = tree_ ? tree_->top_inline() : queue_->top();
    const double t = tree_ ? tree_->time_inline(slot) : queue_->time(slot);
    if (t > t_stop) {
      if (std::isfinite(t_stop)) now_ = t_stop;
      break;
    }
    if (!std::isfinite(t)) {
      collapsed_ = true;
      collapse_reason_ = "no further event (all particles at rest?) at t = " + schema::format_number(now_);
      break;
    }
    now_ = t;
    ++events_;
    if (slot == phase_slot) {
      process_phase_change();
      continue;
    }
    switch (ev_[slot].kind) {
      case EventKind::collision: process_collision(slot); break;
      case EventKind::cell_crossing: process_crossing(slot); break;
      case EventKind::none:
        advance(slot);
        predict(slot);
        break;
    }
    if (renumber_every_ && collisions_ >= next_renumber_) {
      renumber_by_cell();
      next_renumber_ = (collisions_ / renumber_every_ + 1) * renumber_every_;
    }
  }
  return !collapsed_;
}

void Engine::set_renumber_every(std::uint64_t collisions) {
  renumber_every_ = collisions;
  next_renumber_ = collisions ? (collisions_ / collisions + 1) * collisions : 0;
}

void Engine::renumber_by_cell() {
  const std::size_t n = p_.size();
  std::vector<std::uint32_t> order, inv(n);
  order.reserve(n);
  for (std::size_t c = 0; c < ncells_; ++c) {
    const std::int32_t* b = cell_block(static_cast<int>(c));
    for (std::int32_t k = 1; k <= b[0]; ++k) order.push_back(static_cast<std::uint32_t>(b[k]));
  }
  if (order.size() != n) throw std::logic_error("renumber_by_cell: cell lists do not hold every particle");
  for (std::size_t k = 0; k < n; ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
  auto permute = [&](auto& v) {
    std::remove_reference_t<decltype(v)> out(v.size());
    for (std::size_t k = 0; k < n; ++k) out[k] = v[order[k]];
    v.swap(out);
  };
  permute(p_);
  permute(c_);
  permute(ev_);
  for (auto& e : ev_)
    if (e.kind == EventKind::collision) e.partner = inv[e.partner];
  for (std::size_t c = 0; c < ncells_; ++c) {
    std::int32_t* b = cell_block(static_cast<int>(c));
    for (std::int32_t k = 1; k <= b[0]; ++k) b[k] = static_cast<std::int32_t>(inv[static_cast<std::size_t>(b[k])]);
  }
  const double phase_time = queue_->time(n);
  queue_->reset(n + 1);
  for (std::size_t i = 0; i < n; ++i) queue_update(i, ev_[i].time);
  queue_update(n, phase_time);
}

ValidationReport Engine::validate_state(double overlap_tol, bool check_predictions) const {
  ValidationReport rep;
  const std::size_t n = p_.size();
  auto problem = [&](const std::string& s) {
    if (rep.problems.size() < 20) rep.problems.push_back(s);
  };
  // Cell lists: every particle exactly once, in the list of its cell.
  std::vector<int> seen(n, 0);
  for (std::size_t c = 0; c < ncells_; ++c) {
    const std::int32_t* b = cell_block(static_cast<int>(c));
    if (b[0] < 0 || static_cast<std::size_t>(b[0]) >= stride_) {
      problem("cell " + std::to_string(c) + " has an invalid count");
      continue;
    }
    for (std::int32_t k = 1; k <= b[0]; ++k) {
      const std::int32_t j = b[k];
      if (j < 0 || static_cast<std::size_t>(j) >= n) {
        problem("cell " + std::to_string(c) + " lists an invalid particle");
        continue;
      }
      if (seen[j]++) problem("particle " + std::to_string(j) + " listed twice");
      if (p_[j].cell != static_cast<int>(c)) problem("particle " + std::to_string(j) + " in the wrong cell list");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (seen[i] != 1) problem("particle " + std::to_string(i) + " is in " + std::to_string(seen[i]) + " cell lists");
    const Vec3 r = position(i);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(r[k]) || !std::isfinite(p_[i].v[k]) || !std::isfinite(c_[i].w[k]))
        problem("particle " + std::to_string(i) + " has a non-finite state");
      const double lo = c_[i].cc[k] * cw_[k], hi = lo + cw_[k], slack = 1e-9 * config_.box[k];
      if (r[k] < lo - slack || r[k] > hi + slack)
        problem("particle " + std::to_string(i) + " is outside its cell along axis " + std::to_string(k) +
                " (" + schema::format_number(r[k]) + " not in [" + schema::format_number(lo) + ", " + schema::format_number(hi) + "])");
    }
    if (cell_index(c_[i].cc[0], c_[i].cc[1], c_[i].cc[2]) != p_[i].cell)
      problem("particle " + std::to_string(i) + " cell index inconsistent");
    if (queue_->time(i) != ev_[i].time) problem("queue time of particle " + std::to_string(i) + " differs from its event");
    if (ev_[i].time < now_) problem("particle " + std::to_string(i) + " has an event in the past");
    if (p_[i].t > now_) problem("particle " + std::to_string(i) + " lives in the future");
  }
  if (!check_predictions) {  // overlaps only, through the cell lists: O(N)
    for (std::size_t i = 0; i < n; ++i)
      for_each_neighbor(i, [&](std::size_t j) {
        if (j < i) return;
        const double r = norm(separation(i, j));
        if (r < 1.0 - overlap_tol) {
          ++rep.overlaps;
          rep.max_overlap = std::max(rep.max_overlap, 1.0 - r);
        }
      });
    if (rep.overlaps) problem(std::to_string(rep.overlaps) + " overlapping pairs, max overlap " + schema::format_number(rep.max_overlap));
    return rep;
  }
  // Overlaps and the prediction invariant over all pairs, independent of the
  // cell lists (O(N^2): for tests).
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Vec3 dr, dv;
      relative(i, j, now_, dr, dv);
      const double r2 = norm2(dr);
      const double r = std::sqrt(r2);
      if (r < 1.0 - overlap_tol) {
        ++rep.overlaps;
        rep.max_overlap = std::max(rep.max_overlap, 1.0 - r);
      }
      {
        const double b = dot(dr, dv);
        if (b >= 0.0) continue;
        const double c = r2 - 1.0, v2 = norm2(dv), disc = b * b - v2 * c;
        if (disc <= 0.0) continue;
        const double t = now_ + std::max(0.0, c / (-b + std::sqrt(disc)));
        const double earliest = std::min(ev_[i].time, ev_[j].time);
        if (t < earliest - 1e-9 * (1.0 + std::abs(t)))
          problem("pair " + std::to_string(i) + "," + std::to_string(j) + " collides at t = " + schema::format_number(t) +
                  " before either pending event (" + schema::format_number(earliest) + ")");
      }
    }
  if (rep.overlaps) problem(std::to_string(rep.overlaps) + " overlapping pairs, max overlap " + schema::format_number(rep.max_overlap));
  return rep;
}

void Engine::save(BinaryWriter& out) const {
  out.put(config_.shear);
  out.put(config_.restitution.en);
  out.put(config_.restitution.et);
  out.put(config_.tc);
  out.put(config_.box);
  out.put(static_cast<std::uint8_t>(config_.queue));
  out.put(config_.collapse_interval);
  out.put(config_.collapse_count);
  std::vector<StoredParticle> stored;
  std::vector<std::uint32_t> collision_count;
  std::vector<std::int32_t> cell;
  for (const auto& q : p_) {
    stored.push_back({q.r, q.v, q.t});
    collision_count.push_back(q.count);
    cell.push_back(q.cell);
  }
  out.put_vector(stored);
  std::vector<Vec3> spin;
  std::vector<double> last_collision;
  std::vector<std::uint32_t> rapid;
  std::vector<std::array<std::int32_t, 3>> cell_coords;
  for (const auto& c : c_) {
    spin.push_back(c.w);
    last_collision.push_back(c.last);
    rapid.push_back(c.rapid);
    cell_coords.push_back(c.cc);
  }
  out.put_vector(spin);
  out.put_vector(collision_count);
  out.put_vector(last_collision);
  out.put_vector(rapid);
  std::vector<double> ev_time;
  std::vector<std::uint32_t> ev_partner, ev_count;
  std::vector<std::uint8_t> ev_kind;
  std::vector<std::int8_t> ev_face;
  for (const auto& e : ev_) {
    ev_time.push_back(e.time);
    ev_partner.push_back(e.partner);
    ev_count.push_back(e.partner_count);
    ev_kind.push_back(static_cast<std::uint8_t>(e.kind));
    ev_face.push_back(e.face);
  }
  out.put_vector(ev_time);
  out.put_vector(ev_partner);
  out.put_vector(ev_count);
  out.put_vector(ev_kind);
  out.put_vector(ev_face);
  // Cell lists in the format of version 1 (head-inserted doubly linked
  // lists): head = first member of the block, next = the member after it.
  {
    const std::size_t n = p_.size();
    std::vector<std::int32_t> next(n, -1), prev(n, -1), head(ncells_, -1);
    for (std::size_t c = 0; c < ncells_; ++c) {
      const std::int32_t* b = cell_block(static_cast<int>(c));
      const std::int32_t count = b[0];
      if (count > 0) head[c] = b[1];
      for (std::int32_t k = 1; k <= count; ++k) {
        next[b[k]] = k < count ? b[k + 1] : -1;
        prev[b[k]] = k > 1 ? b[k - 1] : -1;
      }
    }
    out.put_vector(cell);
    out.put_vector(next);
    out.put_vector(prev);
    out.put_vector(head);
  }
  out.put_vector(cell_coords);
  out.put(now_);
  out.put(phase_count_);
  out.put(collisions_);
  out.put(events_);
  out.put(stale_);
  out.put(crossings_);
  out.put(overlaps_);
  out.put(max_overlap_);
  out.put(boundary_px_);
  out.put(static_cast<std::uint8_t>(collapsed_));
  out.put_string(collapse_reason_);
}

std::unique_ptr<Engine> Engine::load(BinaryReader& in) {
  std::unique_ptr<Engine> e(new Engine());
  auto& c = e->config_;
  c.shear = in.get<double>();
  c.restitution.en = in.get<double>();
  c.restitution.et = in.get<double>();
  c.tc = in.get<double>();
  c.box = in.get<Vec3>();
  const auto q = in.get<std::uint8_t>();
  if (q > 1) throw CheckpointError("checkpoint names an unknown event queue");
  c.queue = static_cast<QueueKind>(q);
  c.collapse_interval = in.get<double>();
  c.collapse_count = in.get<std::uint32_t>();
  constexpr std::uint64_t kMax = std::uint64_t(1) << 31;
  const auto stored = in.get_vector<StoredParticle>(kMax);
  const std::size_t n = stored.size();
  try {
    check_config(c, n);
  } catch (const InvalidInput& err) {
    throw CheckpointError(std::string("checkpoint holds invalid parameters: ") + err.what());
  }
  e->le_ = {c.box, c.shear};
  const auto spin = in.get_vector<Vec3>(kMax);
  const auto count = in.get_vector<std::uint32_t>(kMax);
  const auto last_collision = in.get_vector<double>(kMax);
  const auto rapid = in.get_vector<std::uint32_t>(kMax);
  const auto ev_time = in.get_vector<double>(kMax);
  const auto ev_partner = in.get_vector<std::uint32_t>(kMax);
  const auto ev_count = in.get_vector<std::uint32_t>(kMax);
  const auto ev_kind = in.get_vector<std::uint8_t>(kMax);
  const auto ev_face = in.get_vector<std::int8_t>(kMax);
  const auto cell_of = in.get_vector<std::int32_t>(kMax);
  const auto next = in.get_vector<std::int32_t>(kMax);
  const auto prev = in.get_vector<std::int32_t>(kMax);
  const auto head = in.get_vector<std::int32_t>(kMax);
  const auto cell_coords = in.get_vector<std::array<std::int32_t, 3>>(kMax);
  for (std::size_t s : {spin.size(), count.size(), last_collision.size(), rapid.size(),
                        ev_time.size(), ev_partner.size(), ev_count.size(), ev_kind.size(),
                        ev_face.size(), cell_of.size(), next.size(), prev.size(), cell_coords.size()})
    if (s != n) throw CheckpointError("checkpoint arrays have inconsistent lengths");
  e->p_.resize(n);
  e->c_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    e->p_[i] = {stored[i].r, stored[i].v, stored[i].t, count[i], cell_of[i]};
    e->c_[i].w = spin[i];
    e->c_[i].last = last_collision[i];
    e->c_[i].rapid = rapid[i];
    e->c_[i].cc = cell_coords[i];
  }
  for (int k = 0; k < 3; ++k) {
    e->nc_[k] = std::max(1, static_cast<int>(std::floor(c.box[k])));
    e->cw_[k] = c.box[k] / e->nc_[k];
  }
  if (head.size() != static_cast<std::size_t>(e->nc_[0]) * e->nc_[1] * e->nc_[2])
    throw CheckpointError("checkpoint cell grid does not match its box");
  e->ev_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (ev_kind[i] > 2 || ev_partner[i] >= n || ev_face[i] < 0 || ev_face[i] > 5)
      throw CheckpointError("checkpoint holds an invalid event");
    e->ev_[i] = Pending{ev_time[i], ev_partner[i], ev_count[i], static_cast<EventKind>(ev_kind[i]), ev_face[i]};
  }
  auto valid_link = [n](std::int32_t v) { return v >= -1 && v < static_cast<std::int32_t>(n); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid_link(next[i]) || !valid_link(prev[i]) || cell_of[i] < 0 ||
        cell_of[i] >= static_cast<std::int32_t>(head.size()))
      throw CheckpointError("checkpoint cell lists are corrupt");
    for (int k = 0; k < 3; ++k)
      if (e->c_[i].cc[k] < 0 || e->c_[i].cc[k] >= e->nc_[k]) throw CheckpointError("checkpoint cell lists are corrupt");
  }
  for (auto h : head)
    if (!valid_link(h)) throw CheckpointError("checkpoint cell lists are corrupt");
  // Rebuild the cell blocks from the lists (walked from the head, at most n
  // steps each; every particle exactly once, in the list of its own cell).
  e->ncells_ = head.size();
  e->allocate_cells(8);
  {
    std::vector<std::uint8_t> listed(n, 0);
    std::vector<std::int32_t> members;
    for (std::size_t cell = 0; cell < e->ncells_; ++cell) {
      members.clear();
      for (std::int32_t j = head[cell]; j >= 0; j = next[j]) {
        if (listed[j] || cell_of[j] != static_cast<std::int32_t>(cell))
          throw CheckpointError("checkpoint cell lists are corrupt");
        listed[j] = 1;
        members.push_back(j);
      }
      for (auto m = members.rbegin(); m != members.rend(); ++m)
        e->insert_in_cell(static_cast<std::size_t>(*m), static_cast<int>(cell));
    }
    for (std::size_t i = 0; i < n; ++i)
      if (!listed[i]) throw CheckpointError("checkpoint cell lists are corrupt");
  }
  e->now_ = in.get<double>();
  e->phase_count_ = in.get<std::int64_t>();
  e->collisions_ = in.get<std::uint64_t>();
  e->events_ = in.get<std::uint64_t>();
  e->stale_ = in.get<std::uint64_t>();
  e->crossings_ = in.get<std::uint64_t>();
  e->overlaps_ = in.get<std::uint64_t>();
  e->max_overlap_ = in.get<double>();
  e->boundary_px_ = in.get<double>();
  e->collapsed_ = in.get<std::uint8_t>() != 0;
  e->collapse_reason_ = in.get_string();
  e->queue_ = make_event_queue(c.queue);
  e->tree_ = dynamic_cast<TournamentTreeQueue*>(e->queue_.get());
  e->queue_->reset(n + 1);
  for (std::size_t i = 0; i < n; ++i) e->queue_->update(i, e->ev_[i].time);
  e->schedule_phase_event();
  const auto rep = e->validate_state(1e-6, false);
  if (!rep.ok()) throw CheckpointError("checkpoint state fails validation: " + rep.describe());
  return e;
}

}  // namespace bagnold::ed
