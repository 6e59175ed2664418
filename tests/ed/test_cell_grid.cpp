// CellGrid against a reference model of its contract (cell_grid.hpp): each
// cell's members newest first, the order of a head-inserted linked list;
// every sphere's record findable by its number, with its contents intact
// through moves and through the grid gaining planes.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "bagnold/ed/core/cell_grid.hpp"
#include "bagnold/ed/initial_state.hpp"

namespace ed = bagnold::ed;

namespace {

ed::SphereRecord record_of(std::uint32_t id, std::uint32_t moves) {
  ed::SphereRecord r;
  r.r = {1.0 * id, 2.0 * id, 3.0 * id};
  r.v = {-1.0 * id, 0.5 * id, 0.25};
  r.t = 0.125 * id;
  r.count = moves;
  r.id = id;
  return r;
}

// The grid agrees with the model: counts, member order, slots, contents.
void expect_matches(const ed::CellGrid& g, const std::vector<std::deque<std::uint32_t>>& model,
                    const std::vector<std::uint32_t>& moves, int op) {
  for (std::size_t c = 0; c < g.cells(); ++c) {
    const int cell = static_cast<int>(c);
    ASSERT_EQ(static_cast<std::size_t>(g.count(cell)), model[c].size()) << "cell " << c << " op " << op;
    ASSERT_LE(model[c].size(), g.capacity());
    for (std::size_t k = 0; k < model[c].size(); ++k) {
      const auto id = model[c][k];
      ASSERT_EQ(g.member(cell, static_cast<int>(k)).id, id) << "cell " << c << " member " << k << " op " << op;
      ASSERT_EQ(g.cell_of(id), cell);
      ASSERT_EQ(g.slot(id), k * g.cells() + c);
      const ed::SphereRecord want = record_of(id, moves[id]);
      const ed::SphereRecord& got = g.of(id);
      ASSERT_EQ(got.r.x, want.r.x);
      ASSERT_EQ(got.v.y, want.v.y);
      ASSERT_EQ(got.t, want.t);
      ASSERT_EQ(got.count, want.count);
    }
  }
}

}  // namespace

TEST(CellGrid, MembersNewestFirstThroughMovesAndGrowth) {
  ed::CellGrid g;
  const std::size_t n = 200;
  g.build({4.5, 4.5, 4.5}, n);  // 4 x 4 x 4 cells of side 1.125
  ASSERT_EQ(g.cells(), 64u);
  ASSERT_EQ(g.capacity(), 2u);
  std::vector<std::deque<std::uint32_t>> model(g.cells());
  std::vector<std::uint32_t> moves(n, 0);
  ed::Random rng(7);
  auto random_cell = [&](bool crowd) {
    // One cell in four draws goes to cell 5, so that it crowds far beyond
    // the initial two planes.
    if (crowd && rng.uniform() < 0.25) return 5;
    return static_cast<int>(rng.uniform() * static_cast<double>(g.cells()));
  };
  for (std::uint32_t i = 0; i < n; ++i) {
    const int cell = random_cell(true);
    g.insert(record_of(i, 0), cell);
    model[static_cast<std::size_t>(cell)].push_front(i);
  }
  expect_matches(g, model, moves, -1);
  EXPECT_GE(g.capacity(), model[5].size());
  EXPECT_GT(g.capacity(), 2u);  // it did gain planes
  for (int op = 0; op < 5000; ++op) {
    const auto i = static_cast<std::uint32_t>(rng.uniform() * static_cast<double>(n));
    const int to = random_cell(op < 2500);  // crowd, then spread out again
    auto& from = model[static_cast<std::size_t>(g.cell_of(i))];
    for (auto it = from.begin(); it != from.end(); ++it)
      if (*it == i) {
        from.erase(it);
        break;
      }
    // The record's contents travel with it (the grid copies, never rebuilds).
    ++moves[i];
    g.of(i).count = moves[i];
    g.move(i, to);
    model[static_cast<std::size_t>(to)].push_front(i);
    if (op % 50 == 0 || op > 4990) expect_matches(g, model, moves, op);
  }
  expect_matches(g, model, moves, 5000);
}

TEST(CellGrid, RemoveLeavesOthersInOrder) {
  ed::CellGrid g;
  g.build({4.0, 4.0, 4.0}, 4);
  for (std::uint32_t i = 0; i < 4; ++i) g.insert(record_of(i, 0), 9);  // order 3 2 1 0
  g.remove(2);
  ASSERT_EQ(g.count(9), 3);
  EXPECT_EQ(g.member(9, 0).id, 3u);
  EXPECT_EQ(g.member(9, 1).id, 1u);
  EXPECT_EQ(g.member(9, 2).id, 0u);
  EXPECT_EQ(g.slot(2), ed::CellGrid::kNone);
  EXPECT_EQ(g.slot(0), 2 * g.cells() + 9);
}
