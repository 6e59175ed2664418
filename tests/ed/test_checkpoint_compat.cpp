// Checkpoints written by the engines as they were before their common core
// (tests/ed/data/*_v1.payload, the payloads of format version 1) load and run
// on to the state those engines reached from them, bit for bit. The expected
// digests were printed by the engines that wrote the payloads, after running
// each on to the collision count below; a digest covers the time, the event
// counts and every sphere's position, velocity and spin, so any change of
// the event sequence or of one sphere's arithmetic changes it.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "bagnold/ed/binary_io.hpp"
#include "bagnold/ed/chute_engine.hpp"
#include "bagnold/ed/engine.hpp"

namespace ed = bagnold::ed;

namespace {

std::string fixture(const std::string& name) {
  std::ifstream in(std::string(BAGNOLD_SOURCE_DIR) + "/tests/ed/data/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << "missing fixture " << name;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// FNV-1a 64 of the state's bytes (not ed::fnv1a: the digest must not depend
// on the code under test).
template <class Engine>
std::uint64_t digest(const Engine& e) {
  ed::BinaryWriter w;
  w.put(e.time());
  w.put(e.collisions());
  w.put(e.events());
  w.put(e.stale_events());
  w.put(e.cell_crossings());
  for (std::size_t i = 0; i < e.size(); ++i) {
    w.put(e.position(i));
    w.put(e.velocity(i));
    w.put(e.spin(i));
  }
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : w.bytes()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The engine loaded from a fixture that was saved after `saved` collisions.
template <class Engine>
std::unique_ptr<Engine> load_fixture(const std::string& name, std::uint64_t saved) {
  const std::string bytes = fixture(name);
  ed::BinaryReader in(bytes);
  auto e = Engine::load(in);
  EXPECT_TRUE(in.at_end()) << name;
  EXPECT_EQ(e->collisions(), saved) << name;
  return e;
}

}  // namespace

// N = 256 at phi = 0.5, gammadot = 1, e_n = 0.9, e_t = 0.8, t_c = 1e-4,
// saved after 1e5 collisions, run on to 3e5.
TEST(CheckpointCompat, ShearedVersion1PayloadResumesToTheOldState) {
  auto e = load_fixture<ed::Engine>("sheared_v1.payload", 100000);
  ASSERT_TRUE(e->run(300000));
  EXPECT_EQ(e->time(), 35.958849022479349);
  EXPECT_EQ(digest(*e), 0x8dc36813e837f4afull);
}

// The 6 x 4 x 8 TC chute of test_chute_engine.cpp (seed 9, t_c = 1e-3),
// saved after 5e4 collisions, run on to 2e5 (18891 of them with the base).
TEST(CheckpointCompat, ChuteVersion1PayloadResumesToTheOldState) {
  auto e = load_fixture<ed::ChuteEngine>("chute_v1.payload", 50000);
  ASSERT_TRUE(e->run(200000));
  EXPECT_EQ(e->time(), 34.442488110381902);
  EXPECT_EQ(e->base_collisions(), 18891u);
  EXPECT_EQ(digest(*e), 0xd7b86370c60c1856ull);
}
