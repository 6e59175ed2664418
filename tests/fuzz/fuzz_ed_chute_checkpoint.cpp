// Fuzz harness: the ED chute checkpoint reader (EdChute::resume: header and
// checksum, the chute's parameters, ChuteEngine::load, the measurement's
// load). Inputs as fuzz_support.hpp's checkpoint_input. A bad file must end in
// CheckpointError; anything else is a finding.
#include <cstdint>

#include "bagnold/ed/error.hpp"
#include "chute_ed.hpp"
#include "chute_fuzz_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace apps = bagnold::apps;
  const bagnold::fuzz::TempFile file(bagnold::fuzz::temp_path(".chuteckpt"),
                                     bagnold::fuzz::checkpoint_input(apps::EdChute::checkpoint_kind(), data, size));
  try {
    const auto run = apps::EdChute::resume(file.path(), bagnold::fuzz::chute_fuzz_config());
    (void)run->time();
    (void)run->finished();
    (void)run->json();
  } catch (const bagnold::ed::CheckpointError&) {
  }
  return 0;
}
