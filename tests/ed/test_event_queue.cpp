// Every event queue implementation against the reference linear scan
// (shared/STYLE.md): same top slot after every update, ties included.
#include <gtest/gtest.h>

#include "bagnold/ed/core/event_queue.hpp"
#include "bagnold/ed/initial_state.hpp"

namespace ed = bagnold::ed;

TEST(EventQueue, TournamentTreeMatchesLinearScan) {
  for (std::size_t slots : {1u, 2u, 3u, 7u, 9u, 33u, 500u, 1025u, 8200u}) {
    ed::LinearScanQueue ref;
    auto tree = ed::make_event_queue(ed::QueueKind::tournament_tree);
    ref.reset(slots);
    tree->reset(slots);
    ed::Random rng(slots);
    for (int op = 0; op < 20000; ++op) {
      const auto s = static_cast<std::size_t>(rng.uniform() * static_cast<double>(slots));
      // Few distinct values so that ties are frequent; sometimes "never".
      const double u = rng.uniform();
      const double t = u < 0.05 ? ed::kNever : std::floor(rng.uniform() * 20.0);
      ref.update(s, t);
      tree->update(s, t);
      ASSERT_EQ(tree->top(), ref.top()) << "slots " << slots << " op " << op;
      ASSERT_EQ(tree->time(tree->top()), ref.time(ref.top()));
    }
  }
}

TEST(EventQueue, FreshQueueIsAllNever) {
  auto tree = ed::make_event_queue(ed::QueueKind::tournament_tree);
  tree->reset(5);
  EXPECT_EQ(tree->top(), 0u);
  EXPECT_EQ(tree->time(0), ed::kNever);
  tree->update(3, 1.0);
  EXPECT_EQ(tree->top(), 3u);
  tree->update(3, ed::kNever);
  EXPECT_EQ(tree->top(), 0u);
}

TEST(EventQueue, UnknownKindIsAnError) {
  EXPECT_THROW(ed::parse_queue_kind("calendar"), ed::InvalidInput);
}
