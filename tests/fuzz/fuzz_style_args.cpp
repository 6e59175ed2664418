// Fuzz harness: the argument parsers of the bagnold/ styles (diagnostics/
// style_args.hpp, silbert_setup.hpp), fed word lists as LAMMPS and LIGGGHTS
// split an input line. Byte 0 picks the style: pair bagnold/silbert (then its
// setup at a time step from the input), compute bagnold/coord (then its young
// window), compute bagnold/forceratio, fix bagnold/slab (then slabs_in). The
// rest, split at whitespace and NUL, is the words. A bad argument must end in
// ArgumentError; anything else is a finding.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "bagnold/diagnostics/silbert_setup.hpp"
#include "bagnold/diagnostics/style_args.hpp"
#include "fuzz_support.hpp"

namespace {

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::string w;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == '\0') {
      if (!w.empty()) out.push_back(w);
      w.clear();
    } else {
      w.push_back(c);
    }
  }
  if (!w.empty()) out.push_back(w);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace bd = bagnold::diagnostics;
  bagnold::fuzz::Bytes in(data, size);
  const std::uint8_t style = in.byte();
  // The engine's time step (LAMMPS and LIGGGHTS hold it finite and > 0), or
  // the bagnold_tc variable (any number a deck sets).
  const double number = in.get<double>();
  const double dt = std::isfinite(number) && number > 0 ? number : 1e-4;
  const auto args = words(in.rest());
  try {
    switch (style % 4) {
      case 0: {
        const auto a = bd::parse_silbert_args(args);
        const auto setup = bd::silbert_setup(a, dt);
        (void)bd::silbert_report(a, setup);
        (void)bd::silbert_dt_warning(a, setup);
        break;
      }
      case 1: {
        const auto a = bd::parse_contact_compute_args("compute bagnold/coord", args, true);
        (void)bd::young_window("compute bagnold/coord", a, (style & 4u) != 0, number);
        break;
      }
      case 2:
        (void)bd::parse_contact_compute_args("compute bagnold/forceratio", args, false);
        break;
      default: {
        const auto a = bd::parse_slab_fix_args("fix bagnold/slab", args);
        (void)bd::slabs_in(a, a.bulk);
        break;
      }
    }
  } catch (const bd::ArgumentError&) {
  }
  return 0;
}
