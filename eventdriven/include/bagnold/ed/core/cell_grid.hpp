#pragma once
// The engine's cell grid: a box divided into n_x x n_y x n_z cells of side
// >= d that holds the spheres' hot records themselves. The records are kept
// in planes: plane k holds the k-th member of every cell, cell by cell, so
// the first members of neighbouring cells are neighbouring lines in memory
// (the three cells of a z column are three consecutive lines). A cell's
// members are newest first (the order a head-inserted linked list would
// have, which fixes the order in which a prediction meets them, and so the
// event sequence, exact ties included). z is the fastest cell index.
//
// Why the records live in their cells (docs/performance.md): a
// prediction reads the records of the ~28 spheres in the 27 cells around
// it. Stored by cell, their addresses follow from the cell indices alone,
// so all of them can be requested at once; stored by sphere, the grid would
// first have to be read for the members' numbers (one more memory line per
// cell, and one more round trip before the records can be requested). Why
// planes and not a run of slots per cell: runs of a power-of-two number of
// lines put every cell's first member into the same few cache sets, and a
// cache then holds a fraction of the records it could.
//
// The grid knows cells, records and where each sphere's record is; the
// Lees–Edwards neighbourhood of a cell is the engine's.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "bagnold/ed/core/huge_pages.hpp"
#include "bagnold/ed/core/vec3.hpp"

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
  // empty, room for `spheres` records (two planes to start: the grid gains
  // a plane whenever a cell is full).
  void build(const Vec3& box, std::size_t spheres) {
    for (int k = 0; k < 3; ++k) {
      n_[k] = std::max(1, static_cast<int>(std::floor(box[k])));
      width_[k] = box[k] / n_[k];
    }
    cells_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    count_.assign(cells_, 0);
    slot_.assign(spheres, kNone);
    planes_ = 0;
    records_.clear();
    for (int k = 0; k < 2; ++k) add_plane();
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
    // y outermost, then z, then x: the order in which the engine visits the
    // neighbour cells.
    int k = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        for (int dx = -1; dx <= 1; ++dx) interior_offset_[k++] = dx * stride_of[0] + dy * stride_of[1] + dz * stride_of[2];
  }

  // A neighbour coordinate r in [-1, n] along an axis, wrapped periodically:
  // its part of the cell index, and the image shift of the cell's members
  // (position r_j + shift seen from the unwrapped coordinate).
  struct Wrapped {
    int index_part;
    double shift;
  };
  const Wrapped& wrapped(int axis, int r) const { return wrap_[axis][static_cast<std::size_t>(r + 1)]; }

  // The 27 cells around an interior cell (one with a neighbour on every
  // side inside the box), as offsets from its index, in the engine's visit
  // order (dy outermost, then dz, then dx).
  const int* interior_offsets() const { return interior_offset_; }

  int n(int axis) const { return n_[axis]; }
  double width(int axis) const { return width_[axis]; }
  std::size_t cells() const { return cells_; }
  std::size_t spheres() const { return slot_.size(); }
  int index(int cx, int cy, int cz) const { return (cx * n_[1] + cy) * n_[2] + cz; }
  // The cell coordinate of x along axis (clamped into the grid).
  int coordinate(int axis, double x) const {
    return std::clamp(static_cast<int>(std::floor(x / width_[axis])), 0, n_[axis] - 1);
  }

  // Members a cell can hold (the number of planes).
  std::size_t capacity() const { return planes_; }
  // Planes added (empty) until a cell can hold `members`; no record moves.
  void reserve(std::size_t members) {
    while (planes_ < members) add_plane();
  }
  int count(int cell) const { return count_[static_cast<std::size_t>(cell)]; }
  const std::uint8_t* counts() const { return count_.data(); }
  // All slots, plane by plane: member k of cell c is records()[k * cells() + c],
  // for k < count(c).
  SphereRecord* records() { return records_.data(); }
  const SphereRecord* records() const { return records_.data(); }
  const SphereRecord& member(int cell, int k) const { return records_[k * cells_ + static_cast<std::size_t>(cell)]; }

  // Sphere i's record, its slot and its cell.
  SphereRecord& of(std::size_t i) { return records_[slot_[i]]; }
  const SphereRecord& of(std::size_t i) const { return records_[slot_[i]]; }
  std::uint32_t slot(std::size_t i) const { return slot_[i]; }
  int cell_of(std::size_t i) const { return static_cast<int>(slot_[i] % cells_); }

  // The record at the front of the cell (the members after it move one slot
  // on; the grid gains a plane when the cell is full: rare, and
  // deterministic; no record moves then).
  void insert(const SphereRecord& rec, int cell) {
    const auto c = static_cast<std::size_t>(cell);
    if (count_[c] == planes_) add_plane();
    for (std::size_t k = count_[c]; k > 0; --k) {
      records_[k * cells_ + c] = records_[(k - 1) * cells_ + c];
      slot_[records_[k * cells_ + c].id] = static_cast<std::uint32_t>(k * cells_ + c);
    }
    records_[c] = rec;
    slot_[rec.id] = static_cast<std::uint32_t>(c);
    ++count_[c];
  }
  // Sphere i's record out of its cell (the others keep their order).
  void remove(std::size_t i) {
    const std::size_t c = slot_[i] % cells_;
    for (std::size_t k = slot_[i] / cells_; k + 1 < count_[c]; ++k) {
      records_[k * cells_ + c] = records_[(k + 1) * cells_ + c];
      slot_[records_[k * cells_ + c].id] = static_cast<std::uint32_t>(k * cells_ + c);
    }
    --count_[c];
    slot_[i] = kNone;
  }
  // Sphere i's record moved to the front of `cell`.
  void move(std::size_t i, int cell) {
    const SphereRecord rec = of(i);
    remove(i);
    insert(rec, cell);
  }

  static constexpr std::uint32_t kNone = ~std::uint32_t(0);

 private:
  void add_plane() {
    // A cell of side < 2 d holds fewer than 27 non-overlapping spheres; the
    // counts are bytes, and the slots 32-bit numbers.
    if (planes_ >= 255 || (planes_ + 1) * cells_ >= kNone)
      throw std::length_error("cell grid: too many spheres in one cell, or too many cells");
    records_.resize((planes_ + 1) * cells_);
    ++planes_;
  }

  std::vector<SphereRecord, HugePageAllocator<SphereRecord>> records_;
  std::vector<std::uint8_t> count_;
  std::vector<std::uint32_t> slot_;  // sphere -> slot (its cell is slot % cells)
  std::size_t cells_ = 0, planes_ = 0;
  int n_[3] = {0, 0, 0};
  Vec3 width_;
  std::vector<Wrapped> wrap_[3];
  int interior_offset_[27] = {};
};

}  // namespace bagnold::ed
