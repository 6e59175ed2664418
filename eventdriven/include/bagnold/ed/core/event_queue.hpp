#pragma once
// The event queue: one pending time per slot (a slot is a particle, or a
// global event such as the Lees–Edwards cell-phase change). The engine stores
// the details of each slot's next event itself; the queue only orders times.
//
// Ties are broken by the lower slot index, so every implementation pops the
// same sequence for the same inputs (a test runs each against the reference,
// and bitwise-reproducible resumes depend on it).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/ed/core/huge_pages.hpp"
#include "bagnold/ed/core/select.hpp"

namespace bagnold::ed {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

class EventQueue {
 public:
  virtual ~EventQueue() = default;
  // All slots start at kNever.
  virtual void reset(std::size_t slots) = 0;
  virtual void update(std::size_t slot, double time) = 0;
  // The slot with the earliest time (lowest index among equal times).
  virtual std::size_t top() const = 0;
  virtual double time(std::size_t slot) const = 0;
  virtual std::size_t size() const = 0;
};

// Reference implementation: a linear scan. O(N) per top(); obviously correct.
class LinearScanQueue final : public EventQueue {
 public:
  void reset(std::size_t slots) override { times_.assign(slots, kNever); }
  void update(std::size_t slot, double t) override { times_[slot] = t; }
  std::size_t top() const override;
  double time(std::size_t slot) const override { return times_[slot]; }
  std::size_t size() const override { return times_.size(); }

 private:
  std::vector<double> times_;
};

// Tournament tree over groups of 8 slots. The slots' times lie in one
// array, a group of 8 in one aligned 64-byte line; a complete binary tree over
// the groups holds in every node the winning (earliest) (time, slot) of its
// subtree, the root the global minimum. update() rescans the slot's group
// (the line it has just written) and replays one group-to-root path: log2(N/8)
// levels, no allocation. Grouping by 8 makes the tree 8x smaller than one
// over the slots (1 MB instead of 8 MB of nodes at N = 131072), so more of it
// stays in cache (docs/performance.md, the L2 misses per collision).
class TournamentTreeQueue final : public EventQueue {
 public:
  static constexpr std::size_t kGroup = 8;  // slots per leaf: one line of times
  void reset(std::size_t slots) override;
  void update(std::size_t slot, double t) override { update_inline(slot, t); }
  // Non-virtual, inlinable update (the engine calls it directly in its loop).
  // Each node holds its winner's time next to the slot, so a level costs one
  // memory line (the sibling shares the child's line).
  void update_inline(std::size_t slot, double t) {
    times_[slot] = t;
    const std::size_t base = slot & ~(kGroup - 1);
    const double* g = times_ + base;
    std::size_t best = 0;
    double best_t = g[0];
    for (std::size_t k = 1; k < kGroup; ++k) {  // strict: the lowest slot wins ties
      // Selects, not a branch: which slot of a group is earliest is unpredictable.
      const bool lt = g[k] < best_t;
      best = select(lt, k, best);
      best_t = std::min(best_t, g[k]);  // lt ? g[k] : best_t, as minsd
    }
    Node w{best_t, static_cast<std::uint32_t>(base + best)};
    std::size_t child = leaves_ + slot / kGroup;
    // An unchanged winner that is not the updated slot has its old time: nothing above can change.
    if (nodes_[child].slot == w.slot && w.slot != slot) return;
    nodes_[child] = w;
    std::size_t node = child >> 1;
    while (node >= 1) {
      const Node sibling = nodes_[child ^ 1];
      const bool take = earlier(sibling, w);
      w.time = select(take, sibling.time, w.time);
      w.slot = select(take, sibling.slot, w.slot);
      if (nodes_[node].slot == w.slot && w.slot != slot) break;
      nodes_[node] = w;
      child = node;
      node >>= 1;
    }
  }
  std::size_t top() const override { return nodes_[1].slot; }
  std::size_t top_inline() const { return nodes_[1].slot; }
  double time(std::size_t slot) const override { return times_[slot]; }
  double time_inline(std::size_t slot) const { return times_[slot]; }
  std::size_t size() const override { return slots_; }

 private:
  struct Node {
    double time;
    std::uint32_t slot;
  };
  // Earlier time first; ties to the lower slot (as the linear scan).
  // Non-short-circuit operators: one flag, no branch.
  static bool earlier(const Node& a, const Node& b) {
    return (a.time < b.time) | ((a.time == b.time) & (a.slot < b.slot));
  }
  std::size_t slots_ = 0, leaves_ = 1;  // leaves_: groups, rounded up to a power of 2
  std::vector<Node, HugePageAllocator<Node>> nodes_;  // 1-based heap layout, size 2*leaves_; group g at leaves_ + g
  std::vector<double, HugePageAllocator<double>> storage_;  // the times, over-allocated for alignment
  double* times_ = nullptr;              // 64-byte aligned view of storage_, leaves_ * kGroup slots
};

enum class QueueKind { tournament_tree, linear_scan };
std::unique_ptr<EventQueue> make_event_queue(QueueKind kind);
QueueKind parse_queue_kind(const std::string& name);  // "tree" | "linear"

}  // namespace bagnold::ed
