#include "bagnold/ed/chute_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bagnold/ed/error.hpp"
#include "bagnold/ed/boundary/frozen_base.hpp"
#include "bagnold/ed/interactions/tc_model.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {
namespace {

constexpr double kPi = 3.14159265358979323846;
using schema::format_number;

}  // namespace

void check_chute_config(const ChuteConfig& c) {
  check_restitution(c.restitution.en, c.restitution.et);
  if (!(c.theta >= 0.0 && c.theta < 90.0))
    throw InvalidInput("theta = " + format_number(c.theta) + " deg is outside the valid range 0 <= theta < 90");
  if (!(c.g > 0.0 && std::isfinite(c.g)))
    throw InvalidInput("g = " + format_number(c.g) + " is outside the valid range g > 0");
  if (!(c.tc >= 0.0 && std::isfinite(c.tc)))
    throw InvalidInput("TC duration = " + format_number(c.tc) + " is outside the valid range >= 0");
  // Cells of side >= d; >= 3 along each periodic side, so that no pair is
  // seen through two images.
  const char* axis[3] = {"L_x", "height", "L_z"};
  for (int k = 0; k < 3; ++k)
    if (!(c.box[k] >= 3.0 && c.box[k] <= 1e6))
      throw InvalidInput(std::string("chute box ") + axis[k] + " = " + format_number(c.box[k]) +
                         " d is outside the valid range 3 <= " + axis[k] + " <= 1e6 d");
  // Every cell is a list allocated with the grid: a cap as the sheared
  // engine's, far above any chute (the paper's has ~1e4 cells).
  const double cells = std::floor(c.box.x) * std::floor(c.box.y) * std::floor(c.box.z);
  if (cells > double(std::uint64_t(1) << 27))
    throw InvalidInput("chute box " + format_number(c.box.x) + " x " + format_number(c.box.y) + " x " +
                       format_number(c.box.z) + " d needs " + format_number(cells) +
                       " cells of side >= d (valid: at most 2^27 = 134217728)");
  if (!std::isfinite(c.floor_y)) throw InvalidInput("floor y = " + format_number(c.floor_y) + " is not finite");
}

std::vector<Vec3> cut_base(const std::vector<Vec3>& settled, double cut) {
  std::vector<Vec3> base;
  for (const auto& r : settled)
    if (r.y < cut) base.push_back(r);
  return base;
}

ChuteEngine::ChuteEngine(const ChuteConfig& config, const std::vector<ChuteSphere>& spheres) : config_(config) {
  check_chute_config(config_);
  const std::size_t n = spheres.size();
  if (n > (std::size_t(1) << 31)) throw InvalidInput("chute: " + std::to_string(n) + " spheres is above 2^31");
  set_geometry();
  hot_.assign(n, Hot{});
  w_.resize(n);
  last_.assign(n, -kNever);
  rapid_.assign(n, 0);
  cc_.resize(n);
  ev_.assign(n, Pending{});
  image_.assign(n, {0, 0});
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = spheres[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(s.r[k]) || !std::isfinite(s.v[k]) || !std::isfinite(s.w[k]))
        throw InvalidInput("chute: sphere " + std::to_string(i) + " has a non-finite position, velocity or spin");
    Vec3 r = s.r;
    for (int k : {0, 2}) {
      r[k] -= config_.box[k] * std::floor(r[k] / config_.box[k]);
      if (r[k] >= config_.box[k]) r[k] -= config_.box[k];
    }
    hot_[i].r = r;
    hot_[i].frozen = s.frozen ? 1 : 0;
    hot_[i].v = s.frozen ? Vec3{} : s.v;
    w_[i] = s.frozen ? Vec3{} : s.w;
    if (!s.frozen) ++flowing_;
  }
  if (flowing_ == 0) throw InvalidInput("chute: no flowing sphere (all " + std::to_string(n) + " are frozen)");
  build_grid();
  queue_.reset(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!hot_[i].frozen) predict(i);
}

void ChuteEngine::set_geometry() {
  const double th = config_.theta * kPi / 180.0;
  gravity_.a = {config_.g * std::sin(th), -config_.g * std::cos(th), 0.0};
  walls_ = {config_.box, config_.floor, config_.floor_y};
}

void ChuteEngine::build_grid() {
  for (int k = 0; k < 3; ++k) {
    n_[k] = std::max(1, static_cast<int>(std::floor(config_.box[k])));
    width_[k] = config_.box[k] / n_[k];
  }
  cells_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], {});
  place_.assign(size(), 0);
  for (std::size_t i = 0; i < size(); ++i) {
    for (int k = 0; k < 3; ++k) cc_[i][k] = coordinate(k, hot_[i].r[k]);
    cell_insert(i);
  }
}

int ChuteEngine::coordinate(int axis, double x) const {
  return std::clamp(static_cast<int>(std::floor(x / width_[axis])), 0, n_[axis] - 1);
}

void ChuteEngine::cell_insert(std::size_t i) {
  auto& members = cells_[static_cast<std::size_t>(cell_index(cc_[i][0], cc_[i][1], cc_[i][2]))];
  place_[i] = static_cast<std::uint32_t>(members.size());
  members.push_back(static_cast<std::uint32_t>(i));
}

void ChuteEngine::cell_remove(std::size_t i) {
  auto& members = cells_[static_cast<std::size_t>(cell_index(cc_[i][0], cc_[i][1], cc_[i][2]))];
  const std::uint32_t at = place_[i];
  members[at] = members.back();
  place_[members[at]] = at;
  members.pop_back();
}

void ChuteEngine::advance(std::size_t i) {
  const double dt = now_ - hot_[i].t;
  hot_[i].r = gravity_.position(hot_[i].r, hot_[i].v, dt);
  hot_[i].v = gravity_.velocity(hot_[i].v, dt);
  hot_[i].t = now_;
}

double ChuteEngine::energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (hot_[i].frozen) continue;
    Vec3 r = position(i);
    r.x += static_cast<double>(image_[i][0]) * config_.box.x;
    r.z += static_cast<double>(image_[i][1]) * config_.box.z;
    e += 0.5 * norm2(velocity(i)) + 0.5 * kMomentOfInertia * norm2(w_[i]) - dot(gravity_.a, r);
  }
  return e;
}

void ChuteEngine::predict(std::size_t i) {
  // i is at now_.
  const Vec3 ri = hot_[i].r, vi = hot_[i].v;
  const Vec3& a = gravity_.a;
  double best = kNever;
  Pending ev;
  for (int k = 0; k < 3; ++k) {
    const double lo = cc_[i][k] * width_[k], hi = lo + width_[k];
    const bool has_lo = k != 1 || cc_[i][1] > 0, has_hi = k != 1 || cc_[i][1] + 1 < n_[1];
    bool upper = false;
    const double dt = exit_time(ri[k], vi[k], a[k], lo, hi, has_lo, has_hi, upper);
    if (dt < best) {
      best = dt;
      ev.kind = EventKind::cell_crossing;
      ev.face = static_cast<std::int8_t>(2 * k + (upper ? 1 : 0));
    }
  }
  if (const double dt = walls_.floor_time(ri.y, vi.y, a.y); dt < best) {
    best = dt;
    ev.kind = EventKind::wall;
  }
  for (int dy = -1; dy <= 1; ++dy) {
    const int ry = cc_[i][1] + dy;
    if (ry < 0 || ry >= n_[1]) continue;
    for (int dz = -1; dz <= 1; ++dz) {
      int rz = cc_[i][2] + dz;
      double sz = 0.0;
      if (rz < 0) rz += n_[2], sz = -config_.box.z;
      if (rz >= n_[2]) rz -= n_[2], sz = config_.box.z;
      for (int dx = -1; dx <= 1; ++dx) {
        int rx = cc_[i][0] + dx;
        double sx = 0.0;
        if (rx < 0) rx += n_[0], sx = -config_.box.x;
        if (rx >= n_[0]) rx -= n_[0], sx = config_.box.x;
        for (const std::uint32_t j : cells_[static_cast<std::size_t>(cell_index(rx, ry, rz))]) {
          if (j == i) continue;
          Vec3 rj, vj;
          state_at(j, now_, rj, vj);
          const Vec3 dr{ri.x - rj.x - sx, ri.y - rj.y, ri.z - rj.z - sz};
          double dt;
          if (hot_[j].frozen) {
            dt = frozen_contact_time(dr, vi, a, best);
          } else {
            const Vec3 dv = vi - vj;
            const double b = dot(dr, dv);
            if (b >= 0.0) continue;
            const double c = norm2(dr) - 1.0;
            if (c <= 0.0) {
              dt = 0.0;
            } else {
              if (c >= -2.0 * b * best) continue;
              const double disc = b * b - norm2(dv) * c;
              if (disc <= 0.0) continue;
              dt = c / (-b + std::sqrt(disc));
            }
          }
          if (dt < best) {
            best = dt;
            ev.kind = EventKind::collision;
            ev.partner = j;
            ev.partner_count = hot_[j].count;
          }
        }
      }
    }
  }
  ev_[i] = ev;
  queue_.update_inline(i, now_ + best);
}

void ChuteEngine::process_collision(std::size_t i) {
  const std::size_t j = ev_[i].partner;
  const bool base = hot_[j].frozen != 0;
  if (!base && hot_[j].count != ev_[i].partner_count) {  // j has collided since: re-predict
    ++stale_;
    advance(i);
    predict(i);
    return;
  }
  advance(i);
  if (!base) advance(j);
  Vec3 dr = hot_[i].r - hot_[j].r;
  walls_.minimum_image(dr);
  const double r = norm(dr);
  const Vec3 n = dr * (1.0 / r);
  note_contact(r);
  const TcModel tc_model{config_.tc};
  const bool tc = tc_model.elastic(now_, last_[i], last_collision(j));
  if (tc) ++tc_collisions_;
  const Restitution e = tc_model.restitution(config_.restitution, tc);
  Vec3 J;
  double energy_loss;
  if (base) {
    J = frozen_impulse(n, e, hot_[i].v, w_[i]);
    const Vec3 dw = spin_change(n, J);
    energy_loss = 0.5 * (norm2(hot_[i].v) - norm2(hot_[i].v + J)) +
                  0.5 * kMomentOfInertia * (norm2(w_[i]) - norm2(w_[i] + dw));
    hot_[i].v += J;
    w_[i] += dw;
    after_collision(i);
    ++base_collisions_;
  } else {
    const Vec3 dv = hot_[i].v - hot_[j].v;
    energy_loss = collide_pair(n, e, dv, hot_[i].v, w_[i], hot_[j].v, w_[j], J);
    after_collision(i);
    after_collision(j);
  }
  ++collisions_;
  if (observed()) notify({now_, i, j, dr, n, J, energy_loss, tc});
  predict(i);
  if (!base) predict(j);
}

void ChuteEngine::process_crossing(std::size_t i) {
  advance(i);
  const int axis = ev_[i].face / 2;
  const bool upper = ev_[i].face % 2 != 0;
  cell_remove(i);
  auto& c = cc_[i][axis];
  c += upper ? 1 : -1;
  if (axis != 1) {
    const int im = axis == 0 ? 0 : 1;
    if (c == n_[axis]) {
      c = 0;
      hot_[i].r[axis] -= config_.box[axis];
      ++image_[i][im];
    } else if (c < 0) {
      c = n_[axis] - 1;
      hot_[i].r[axis] += config_.box[axis];
      --image_[i][im];
    }
  }
  cell_insert(i);
  ++crossings_;
  predict(i);
}

void ChuteEngine::process_floor(std::size_t i) {
  advance(i);
  const TcModel tc_model{config_.tc};
  const Restitution e = tc_model.restitution(config_.restitution, tc_model.elastic(now_, last_[i], -kNever));
  ChuteWalls::reflect(hot_[i].v, e.en);
  last_[i] = now_;
  ++hot_[i].count;  // its partners' predictions are stale
  ++floor_events_;
  predict(i);
}

ValidationReport ChuteEngine::validate_state(double overlap_tol, bool check_predictions) const {
  ValidationReport rep;
  const std::size_t n = size();
  auto problem = [&](const std::string& s) { rep.problem(s); };
  std::vector<int> seen(n, 0);
  for (std::size_t c = 0; c < cells_.size(); ++c)
    for (std::size_t k = 0; k < cells_[c].size(); ++k) {
      const std::size_t j = cells_[c][k];
      if (j >= n) {
        problem("cell " + std::to_string(c) + " holds an invalid sphere");
        continue;
      }
      ++seen[j];
      if (place_[j] != k || static_cast<std::size_t>(cell_index(cc_[j][0], cc_[j][1], cc_[j][2])) != c)
        problem("sphere " + std::to_string(j) + " is not where its cell list says it is");
    }
  for (std::size_t i = 0; i < n; ++i) {
    if (seen[i] != 1) problem("sphere " + std::to_string(i) + " is in " + std::to_string(seen[i]) + " cells");
    const Vec3 r = position(i), v = velocity(i);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(r[k]) || !std::isfinite(v[k]) || !std::isfinite(w_[i][k]))
        problem("sphere " + std::to_string(i) + " has a non-finite state");
      const double lo = cc_[i][k] * width_[k], hi = lo + width_[k], slack = 1e-9 * std::max(1.0, config_.box[k]);
      const bool bottom = k == 1 && cc_[i][1] == 0, top = k == 1 && cc_[i][1] + 1 == n_[1];
      if ((!bottom && r[k] < lo - slack) || (!top && r[k] > hi + slack))
        problem("sphere " + std::to_string(i) + " is outside its cell along axis " + std::to_string(k) + " (" +
                format_number(r[k]) + " not in [" + format_number(lo) + ", " + format_number(hi) + "])");
    }
    if (!hot_[i].frozen) {
      if (!(queue_.time(i) >= now_))
        problem("sphere " + std::to_string(i) + " has an event in the past or at no time (t = " +
                format_number(queue_.time(i)) + ")");
      if (hot_[i].t > now_) problem("sphere " + std::to_string(i) + " lives in the future");
      if (config_.floor && r.y < config_.floor_y - 1e-9) problem("sphere " + std::to_string(i) + " is below the floor");
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (hot_[i].frozen && hot_[j].frozen) continue;
      Vec3 ri, vi, rj, vj;
      state_at(i, now_, ri, vi);
      state_at(j, now_, rj, vj);
      Vec3 dr = ri - rj;
      walls_.minimum_image(dr);
      rep.pair_distance(norm(dr), overlap_tol);
      if (!check_predictions) continue;
      double t;
      if (hot_[i].frozen || hot_[j].frozen) {
        const std::size_t f = hot_[i].frozen ? j : i;  // the flowing one
        const Vec3 d = hot_[i].frozen ? Vec3{} - dr : dr;
        const double horizon = queue_.time(f) - now_;
        t = now_ + frozen_contact_time(d, hot_[i].frozen ? vj : vi, gravity_.a, horizon);
        if (t < queue_.time(f) - 1e-9 * (1.0 + std::abs(t)))
          problem("spheres " + std::to_string(i) + "," + std::to_string(j) + " meet at t = " + format_number(t) +
                  " before the flowing one's pending event (" + format_number(queue_.time(f)) + ")");
        continue;
      }
      rep.pair_meets_no_earlier(i, j, dr, vi - vj, now_, std::min(queue_.time(i), queue_.time(j)));
    }
  rep.close_overlaps();
  return rep;
}

}  // namespace bagnold::ed
