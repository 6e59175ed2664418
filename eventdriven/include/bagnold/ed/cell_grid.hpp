#pragma once
// The engine's cell grid: a box divided into n_x x n_y x n_z cells of side
// >= d that holds the spheres' hot records themselves, cell by cell. Each
// cell owns a fixed run of `capacity()` aligned 64-byte slots, its members
// in the first `count(cell)` of them, newest first (the order a
// head-inserted linked list would have, which fixes the order in which a
// prediction meets them, and so the event sequence, exact ties included).
// z is the fastest cell index.
//
// Why the records live in their cells (docs/performance.md, sixth round): a
// prediction reads the records of the ~28 spheres in the 27 cells around
// it. Stored by cell, those are the first slots of 27 runs whose addresses
// follow from the cell indices alone, so all of them can be requested at
// once; stored by sphere, the grid would first have to be read for the
// members' numbers (one more memory line per cell, and one more round trip
// before the records can be requested).
//
// The grid knows cells, records and where each sphere's record is; the
// Lees–Edwards neighbourhood of a cell is the engine's.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "bagnold/ed/vec3.hpp"

namespace bagnold::ed {

// What a prediction reads of every candidate (r, v at its own time t) and
// what the stale test reads of a partner (its collision count), with the
// sphere's number: one aligned cache line.
struct alignas(64) SphereRecord {
  Vec3 r, v;
  double t = 0.0;
  std::uint32_t count = 0;  // collisions of this sphere
  std::uint32_t id = 0;     // the sphere's number
};
static_assert(sizeof(SphereRecord) == 64, "one cache line per sphere");

class CellGrid {
 public:
  // The most cells of side >= 1 that fit along each edge of the box, all
  // empty, room for `spheres` records (4 slots per cell to start: the grid
  // grows when a cell is full).
  void build(const Vec3& box, std::size_t spheres) {
    for (int k = 0; k < 3; ++k) {
      n_[k] = std::max(1, static_cast<int>(std::floor(box[k])));
      width_[k] = box[k] / n_[k];
    }
    cells_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    count_.assign(cells_, 0);
    slot_.assign(spheres, kNone);
    shift_ = 2;
    records_.assign(cells_ << shift_, SphereRecord{});
    const int stride_of[3] = {n_[1] * n_[2], n_[2], 1};
    for (int k = 0; k < 3; ++k) {
      wrap_[k].clear();
      for (int r = -1; r <= n_[k]; ++r) {
        const int c = r < 0 ? r + n_[k] : (r >= n_[k] ? r - n_[k] : r);
        // Along x the shift is counted in cell widths (as the sheared rows
        // count theirs), along y and z it is the box length.
        const double shift = k == 0 ? static_cast<double>(r - c) * width_[0] : (r < 0 ? -box[k] : (r >= n_[k] ? box[k] : 0.0));
        wrap_[k].push_back({c * stride_of[k], shift});
      }
    }
  }

  // A neighbour coordinate r in [-1, n] along an axis, wrapped periodically:
  // its part of the cell index, and the image shift of the cell's members
  // (position r_j + shift seen from the unwrapped coordinate).
  struct Wrapped {
    int index_part;
    double shift;
  };
  const Wrapped& wrapped(int axis, int r) const { return wrap_[axis][static_cast<std::size_t>(r + 1)]; }

  int n(int axis) const { return n_[axis]; }
  double width(int axis) const { return width_[axis]; }
  std::size_t cells() const { return cells_; }
  std::size_t spheres() const { return slot_.size(); }
  int index(int cx, int cy, int cz) const { return (cx * n_[1] + cy) * n_[2] + cz; }
  // The cell coordinate of x along axis (clamped into the grid).
  int coordinate(int axis, double x) const {
    return std::clamp(static_cast<int>(std::floor(x / width_[axis])), 0, n_[axis] - 1);
  }

  // Slots per cell (a power of two); the first slot of a cell is cell << log2.
  std::size_t capacity() const { return std::size_t(1) << shift_; }
  int capacity_log2() const { return shift_; }
  int count(int cell) const { return count_[static_cast<std::size_t>(cell)]; }
  const std::uint8_t* counts() const { return count_.data(); }
  // All slots, cell by cell; the members of cell c are
  // records()[(c << capacity_log2()) + k] for k < count(c).
  SphereRecord* records() { return records_.data(); }
  const SphereRecord* records() const { return records_.data(); }
  const SphereRecord& member(int cell, int k) const { return records_[(static_cast<std::size_t>(cell) << shift_) + k]; }

  // Sphere i's record, its slot and its cell.
  SphereRecord& of(std::size_t i) { return records_[slot_[i]]; }
  const SphereRecord& of(std::size_t i) const { return records_[slot_[i]]; }
  std::uint32_t slot(std::size_t i) const { return slot_[i]; }
  int cell_of(std::size_t i) const { return static_cast<int>(slot_[i] >> shift_); }
  bool placed(std::size_t i) const { return slot_[i] != kNone; }

  // The record at the front of the cell (the members after it move one slot
  // on; the grid grows when the cell is full: rare, and deterministic).
  void insert(const SphereRecord& rec, int cell) {
    if (count_[static_cast<std::size_t>(cell)] == capacity()) grow();
    const std::size_t first = static_cast<std::size_t>(cell) << shift_;
    for (std::size_t k = first + count_[static_cast<std::size_t>(cell)]; k > first; --k) {
      records_[k] = records_[k - 1];
      slot_[records_[k].id] = static_cast<std::uint32_t>(k);
    }
    records_[first] = rec;
    slot_[rec.id] = static_cast<std::uint32_t>(first);
    ++count_[static_cast<std::size_t>(cell)];
  }
  // Sphere i's record out of its cell (the others keep their order), moved
  // to the front of `cell`.
  void move(std::size_t i, int cell) {
    const SphereRecord rec = of(i);
    remove(i);
    insert(rec, cell);
  }
  void remove(std::size_t i) {
    const std::size_t s = slot_[i];
    const std::size_t c = s >> shift_;
    const std::size_t end = (c << shift_) + count_[c];
    for (std::size_t k = s; k + 1 < end; ++k) {
      records_[k] = records_[k + 1];
      slot_[records_[k].id] = static_cast<std::uint32_t>(k);
    }
    --count_[c];
    slot_[i] = kNone;
  }

  static constexpr std::uint32_t kNone = ~std::uint32_t(0);

 private:
  // Twice the slots per cell, every member keeping its place in its cell.
  void grow() {
    if (shift_ >= 7) throw std::length_error("cell grid: more than 128 spheres in one cell");
    std::vector<SphereRecord> old(cells_ << (shift_ + 1));
    old.swap(records_);
    const int old_shift = shift_++;
    for (std::size_t c = 0; c < cells_; ++c)
      for (std::size_t k = 0; k < count_[c]; ++k) {
        const std::size_t s = (c << shift_) + k;
        records_[s] = old[(c << old_shift) + k];
        slot_[records_[s].id] = static_cast<std::uint32_t>(s);
      }
  }

  std::vector<SphereRecord> records_;
  std::vector<std::uint8_t> count_;
  std::vector<std::uint32_t> slot_;  // sphere -> slot
  std::size_t cells_ = 0;
  int shift_ = 2;
  int n_[3] = {0, 0, 0};
  Vec3 width_;
  std::vector<Wrapped> wrap_[3];
};

}  // namespace bagnold::ed
