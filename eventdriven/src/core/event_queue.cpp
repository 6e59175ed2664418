#include "bagnold/ed/core/event_queue.hpp"

#include "bagnold/ed/core/cache_line.hpp"
#include "bagnold/ed/error.hpp"

namespace bagnold::ed {

std::size_t LinearScanQueue::top() const {
  std::size_t best = 0;
  for (std::size_t s = 1; s < times_.size(); ++s)
    if (times_[s] < times_[best]) best = s;  // strict: the lowest index wins ties
  return best;
}

void TournamentTreeQueue::reset(std::size_t slots) {
  if (slots > std::size_t(0xffffffffu) - kGroup) throw InvalidInput("event queue: more than 2^32 slots");
  slots_ = slots;
  const std::size_t groups = (slots + kGroup - 1) / kGroup;
  leaves_ = 1;
  while (leaves_ < groups) leaves_ *= 2;
  const std::size_t n = leaves_ * kGroup;  // padding slots stay kNever and lose every tie (higher index)
  storage_.assign(n + kCacheLine / sizeof(double), kNever);
  times_ = cache_line_aligned(storage_.data());
  nodes_.assign(2 * leaves_, Node{kNever, 0});
  for (std::size_t g = 0; g < leaves_; ++g) nodes_[leaves_ + g] = Node{kNever, static_cast<std::uint32_t>(g * kGroup)};
  for (std::size_t node = leaves_ - 1; node >= 1; --node) {
    const Node& a = nodes_[2 * node];
    const Node& b = nodes_[2 * node + 1];
    nodes_[node] = earlier(b, a) ? b : a;
  }
}

std::unique_ptr<EventQueue> make_event_queue(QueueKind kind) {
  switch (kind) {
    case QueueKind::linear_scan: return std::make_unique<LinearScanQueue>();
    case QueueKind::tournament_tree: break;
  }
  return std::make_unique<TournamentTreeQueue>();
}

QueueKind parse_queue_kind(const std::string& name) {
  if (name == "tree") return QueueKind::tournament_tree;
  if (name == "linear") return QueueKind::linear_scan;
  throw InvalidInput("event queue '" + name + "' is not known (valid: tree|linear)");
}

}  // namespace bagnold::ed
