// The engine's checkpoint: its whole state in the binary layout of format
// version 1 (docs/ed.md), independent of the in-memory
// layout — particles as StoredParticle, the cells' members as the
// head-inserted linked lists of that version — so a layout change never breaks a
// checkpoint. load() checks every index and finishes with validate_state.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {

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
  for (std::size_t i = 0; i < size(); ++i) {
    const Particle& q = grid_.of(i);
    stored.push_back({q.r, q.v, q.t});
    collision_count.push_back(q.count);
    cell.push_back(grid_.cell_of(i));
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
  for (std::size_t i = 0; i < size(); ++i) {
    const Pending& e = c_[i].ev;
    ev_time.push_back(queue_->time(i));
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
  // lists): head = first member of the cell, next = the member after it.
  {
    const std::size_t n = size();
    std::vector<std::int32_t> next(n, -1), prev(n, -1), head(grid_.cells(), -1);
    for (std::size_t c = 0; c < grid_.cells(); ++c) {
      const int members = grid_.count(static_cast<int>(c));
      auto id = [&](int k) { return static_cast<std::int32_t>(grid_.member(static_cast<int>(c), k).id); };
      if (members > 0) head[c] = id(0);
      for (int k = 0; k < members; ++k) {
        next[id(k)] = k + 1 < members ? id(k + 1) : -1;
        prev[id(k)] = k > 0 ? id(k - 1) : -1;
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
  e->set_wide_vectors(true);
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
  e->c_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    e->c_[i].w = spin[i];
    e->c_[i].last = last_collision[i];
    e->c_[i].rapid = rapid[i];
    e->c_[i].cc = cell_coords[i];
  }
  // The grid is allocated for the box only once the stored heads (read from
  // bytes that are there) say it has that many cells.
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) cells *= std::floor(c.box[k]);
  if (static_cast<double>(head.size()) != cells)
    throw CheckpointError("checkpoint cell grid does not match its box");
  e->grid_.build(c.box, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (ev_kind[i] > 2 || ev_partner[i] >= n || ev_face[i] < 0 || ev_face[i] > 5)
      throw CheckpointError("checkpoint holds an invalid event");
    e->c_[i].ev = Pending{ev_partner[i], ev_count[i], static_cast<EventKind>(ev_kind[i]), ev_face[i]};
  }
  auto valid_link = [n](std::int32_t v) { return v >= -1 && v < static_cast<std::int32_t>(n); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid_link(next[i]) || !valid_link(prev[i]) || cell_of[i] < 0 ||
        cell_of[i] >= static_cast<std::int32_t>(head.size()))
      throw CheckpointError("checkpoint cell lists are corrupt");
    for (int k = 0; k < 3; ++k)
      if (e->c_[i].cc[k] < 0 || e->c_[i].cc[k] >= e->grid_.n(k)) throw CheckpointError("checkpoint cell lists are corrupt");
  }
  for (auto h : head)
    if (!valid_link(h)) throw CheckpointError("checkpoint cell lists are corrupt");
  // Rebuild the cell blocks from the lists (walked from the head, at most n
  // steps each; every particle exactly once, in the list of its own cell).
  {
    std::vector<std::uint8_t> listed(n, 0);
    std::vector<std::int32_t> members;
    for (std::size_t cell = 0; cell < e->grid_.cells(); ++cell) {
      members.clear();
      for (std::int32_t j = head[cell]; j >= 0; j = next[j]) {
        if (listed[j] || cell_of[j] != static_cast<std::int32_t>(cell))
          throw CheckpointError("checkpoint cell lists are corrupt");
        listed[j] = 1;
        members.push_back(j);
      }
      for (auto m = members.rbegin(); m != members.rend(); ++m) {
        const auto j = static_cast<std::size_t>(*m);
        Particle rec;
        rec.r = stored[j].r;
        rec.v = stored[j].v;
        rec.t = stored[j].t;
        rec.count = count[j];
        rec.id = static_cast<std::uint32_t>(j);
        try {
          e->grid_.insert(rec, static_cast<int>(cell));
        } catch (const std::length_error& err) {
          throw CheckpointError(std::string("checkpoint cell lists are corrupt (") + err.what() + ")");
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      if (!listed[i]) throw CheckpointError("checkpoint cell lists are corrupt");
  }
  e->now_ = in.get<double>();
  e->phase_count_ = in.get<std::int64_t>();
  if (!(e->now_ >= 0.0 && std::isfinite(e->now_)))
    throw CheckpointError("checkpoint time " + schema::format_number(e->now_) + " is not a time >= 0");
  // The Lees-Edwards phase advances once per cell width of boundary shift:
  // its count is what the time implies (+-1 for an event due at the saved
  // instant), and 0 without shear.
  const double phases = c.shear > 0.0 ? std::floor(e->now_ * c.shear * c.box.y / e->grid_.width(0)) : 0.0;
  if (!(std::fabs(static_cast<double>(e->phase_count_) - phases) <= 1.0) || e->phase_count_ < 0)
    throw CheckpointError("checkpoint Lees-Edwards phase count " + std::to_string(e->phase_count_) +
                          " does not match its time " + schema::format_number(e->now_) + " (expected " +
                          schema::format_number(phases) + ")");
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
  for (std::size_t i = 0; i < n; ++i) e->queue_->update(i, ev_time[i]);
  e->schedule_phase_event();
  const auto rep = e->validate_state(1e-6, false);
  if (!rep.ok()) throw CheckpointError("checkpoint state fails validation: " + rep.describe());
  return e;
}

}  // namespace bagnold::ed
