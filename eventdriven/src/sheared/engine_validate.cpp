// The sheared engine's checks: its parameters (check_config) and its
// invariants (validate_state), apart from the hot path they check. The pair
// invariant is tested with neighbour loops of their own (plain modulo
// wrapping, no tables), so a check never shares a bug with the search it checks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/error.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {
namespace {

int wrap_index(int c, int n) { return c < 0 ? c + n : (c >= n ? c - n : c); }

}  // namespace

void check_config(const EngineConfig& c, std::size_t n) {
  check_restitution(c.restitution.en, c.restitution.et);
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
  // The cell grid holds two planes of 64-byte records per cell from the
  // start: a box of more cells than this would need > 16 GiB before the
  // first event (and its sides would not fit the grid's int counts).
  constexpr double kMaxCells = double(std::uint64_t(1) << 27);
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) cells *= std::floor(c.box[k]);
  if (cells > kMaxCells)
    throw InvalidInput("box " + schema::format_number(c.box[0]) + " x " + schema::format_number(c.box[1]) + " x " +
                       schema::format_number(c.box[2]) + " d needs " + schema::format_number(cells) +
                       " cells of side >= d (valid: at most 2^27 = 134217728; fewer particles or a denser packing)");
}

// The spheres of the 27 (30) cells around i, for validate_state's pair
// invariant. Written apart from visit_neighbour_cells on purpose (plain
// modulo wrapping, no tables): the check must not share a bug with the
// neighbour search it checks.
template <class F>
void Engine::for_each_neighbor(std::size_t i, F&& f) const {
  const int cx = c_[i].cc[0], cy = c_[i].cc[1], cz = c_[i].cc[2];
  const bool sheared = config_.shear != 0.0;
  const int phase = sheared ? static_cast<int>(phase_count_ % grid_.n(0)) : 0;
  for (int dy = -1; dy <= 1; ++dy) {
    int ny = cy + dy;
    int first_x = cx - 1, nx_count = 3;
    if (ny < 0) {
      ny += grid_.n(1);
      if (sheared) first_x = cx + phase - 1, nx_count = 4;  // lower image, shifted by -delta
    } else if (ny >= grid_.n(1)) {
      ny -= grid_.n(1);
      if (sheared) first_x = cx - phase - 2, nx_count = 4;  // upper image, shifted by +delta
    }
    for (int dz = -1; dz <= 1; ++dz) {
      const int nz = wrap_index(cz + dz, grid_.n(2));
      for (int a = 0; a < nx_count; ++a) {
        int nx = (first_x + a) % grid_.n(0);
        if (nx < 0) nx += grid_.n(0);
        const int cell = grid_.index(nx, ny, nz);
        for (int k = 0; k < grid_.count(cell); ++k) {
          const std::size_t j = grid_.member(cell, k).id;
          if (j != i) f(j);
        }
      }
    }
  }
}

ValidationReport Engine::validate_state(double overlap_tol, bool check_predictions) const {
  ValidationReport rep;
  const std::size_t n = size();
  auto problem = [&](const std::string& s) { rep.problem(s); };
  // Cells: every sphere's record exactly once, in its own slot.
  std::vector<int> seen(n, 0);
  for (std::size_t c = 0; c < grid_.cells(); ++c) {
    const int cell = static_cast<int>(c);
    if (static_cast<std::size_t>(grid_.count(cell)) > grid_.capacity()) {
      problem("cell " + std::to_string(c) + " has an invalid count");
      continue;
    }
    for (int k = 0; k < grid_.count(cell); ++k) {
      const std::size_t j = grid_.member(cell, k).id;
      if (j >= n) {
        problem("cell " + std::to_string(c) + " holds an invalid particle");
        continue;
      }
      if (seen[j]++) problem("particle " + std::to_string(j) + " held twice");
      if (grid_.slot(j) != static_cast<std::size_t>(k) * grid_.cells() + c || grid_.cell_of(j) != cell)
        problem("particle " + std::to_string(j) + " is not where the grid says it is");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (seen[i] != 1 || grid_.slot(i) == CellGrid::kNone) {  // no record to check
      problem("particle " + std::to_string(i) + " is in " + std::to_string(seen[i]) + " cells");
      continue;
    }
    const Vec3 r = position(i);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(r[k]) || !std::isfinite(velocity(i)[k]) || !std::isfinite(c_[i].w[k]))
        problem("particle " + std::to_string(i) + " has a non-finite state");
      const double lo = c_[i].cc[k] * grid_.width(k), hi = lo + grid_.width(k), slack = 1e-9 * config_.box[k];
      if (r[k] < lo - slack || r[k] > hi + slack)
        problem("particle " + std::to_string(i) + " is outside its cell along axis " + std::to_string(k) +
                " (" + schema::format_number(r[k]) + " not in [" + schema::format_number(lo) + ", " + schema::format_number(hi) + "])");
    }
    if (grid_.index(c_[i].cc[0], c_[i].cc[1], c_[i].cc[2]) != grid_.cell_of(i))
      problem("particle " + std::to_string(i) + " cell index inconsistent");
    if (!(queue_->time(i) >= now_))  // NaN included (a checkpoint's times are the queue's)
      problem("particle " + std::to_string(i) + " has an event in the past or at no time (t = " +
              schema::format_number(queue_->time(i)) + ")");
    if (grid_.of(i).t > now_) problem("particle " + std::to_string(i) + " lives in the future");
  }
  if (!check_predictions) {  // overlaps only, through the cell lists: O(N)
    for (std::size_t i = 0; i < n; ++i)
      for_each_neighbor(i, [&](std::size_t j) {
        if (j >= i) rep.pair_distance(norm(separation(i, j)), overlap_tol);
      });
    rep.close_overlaps();
    return rep;
  }
  // Overlaps and the prediction invariant over all pairs, independent of the
  // cell lists (O(N^2): for tests).
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Vec3 dr, dv;
      relative(i, j, now_, dr, dv);
      rep.pair_distance(norm(dr), overlap_tol);
      rep.pair_meets_no_earlier(i, j, dr, dv, now_, std::min(queue_->time(i), queue_->time(j)));
    }
  rep.close_overlaps();
  return rep;
}

}  // namespace bagnold::ed
