#pragma once
// `bagnold chute --engine ed`: the event-driven chute (eventdriven/
// chute_engine.hpp) run through the DE chute's stages (equilibration, then
// measurement by ChuteMeasurement), checkpointed between chunks.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bagnold/ed/checkpoint_file.hpp"
#include "bagnold/ed/chute_engine.hpp"
#include "bagnold/ed/chute_start.hpp"
#include "bagnold/schema/status.hpp"
#include "chute_ed_measure.hpp"

namespace bagnold::apps {

struct EdChuteConfig {
  ed::ChuteGeometry geometry;
  double exclude = 10.0;      // bulk: base_cut + exclude < y < base_cut + H - exclude
  double theta = 24.0;
  ed::Restitution restitution{0.9, 0.9};
  double tc = 0.0;            // TC duration, tau (0: none)
  double t_equil = 120.0, t_sample = 60.0, block_tau = 3.0, sample_every = 0.01;
  double u_surface = -1.0;
  std::uint64_t seed = 52391;
  // A resting region under the TC model collides every ~t_c: the run stops
  // (status failed, with the numbers) when the collisions per flowing sphere
  // per tau over one tau exceed this.
  double max_collision_rate = 2e4;
};

// Checks every number; throws UsageError naming the value and its range.
void check_ed_chute(const EdChuteConfig& c);

// The deepest overlap a collision may find (d) before the run is failed: the
// engine's own tolerance is 1e-9, round-off near a collapse reaches ~1e-12.
inline constexpr double kMaxOverlap = 1e-6;

// One frame of a LAMMPS text dump as `dump custom ... id type x y z vx vy vz
// radius` with `dump_modify sort id time yes` writes it (inputs/lammps/
// chute.lmp): ITEM: TIME (tau), TIMESTEP `step`, the box (x and z periodic,
// y from the floor up, shrink-wrapped: pp fm pp), one sphere a row, id =
// engine index + 1, type 1 flowing and 2 frozen (the base), positions and
// velocities at the engine's time, x and z wrapped into the box. False
// when a write failed (errno says why; the stream is not flushed here).
bool write_dump_frame(std::FILE* out, const ed::ChuteEngine& engine, double time, long long step);

class EdChute {
 public:
  // The chute's own start (chute_start.hpp).
  explicit EdChute(const EdChuteConfig& c);
  // From given spheres (a DE state, its overlaps removed): the grid height
  // from the highest sphere.
  EdChute(const EdChuteConfig& c, const std::vector<ed::ChuteSphere>& spheres);
  // Throws ed::CheckpointError naming the file.
  static std::unique_ptr<EdChute> resume(const std::string& path, const EdChuteConfig& expected);
  // A new run from the spheres of a checkpoint (a window of --until-steady):
  // the engine as it was saved, the measurement started afresh after
  // next.t_equil. The checkpoint must hold this chute: every parameter of
  // next but its lengths. Throws ed::CheckpointError naming the file.
  static std::unique_ptr<EdChute> continue_from(const std::string& path, const EdChuteConfig& next);
  // The chute a checkpoint holds and its spheres in the engine's order (the
  // base spheres flagged frozen), for a DE chute started from them. Throws ed::CheckpointError naming the file.
  struct Spheres {
    EdChuteConfig config;
    std::vector<ed::ChuteSphere> spheres;
    double time = 0;  // the engine's time at the save
  };
  static Spheres spheres_in(const std::string& path);
  // The file format of save_checkpoint, for tools that build checkpoint files (tests/fuzz).
  static const ed::CheckpointKind& checkpoint_kind();
  void save_checkpoint(const std::string& path) const;

  // Advances by up to dt tau of simulated time (stopping at the end of a
  // stage); false when the run is over.
  bool advance(double dt);
  bool finished() const { return finished_; }
  double time() const;            // since the start of the flow
  double planned_time() const { return config_.t_equil + config_.t_sample; }
  schema::Status failure() const { return failure_; }
  const std::string& reason() const { return reason_; }
  // fix bagnold/slab's JSON of the measurement (valid once finished, and
  // for a failed run: what was sampled before it stopped).
  std::string json() const { return measure_ ? measure_->json() : std::string(); }
  const ed::ChuteEngine& engine() const { return *engine_; }
  const ChuteMeasurement& measurement() const { return *measure_; }
  const EdChuteConfig& config() const { return config_; }
  std::uint64_t start_collisions() const { return start_collisions_; }

 private:
  EdChute() = default;
  void attach();
  ChuteMeasureConfig measure_config() const;

  EdChuteConfig config_;
  std::unique_ptr<ed::ChuteEngine> engine_;
  std::unique_ptr<ChuteMeasurement> measure_;
  double t0_ = 0.0;  // engine time at the start of the flow
  bool measuring_ = false, finished_ = false;
  double next_sample_ = 0.0;
  double rate_window_start_ = 0.0;
  std::uint64_t rate_window_collisions_ = 0, start_collisions_ = 0;
  schema::Status failure_ = schema::Status::running;
  std::string reason_;
};

}  // namespace bagnold::apps
