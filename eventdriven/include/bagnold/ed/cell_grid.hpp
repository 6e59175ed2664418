#pragma once
// The engine's cell grid: a box divided into n_x x n_y x n_z cells of side
// >= d, each a fixed-stride block [count, member, member, ...] of ints on
// aligned half lines (no pointer chasing; docs/ed.md, "Cells"). A block
// holds its members newest first, the order a head-inserted linked list
// would have, which fixes the order in which a prediction meets them (and so
// the event sequence, exact ties included). z is the fastest index.
//
// The grid knows cells and members only; which particle is in which cell,
// and the Lees–Edwards neighbourhood of a cell, are the engine's.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bagnold/ed/cache_line.hpp"
#include "bagnold/ed/vec3.hpp"

namespace bagnold::ed {

class CellGrid {
 public:
  // Members a prediction copies from every block without looking at the
  // count (a fixed-length, branch-free copy); the storage ends with this
  // many ints of slack so the copy of the last block stays inside it.
  static constexpr std::size_t kGather = 8;

  // The most cells of side >= 1 that fit along each edge of the box, all
  // empty, blocks of 8 ints (count + 7 members: half a line).
  void build(const Vec3& box) {
    for (int k = 0; k < 3; ++k) {
      n_[k] = std::max(1, static_cast<int>(std::floor(box[k])));
      width_[k] = box[k] / n_[k];
    }
    cells_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    allocate(8);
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
  std::size_t stride() const { return stride_; }  // ints per block (>= members + 1)
  int index(int cx, int cy, int cz) const { return (cx * n_[1] + cy) * n_[2] + cz; }
  // The cell coordinate of x along axis (clamped into the grid).
  int coordinate(int axis, double x) const {
    return std::clamp(static_cast<int>(std::floor(x / width_[axis])), 0, n_[axis] - 1);
  }

  std::int32_t* block(int cell) {
    return cache_line_aligned(data_.data()) + static_cast<std::size_t>(cell) * stride_;
  }
  const std::int32_t* block(int cell) const {
    return cache_line_aligned(data_.data()) + static_cast<std::size_t>(cell) * stride_;
  }

  // Member i at the front of the cell's block (the block grows when full:
  // rare, and deterministic).
  void insert(std::int32_t i, int cell) {
    std::int32_t* b = block(cell);
    if (static_cast<std::size_t>(b[0]) + 1 >= stride_) {
      grow();
      b = block(cell);
    }
    for (std::int32_t k = b[0]; k >= 1; --k) b[k + 1] = b[k];
    b[1] = i;
    ++b[0];
  }
  // Member i out of the cell's block, the others keeping their order.
  void remove(std::int32_t i, int cell) {
    std::int32_t* b = block(cell);
    const std::int32_t count = b[0];
    std::int32_t k = 0;
    while (k < count && b[1 + k] != i) ++k;
    for (; k + 1 < count; ++k) b[1 + k] = b[2 + k];
    if (count > 0) --b[0];
  }

 private:
  // Over-allocated by a line (so the blocks start on a 64-byte boundary and
  // a block of 8 ints never straddles two lines) and by kGather ints.
  void allocate(std::size_t stride) {
    stride_ = stride;
    data_.assign(cells_ * stride_ + 16 + kGather, 0);
  }
  void grow() {
    const std::size_t old_stride = stride_;
    std::vector<std::int32_t> old;
    old.swap(data_);
    const std::int32_t* from = cache_line_aligned(old.data());
    allocate(2 * old_stride);
    for (std::size_t c = 0; c < cells_; ++c)
      std::copy(from + c * old_stride, from + (c + 1) * old_stride, block(static_cast<int>(c)));
  }

  std::vector<std::int32_t> data_;
  std::size_t stride_ = 0, cells_ = 0;
  int n_[3] = {0, 0, 0};
  Vec3 width_;
  std::vector<Wrapped> wrap_[3];
};

}  // namespace bagnold::ed
