// Fuzz harness: the ED run checkpoint reader (Run::resume: the file's header
// and checksum, then Run::load and Engine::load of the payload). A bad file
// must end in CheckpointError; any other exception, crash or sanitizer report
// is a finding.
#include <cstdint>

#include "bagnold/ed/error.hpp"
#include "bagnold/ed/run.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ed = bagnold::ed;
  const bagnold::fuzz::TempFile file(bagnold::fuzz::temp_path(".edckpt"),
                                     bagnold::fuzz::checkpoint_input(ed::Run::checkpoint_kind(), data, size));
  try {
    const auto run = ed::Run::resume(file.path());
    // What a resumed run reports before it advances.
    (void)run->progress();
    (void)run->finished();
    (void)run->summary();
  } catch (const ed::CheckpointError&) {
  }
  return 0;
}
