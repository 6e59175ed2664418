#pragma once
// The event queue: one pending time per slot (a slot is a particle, or a
// global event such as the Lees–Edwards cell-phase change). The engine stores
// the details of each slot's next event itself; the queue only orders times.
//
// Ties are broken by the lower slot index, so every implementation pops the
// same sequence for the same inputs (a test runs each against the reference,
// and bitwise-reproducible resumes depend on it).
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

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

// Complete binary tournament tree over the slots: every internal node holds
// the winning (earliest) slot of its subtree, the root the global minimum.
// update() replays one leaf-to-root path: exactly log2(N) comparisons, no
// allocation, and a contiguous array of winners that stays in cache for the
// N = 500 case (the whole tree is 8 KB).
class TournamentTreeQueue final : public EventQueue {
 public:
  void reset(std::size_t slots) override;
  void update(std::size_t slot, double t) override { update_inline(slot, t); }
  // Non-virtual, inlinable update (the engine calls it directly in its loop).
  void update_inline(std::size_t slot, double t) {
    times_[slot] = t;
    std::size_t node = (leaves_ + slot) >> 1;
    std::size_t w = slot;
    std::size_t child = leaves_ + slot;
    while (node >= 1) {
      const std::size_t sibling = winner_[child ^ 1];
      w = earlier(sibling, w) ? sibling : w;
      if (winner_[node] == w && w != slot) break;  // nothing above can change
      winner_[node] = w;
      child = node;
      node >>= 1;
    }
  }
  std::size_t top() const override { return winner_[1]; }
  double time(std::size_t slot) const override { return times_[slot]; }
  std::size_t size() const override { return slots_; }

 private:
  bool earlier(std::size_t a, std::size_t b) const {
    return times_[a] < times_[b] || (times_[a] == times_[b] && a < b);
  }
  std::size_t slots_ = 0, leaves_ = 1;
  std::vector<double> times_;        // per slot, padded to leaves_ with kNever
  std::vector<std::size_t> winner_;  // 1-based heap layout, size 2*leaves_
};

enum class QueueKind { tournament_tree, linear_scan };
std::unique_ptr<EventQueue> make_event_queue(QueueKind kind);
QueueKind parse_queue_kind(const std::string& name);  // "tree" | "linear"

}  // namespace bagnold::ed
