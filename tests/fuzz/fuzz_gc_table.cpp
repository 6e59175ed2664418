// Fuzz harness: the g_c table reader (theory: TabulatedModel::from_file, as
// `--gc <file>` reads it), then the model at its ends and between its rows.
// A bad table must end in InvalidInput; anything else is a finding.
#include <cstdint>

#include "bagnold/theory/error.hpp"
#include "bagnold/theory/pair_distribution.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace theory = bagnold::theory;
  const bagnold::fuzz::TempFile file(bagnold::fuzz::temp_path(".gc"),
                                     std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto model = theory::TabulatedModel::from_file(file.path());
    const double lo = model.phi_min(), hi = model.phi_max();
    for (double f : {0.0, 0.25, 0.5, 0.999, 1.0}) (void)model(lo + f * (hi - lo));
    (void)model.describe();
  } catch (const theory::InvalidInput&) {
  }
  return 0;
}
