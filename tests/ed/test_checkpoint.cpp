// Checkpoint/resume: a run stopped at an arbitrary point and resumed from its
// checkpoint gives a bitwise identical summary; damaged or foreign files give
// a clear CheckpointError.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/initial_state.hpp"
#include "bagnold/ed/run.hpp"

namespace ed = bagnold::ed;

namespace {
ed::RunConfig small_run() {
  ed::RunConfig c;
  c.n = 500;
  c.phi = 0.55;
  c.equilibrate = 20;
  c.average = 40;
  c.blocks = 4;
  c.seed = 77;
  return c;
}

std::string temp_path(const std::string& name) {
  return std::string(BAGNOLD_BINARY_DIR) + "/ed_test_" + name;
}

std::string read_all(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_all(const std::string& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << s;
}

std::string resume_error(const std::string& p) {
  try {
    ed::Run::resume(p);
  } catch (const ed::CheckpointError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Checkpoint, ResumedRunIsBitwiseIdentical) {
  ed::Run straight(small_run());
  while (!straight.advance(1u << 30)) {
  }
  const auto a = straight.summary();

  const std::string path = temp_path("resume.ckpt");
  {
    ed::Run first(small_run());
    first.advance(12345);   // during equilibration
    first.save_checkpoint(path);
  }
  auto second = ed::Run::resume(path);
  second->advance(13000);  // into averaging
  second->save_checkpoint(path);
  second.reset();
  auto third = ed::Run::resume(path);
  while (!third->advance(1u << 30)) {
  }
  const auto b = third->summary();
  std::remove(path.c_str());
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.Bxx.mean, b.Bxx.mean);
  EXPECT_EQ(a.Byy.mean, b.Byy.mean);
  EXPECT_EQ(a.Bxy.mean, b.Bxy.mean);
  EXPECT_EQ(a.Bxy.error, b.Bxy.error);
  EXPECT_EQ(a.T.mean, b.T.mean);
  EXPECT_EQ(a.gc_rdf.mean, b.gc_rdf.mean);
  EXPECT_EQ(a.Q6, b.Q6);
}

TEST(Checkpoint, DamagedOrForeignFilesAreRefused) {
  const std::string path = temp_path("damaged.ckpt");
  ed::Run run(small_run());
  run.advance(5000);
  run.save_checkpoint(path);
  const std::string good = read_all(path);

  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  write_all(path, flipped);
  EXPECT_NE(resume_error(path).find("corrupt"), std::string::npos) << resume_error(path);

  write_all(path, good.substr(0, good.size() - 100));
  EXPECT_NE(resume_error(path).find("truncated"), std::string::npos) << resume_error(path);

  write_all(path, "this is a text file, not a checkpoint at all\n");
  EXPECT_NE(resume_error(path).find("not a bagnold ED checkpoint"), std::string::npos) << resume_error(path);

  std::string other_version = good;
  other_version[8] = 99;
  write_all(path, other_version);
  EXPECT_NE(resume_error(path).find("format version 99"), std::string::npos) << resume_error(path);

  std::remove(path.c_str());
  EXPECT_NE(resume_error(path).find("cannot be opened"), std::string::npos) << resume_error(path);
}

namespace {
// FNV-1a 64 written from its definition (Fowler-Noll-Vo; IETF draft
// draft-eastlake-fnv): offset basis 0xcbf29ce484222325, prime 0x100000001b3.
std::uint64_t reference_fnv1a64(const std::string& s, std::uint64_t basis = 0xcbf29ce484222325ull) {
  std::uint64_t h = basis;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}
constexpr std::size_t kHeader = 8 + 4 + 4 + 8;  // magic, version, byte order, payload length
std::uint64_t trailing_checksum(const std::string& file) {
  std::uint64_t h;
  std::memcpy(&h, file.data() + file.size() - 8, 8);
  return h;
}
std::string with_version_and_checksum(std::string file, std::uint32_t version, std::uint64_t checksum) {
  std::memcpy(&file[8], &version, 4);
  std::memcpy(&file[file.size() - 8], &checksum, 8);
  return file;
}
// The engine's checkpoint rewritten field by field in the format's order
// (docs/ed.md, checkpoint format version 1), with one kind of damage that
// only a hand-made file can carry (the file checksum is the Run's, not the
// engine's): all spheres in one cell with cell lists that are otherwise
// consistent, a NaN event time, a box of 1e11 d along x (6.4e12 cells), or
// a Lees-Edwards phase count of 2^63 - 1.
enum class Damage { none, all_in_one_cell, nan_event_time, huge_box, huge_phase_count };

std::string rewrite_checkpoint(const std::string& bytes, Damage damage) {
  ed::BinaryReader in(bytes);
  ed::BinaryWriter out;
  constexpr std::uint64_t kMax = std::uint64_t(1) << 31;
  auto copy = [&](auto tag) { out.put(in.get<decltype(tag)>()); };
  auto copy_vector = [&](auto tag) { out.put_vector(in.get_vector<decltype(tag)>(kMax)); };
  for (int k = 0; k < 4; ++k) copy(double{});  // shear, e_n, e_t, tc
  auto box = in.get<ed::Vec3>();
  if (damage == Damage::huge_box) box.x = 1e11;
  out.put(box);
  copy(std::uint8_t{});                         // queue
  copy(double{});                               // collapse interval
  copy(std::uint32_t{});                        // collapse count
  copy_vector(std::array<double, 7>{});         // r, v, t
  copy_vector(ed::Vec3{});                      // spin
  copy_vector(std::uint32_t{});                 // collision counts
  copy_vector(double{});                        // last collision
  copy_vector(std::uint32_t{});                 // rapid
  auto times = in.get_vector<double>(kMax);     // event times
  if (damage == Damage::nan_event_time) times[times.size() / 2] = std::nan("");
  out.put_vector(times);
  copy_vector(std::uint32_t{});  // partners
  copy_vector(std::uint32_t{});  // partners' counts
  copy_vector(std::uint8_t{});   // kinds
  copy_vector(std::int8_t{});    // faces
  auto cell_of = in.get_vector<std::int32_t>(kMax);
  auto next = in.get_vector<std::int32_t>(kMax);
  auto prev = in.get_vector<std::int32_t>(kMax);
  auto head = in.get_vector<std::int32_t>(kMax);
  if (damage == Damage::all_in_one_cell) {  // every sphere in cell 0, listed 0 -> 1 -> ... -> n-1
    for (std::size_t i = 0; i < cell_of.size(); ++i) {
      cell_of[i] = 0;
      next[i] = i + 1 < cell_of.size() ? static_cast<std::int32_t>(i + 1) : -1;
      prev[i] = static_cast<std::int32_t>(i) - 1;
    }
    std::fill(head.begin(), head.end(), -1);
    head[0] = 0;
  }
  for (const auto* v : {&cell_of, &next, &prev, &head}) out.put_vector(*v);
  copy_vector(std::array<std::int32_t, 3>{});  // cell coordinates (inside the grid either way)
  copy(double{});                               // now
  auto phase_count = in.get<std::int64_t>();
  if (damage == Damage::huge_phase_count) phase_count = INT64_MAX;
  out.put(phase_count);
  for (int k = 0; k < 5; ++k) copy(std::uint64_t{});  // collisions, events, stale, crossings, overlaps
  for (int k = 0; k < 2; ++k) copy(double{});  // max overlap, boundary momentum
  copy(std::uint8_t{});                         // collapsed
  out.put_string(in.get_string());              // collapse reason
  EXPECT_TRUE(in.at_end()) << "the test no longer follows the checkpoint format";
  return out.bytes();
}

// A small dilute engine's checkpoint (300 spheres, phi = 0.3), unsheared or
// at the given shear rate.
std::string engine_checkpoint(double shear = 0.0) {
  const std::size_t n = 300;
  ed::Random rng(5);
  const auto packing = ed::packing_for(n, 0.3, {1, 1, 1}, rng);
  ed::EngineConfig c;
  c.box = packing.box;
  c.shear = shear;
  ed::Engine engine(c, ed::thermal_state(packing.positions, packing.box, 1.0, 0.0, rng));
  engine.run(2000);
  ed::BinaryWriter saved;
  engine.save(saved);
  return saved.bytes();
}

std::string load_error(const std::string& bytes) {
  ed::BinaryReader in(bytes);
  try {
    ed::Engine::load(in);
  } catch (const ed::CheckpointError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Checkpoint, ChecksumIsStandardFnv1a64AndOldVersionsStillVerify) {
  // The reference itself against the published test vectors.
  ASSERT_EQ(reference_fnv1a64(""), 0xcbf29ce484222325ull);
  ASSERT_EQ(reference_fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  ASSERT_EQ(reference_fnv1a64("foobar"), 0x85944171f73967e8ull);

  const std::string path = temp_path("checksum.ckpt");
  ed::Run run(small_run());
  run.advance(3000);
  run.save_checkpoint(path);
  const std::string good = read_all(path);
  const std::string payload = good.substr(kHeader, good.size() - kHeader - 8);
  std::uint32_t version;
  std::memcpy(&version, good.data() + 8, 4);
  EXPECT_EQ(version, 5u);
  EXPECT_EQ(trailing_checksum(good), reference_fnv1a64(payload));

  // Versions 1-4 carried the checksum with offset basis 1469598103934665603
  // (a digit short): such a file still resumes, and the standard checksum
  // under an old version number is refused as corrupt (and vice versa).
  const std::uint64_t legacy = reference_fnv1a64(payload, 1469598103934665603ull);
  write_all(path, with_version_and_checksum(good, 4, legacy));
  EXPECT_EQ(resume_error(path), "no error");
  write_all(path, with_version_and_checksum(good, 4, reference_fnv1a64(payload)));
  EXPECT_NE(resume_error(path).find("corrupt"), std::string::npos) << resume_error(path);
  write_all(path, with_version_and_checksum(good, 5, legacy));
  EXPECT_NE(resume_error(path).find("corrupt"), std::string::npos) << resume_error(path);
  std::remove(path.c_str());
}



// More spheres in one cell than a cell can hold (the grid's 255 planes):
// load refuses it with the grid's reason, neither crashing nor allocating
// without bound.
TEST(Checkpoint, OverfullCellIsRefused) {
  const std::string saved = engine_checkpoint();
  // The rewrite reproduces the file, so the refusals are the damage's.
  ASSERT_EQ(rewrite_checkpoint(saved, Damage::none), saved);
  EXPECT_EQ(load_error(saved), "no error");
  const std::string what = load_error(rewrite_checkpoint(saved, Damage::all_in_one_cell));
  EXPECT_NE(what.find("corrupt"), std::string::npos) << what;
  EXPECT_NE(what.find("too many spheres in one cell"), std::string::npos) << what;
}

// An event at no time would break the queue's order; load names it.
TEST(Checkpoint, NanEventTimeIsRefused) {
  const std::string what = load_error(rewrite_checkpoint(engine_checkpoint(), Damage::nan_event_time));
  EXPECT_NE(what.find("fails validation"), std::string::npos) << what;
  EXPECT_NE(what.find("at no time"), std::string::npos) << what;
}

// A box whose cell grid would need 6.4e12 cells (~800 TB of cell records) is
// refused by its parameters' check before the grid is allocated; a box the
// grid allows is refused when the stored grid has another number of cells,
// before allocating it too (the fuzzed input of corpus/ed_checkpoint/
// finding-oom-cell-grid declared a box of ~1.8e7 cells: 2.3 GB).
TEST(Checkpoint, HugeBoxIsRefusedBeforeAllocatingItsGrid) {
  const std::string what = load_error(rewrite_checkpoint(engine_checkpoint(), Damage::huge_box));
  EXPECT_NE(what.find("checkpoint holds invalid parameters: box 1e+11 x"), std::string::npos) << what;
  EXPECT_NE(what.find("cells of side >= d (valid: at most 2^27 = 134217728"), std::string::npos) << what;
}

TEST(Checkpoint, EngineRefusesABoxOfTooManyCells) {
  ed::EngineConfig c;
  c.box = {1e5, 1e5, 4};
  const std::vector<ed::ParticleState> two(2);
  try {
    ed::Engine engine(c, two);
    FAIL() << "a box of 4e10 cells was accepted";
  } catch (const ed::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("box 100000 x 100000 x 4 d needs 4e+10 cells"), std::string::npos) << e.what();
  }
}

// The Lees-Edwards phase count must be what the checkpoint's time implies: a
// count of 2^63 - 1 made the next phase event's time overflow (found by
// fuzz_ed_checkpoint under UBSan; corpus/ed_checkpoint/finding-ubsan-phase-count).
TEST(Checkpoint, PhaseCountThatDoesNotMatchTheTimeIsRefused) {
  for (const double shear : {0.0, 1.0}) {
    const std::string saved = engine_checkpoint(shear);
    EXPECT_EQ(load_error(saved), "no error") << "shear " << shear;
    const std::string what = load_error(rewrite_checkpoint(saved, Damage::huge_phase_count));
    EXPECT_NE(what.find("Lees-Edwards phase count 9223372036854775807 does not match its time"), std::string::npos)
        << "shear " << shear << ": " << what;
  }
}
