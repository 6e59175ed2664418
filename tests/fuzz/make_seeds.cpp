// Writes the ED chute checkpoint seeds of the fuzz corpus from a real run of
// the fuzz chute (chute_fuzz_config.hpp; resume refuses other parameters, so
// `bagnold chute` cannot write them): corpus/ed_chute_checkpoint, as a wrapped
// payload and as the whole file (fuzz_support.hpp's checkpoint_input).
//   fuzz_make_seeds <corpus dir>
// Run by hand when the format changes; the files are committed. The ED run
// seeds come from `bagnold ed` (tests/fuzz/README.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "chute_ed.hpp"
#include "chute_fuzz_config.hpp"
#include "fuzz_support.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write(const std::filesystem::path& path, char first, const std::string& rest) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.put(first);
  out << rest;
  std::printf("%s: %zu bytes\n", path.c_str(), rest.size() + 1);
}

// The version byte of checkpoint_input for a wrapped payload of `version`.
char wrapped(std::uint32_t version) { return static_cast<char>((version - 1) << 1); }

}  // namespace

int main(int argc, char** argv) {
  namespace ed = bagnold::ed;
  namespace apps = bagnold::apps;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus dir>\n", argv[0]);
    return 2;
  }
  const std::filesystem::path corpus(argv[1]);
  const std::string tmp = bagnold::fuzz::temp_path(".seed");
  std::uint32_t version = 0;

  apps::EdChute chute(bagnold::fuzz::chute_fuzz_config());
  chute.advance(2.0);  // past t_equil = 1: the measurement's state is in the file
  chute.save_checkpoint(tmp);
  const std::string file = slurp(tmp);
  const std::string payload = ed::read_checkpoint_file(tmp, apps::EdChute::checkpoint_kind(), version);
  write(corpus / "ed_chute_checkpoint" / "seed-chute-5x5x8-payload", wrapped(version), payload);
  write(corpus / "ed_chute_checkpoint" / "seed-chute-5x5x8-file", 1, file);
  std::remove(tmp.c_str());
  return 0;
}
