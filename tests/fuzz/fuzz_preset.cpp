// Fuzz harness: the campaign preset reader (apps/src/preset.cpp, load_preset
// of a TOML file). A bad preset must end in UsageError; any other exception,
// crash or sanitizer report is a finding.
#include <cstdint>

#include "cli_support.hpp"
#include "fuzz_support.hpp"
#include "preset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bagnold::fuzz::TempFile file(bagnold::fuzz::temp_path(".toml"),
                                     std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)bagnold::apps::load_preset(file.path(), 2);
  } catch (const bagnold::apps::UsageError&) {
  }
  return 0;
}
