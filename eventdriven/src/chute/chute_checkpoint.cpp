// The chute's checkpoint payload (the file's header and checksum are the
// caller's): everything the event sequence depends on, so that a resumed run
// is bitwise the uninterrupted one. load() checks every count and index
// before it allocates or trusts it, and finishes with validate_state.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bagnold/ed/chute_engine.hpp"
#include "bagnold/ed/error.hpp"

namespace bagnold::ed {
namespace {

// A pending event in the layout of the struct's bytes (format version 1),
// its two bytes of padding written as zeros so that equal states give equal files.
void put_pending(BinaryWriter& w, const PendingEvent& e) {
  static_assert(sizeof(PendingEvent) == 12, "the checkpoint layout of a pending event");
  w.put(e.partner);
  w.put(e.partner_count);
  w.put(e.kind);
  w.put(e.face);
  w.put<std::uint16_t>(0);
}

}  // namespace

void ChuteEngine::save(BinaryWriter& w) const {
  w.put(config_);
  w.put<std::uint64_t>(size());
  for (std::size_t i = 0; i < size(); ++i) {
    w.put(hot_[i].r);
    w.put(hot_[i].v);
    w.put(w_[i]);
    w.put(hot_[i].t);
    w.put(last_[i]);
    w.put(hot_[i].count);
    w.put(rapid_[i]);
    w.put(hot_[i].frozen);
    w.put(cc_[i]);
    put_pending(w, ev_[i]);
    w.put(image_[i]);
    w.put(queue_.time(i));
  }
  for (const auto& members : cells_) w.put_vector(members);
  w.put(now_);
  for (auto c : {collisions_, base_collisions_, floor_events_, events_, stale_, crossings_, tc_collisions_, overlaps_})
    w.put(c);
  w.put(max_overlap_);
  w.put<std::uint8_t>(collapsed_ ? 1 : 0);
  w.put_string(collapse_reason_);
}

std::unique_ptr<ChuteEngine> ChuteEngine::load(BinaryReader& in) {
  std::unique_ptr<ChuteEngine> e(new ChuteEngine());
  e->config_ = in.get<ChuteConfig>();
  // The parameters are stored as the struct's bytes; a bool holding any byte
  // but 0 or 1 is undefined behaviour as soon as it is read.
  unsigned char floor_byte = 0;
  std::memcpy(&floor_byte, reinterpret_cast<const unsigned char*>(&e->config_) + offsetof(ChuteConfig, floor), 1);
  if (floor_byte > 1)
    throw CheckpointError("chute parameters: the floor flag is byte " + std::to_string(floor_byte) +
                          " (valid: 0 or 1)");
  try {
    check_chute_config(e->config_);
  } catch (const InvalidInput& x) {
    throw CheckpointError(std::string("chute parameters: ") + x.what());
  }
  e->set_geometry();
  const auto n = in.get<std::uint64_t>();
  if (n == 0 || n > (std::uint64_t(1) << 31)) throw CheckpointError("implausible sphere count " + std::to_string(n));
  // Checked against the bytes there before anything is allocated: a corrupt
  // count must be refused, not turned into gigabytes of spheres.
  constexpr std::size_t kSphereBytes = 3 * sizeof(Vec3) + 3 * sizeof(double) + 2 * sizeof(std::uint32_t) +
                                       sizeof(std::uint8_t) + sizeof(std::array<std::int32_t, 3>) + sizeof(Pending) +
                                       sizeof(std::array<std::int64_t, 2>);
  if (n > in.remaining() / kSphereBytes)
    throw CheckpointError("sphere count " + std::to_string(n) + " needs more than the " +
                          std::to_string(in.remaining()) + " bytes left: checkpoint payload is truncated");
  e->hot_.resize(n);
  e->w_.resize(n);
  e->last_.resize(n);
  e->rapid_.resize(n);
  e->cc_.resize(n);
  e->ev_.resize(n);
  e->image_.resize(n);
  std::vector<double> times(n);
  for (std::size_t i = 0; i < n; ++i) {
    e->hot_[i].r = in.get<Vec3>();
    e->hot_[i].v = in.get<Vec3>();
    e->w_[i] = in.get<Vec3>();
    e->hot_[i].t = in.get<double>();
    e->last_[i] = in.get<double>();
    e->hot_[i].count = in.get<std::uint32_t>();
    e->rapid_[i] = in.get<std::uint32_t>();
    e->hot_[i].frozen = in.get<std::uint8_t>();
    e->cc_[i] = in.get<std::array<std::int32_t, 3>>();
    e->ev_[i] = in.get<Pending>();
    e->image_[i] = in.get<std::array<std::int64_t, 2>>();
    times[i] = in.get<double>();
    if (!e->hot_[i].frozen) ++e->flowing_;
    if (e->ev_[i].kind == EventKind::collision && e->ev_[i].partner >= n)
      throw CheckpointError("sphere " + std::to_string(i) + " has a pending collision with no sphere");
  }
  for (int k = 0; k < 3; ++k) {
    e->n_[k] = std::max(1, static_cast<int>(std::floor(e->config_.box[k])));
    e->width_[k] = e->config_.box[k] / e->n_[k];
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (e->cc_[i][k] < 0 || e->cc_[i][k] >= e->n_[k])
        throw CheckpointError("sphere " + std::to_string(i) + " has a cell outside the grid");
  e->cells_.resize(static_cast<std::size_t>(e->n_[0]) * e->n_[1] * e->n_[2]);
  e->place_.assign(n, 0);
  std::vector<int> seen(n, 0);
  for (std::size_t c = 0; c < e->cells_.size(); ++c) {
    e->cells_[c] = in.get_vector<std::uint32_t>(n);
    for (std::size_t k = 0; k < e->cells_[c].size(); ++k) {
      const std::uint32_t j = e->cells_[c][k];
      if (j >= n || seen[j]++ ||
          static_cast<std::size_t>(e->cell_index(e->cc_[j][0], e->cc_[j][1], e->cc_[j][2])) != c)
        throw CheckpointError("inconsistent cell lists");
      e->place_[j] = static_cast<std::uint32_t>(k);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (seen[i] != 1) throw CheckpointError("sphere " + std::to_string(i) + " is in no cell");
  e->now_ = in.get<double>();
  for (auto* c : {&e->collisions_, &e->base_collisions_, &e->floor_events_, &e->events_, &e->stale_, &e->crossings_,
                  &e->tc_collisions_, &e->overlaps_})
    *c = in.get<std::uint64_t>();
  e->max_overlap_ = in.get<double>();
  e->collapsed_ = in.get<std::uint8_t>() != 0;
  e->collapse_reason_ = in.get_string();
  if (e->flowing_ == 0) throw CheckpointError("no flowing sphere");
  e->queue_.reset(n);
  for (std::size_t i = 0; i < n; ++i) e->queue_.update_inline(i, times[i]);
  const auto rep = e->validate_state(1e-6, false);
  if (!rep.ok()) throw CheckpointError("state is inconsistent: " + rep.describe());
  return e;
}

}  // namespace bagnold::ed
