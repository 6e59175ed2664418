#pragma once
// The one event loop of the event-driven engines, and the state and
// accessors they all have: the time, the event counts, the collapse flag and
// its reason, the observers, a sphere's position, velocity, spin and its
// separation from another.
//
// An engine is EventEngine<Model> over its own class (the curiously
// recurring template): the Model is the boundary (sheared periodic box,
// chute over a frozen base), with its flight law (dynamics/), its storage
// and its event prediction. Everything is resolved at compile time, so the
// loop inlines the Model's event handlers: no virtual call per event. A new
// geometry (a wall, a polydisperse rule) is a new Model or a new policy of
// one, never a second loop.
//
// What a Model supplies (all may be private, with EventEngine a friend):
//   using Config;                    config() returns it; collapse_interval, collapse_count
//   static constexpr const char* kSphere;         "particle" / "sphere" in messages
//   static constexpr const char* kNoEventReason;  why a run with no next event ended
//   static constexpr bool kGlobalEvents, kWallEvents;
//   std::size_t sphere_count() const;
//   std::size_t next_slot() const; double slot_time(std::size_t) const;   the queue
//   const PendingEvent& pending(std::size_t i) const;
//   void state_at(std::size_t i, double t, Vec3& r, Vec3& v) const;
//   Vec3 spin_of(std::size_t i) const;
//   void minimum_image_now(Vec3& dr) const;   the boundary's minimum image at time()
//   void advance(std::size_t i); void predict(std::size_t i);
//   void process_collision(std::size_t i); void process_crossing(std::size_t i);
//   void process_wall(std::size_t i);         if kWallEvents
//   void process_global_event(std::size_t slot);  slot sphere_count(), if kGlobalEvents
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bagnold/ed/core/event_queue.hpp"
#include "bagnold/ed/core/validation.hpp"
#include "bagnold/ed/core/vec3.hpp"
#include "bagnold/ed/measurements/observer.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::ed {

// Kinds of a sphere's pending event; the numbers are those of the checkpoints.
enum class EventKind : std::uint8_t { none, collision, cell_crossing, wall };

// A sphere's one pending event; its time is the queue's (one copy). A
// collision is stale when the partner's collision count has moved on.
struct PendingEvent {
  std::uint32_t partner = 0;
  std::uint32_t partner_count = 0;
  EventKind kind = EventKind::none;
  std::int8_t face = 0;  // cell crossing: 2*axis + (upper face ? 1 : 0)
};

namespace core {

template <class Model>
class EventEngine {
 public:
  // Observers are not owned and must outlive the run.
  void add_observer(CollisionObserver* o) { observers_.push_back(o); }

  // Processes events until collisions() reaches max_collisions, the next
  // event lies beyond t_stop (then time() = t_stop when t_stop is finite),
  // or the run collapsed. Returns false on collapse.
  bool run(std::uint64_t max_collisions, double t_stop = kNever);

  // The state at time(), computed without touching the lazy store (so that
  // sampling never perturbs the arithmetic).
  std::size_t size() const { return model().sphere_count(); }
  double time() const { return now_; }
  Vec3 position(std::size_t i) const {
    Vec3 r, v;
    model().state_at(i, now_, r, v);
    return r;
  }
  Vec3 velocity(std::size_t i) const {
    Vec3 r, v;
    model().state_at(i, now_, r, v);
    return v;
  }
  Vec3 spin(std::size_t i) const { return model().spin_of(i); }
  // r_i - r_j at time(), the boundary's minimum image.
  Vec3 separation(std::size_t i, std::size_t j) const {
    Vec3 dr = position(i) - position(j);
    model().minimum_image_now(dr);
    return dr;
  }

  std::uint64_t collisions() const { return collisions_; }
  std::uint64_t events() const { return events_; }
  std::uint64_t stale_events() const { return stale_; }
  std::uint64_t cell_crossings() const { return crossings_; }
  std::uint64_t overlaps_at_contact() const { return overlaps_; }
  double max_overlap_at_contact() const { return max_overlap_; }
  bool collapsed() const { return collapsed_; }
  const std::string& collapse_reason() const { return collapse_reason_; }

 protected:
  EventEngine() = default;
  ~EventEngine() = default;

  // The distance r of a colliding pair: counted as an overlap below d - 1e-9.
  void note_contact(double r) {
    if (r < 1.0 - 1e-9) {
      ++overlaps_;
      max_overlap_ = std::max(max_overlap_, 1.0 - r);
    }
  }
  // Sphere k collided now: its collision count and time, and the collapse
  // test (collapse_count consecutive collisions closer than collapse_interval).
  [[gnu::always_inline]] void count_collision(std::size_t k, double& last, std::uint32_t& rapid,
                                              std::uint32_t& count) {
    const auto& c = model().config();
    rapid = (now_ - last < c.collapse_interval) ? rapid + 1 : 0;
    last = now_;
    ++count;
    if (rapid >= c.collapse_count && !collapsed_) [[unlikely]]
      collapse(k, rapid);
  }
  // Out of the hot path: the run ends with the reason.
  [[gnu::cold, gnu::noinline]] void collapse(std::size_t k, std::uint32_t rapid) {
    collapsed_ = true;
    collapse_reason_ = std::string("inelastic collapse: ") + Model::kSphere + " " + std::to_string(k) + " had " +
                       std::to_string(rapid) + " consecutive collisions less than " +
                       schema::format_number(model().config().collapse_interval) +
                       " apart at t = " + schema::format_number(now_);
  }
  bool observed() const { return !observers_.empty(); }
  void notify(const CollisionRecord& rec) const {
    for (auto* o : observers_) o->on_collision(rec);
  }

  double now_ = 0.0;
  std::uint64_t collisions_ = 0, events_ = 0, stale_ = 0, crossings_ = 0, overlaps_ = 0;
  double max_overlap_ = 0.0;
  bool collapsed_ = false;
  std::string collapse_reason_;
  std::vector<CollisionObserver*> observers_;

 private:
  Model& model() { return static_cast<Model&>(*this); }
  const Model& model() const { return static_cast<const Model&>(*this); }
};

template <class Model>
bool EventEngine<Model>::run(std::uint64_t max_collisions, double t_stop) {
  Model& m = model();
  [[maybe_unused]] const std::size_t spheres = m.sphere_count();  // the slot of the global event
  while (!collapsed_ && collisions_ < max_collisions) {
    const std::size_t slot = m.next_slot();
    const double t = m.slot_time(slot);
    if (t > t_stop) {
      if (std::isfinite(t_stop)) now_ = t_stop;
      break;
    }
    if (!std::isfinite(t)) {
      collapsed_ = true;
      collapse_reason_ = std::string(Model::kNoEventReason) + " at t = " + schema::format_number(now_);
      break;
    }
    now_ = t;
    ++events_;
    if constexpr (Model::kGlobalEvents) {
      if (slot == spheres) {
        m.process_global_event(slot);
        continue;
      }
    }
    switch (m.pending(slot).kind) {
      case EventKind::collision: m.process_collision(slot); break;
      case EventKind::cell_crossing: m.process_crossing(slot); break;
      case EventKind::wall:
        if constexpr (Model::kWallEvents) m.process_wall(slot);
        break;
      case EventKind::none:
        m.advance(slot);
        m.predict(slot);
        break;
    }
  }
  return !collapsed_;
}

}  // namespace core
}  // namespace bagnold::ed
