// Checkpoint/resume: a run stopped at an arbitrary point and resumed from its
// checkpoint gives a bitwise identical summary; damaged or foreign files give
// a clear CheckpointError.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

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
  EXPECT_EQ(a.Bxx.value, b.Bxx.value);
  EXPECT_EQ(a.Byy.value, b.Byy.value);
  EXPECT_EQ(a.Bxy.value, b.Bxy.value);
  EXPECT_EQ(a.Bxy.error, b.Bxy.error);
  EXPECT_EQ(a.T.value, b.T.value);
  EXPECT_EQ(a.gc_rdf.value, b.gc_rdf.value);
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
