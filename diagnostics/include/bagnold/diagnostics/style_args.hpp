#pragma once
// The arguments of the bagnold/ styles, parsed once for both engine adapters
// (LAMMPS and LIGGGHTS): same keywords, same defaults, same messages. A bad
// argument throws ArgumentError whose what() names the style, the argument and
// its valid range ("fix bagnold/slab: nslab = 0 must be >= 1"); the adapter
// hands it to its engine's error->all. No engine headers here.
#include <stdexcept>
#include <string>
#include <vector>

#include "bagnold/diagnostics/particles.hpp"
#include "bagnold/schema/format.hpp"

namespace bagnold::diagnostics {

class ArgumentError : public std::runtime_error {
 public:
  ArgumentError(const std::string& style, const std::string& message);
};

// A whole-string number: "<style>: <what> = <text> is not a number" otherwise.
double parse_number(const std::string& style, const std::string& what, const std::string& text);
// A whole-string int: "<style>: <what> = <text> is not an integer" otherwise.
int parse_integer(const std::string& style, const std::string& what, const std::string& text);
// yes/no, on/off, true/false, 1/0.
bool parse_yes_no(const std::string& style, const std::string& what, const std::string& text);

// Arguments after "bagnold/silbert".
struct SilbertArgs {
  // gran/hooke/history refuses xmu > 1e4; at 1e4 the Coulomb cap never acts in
  // these flows (|F_t|/|F_n| = O(1)), so 1e4 is "no Coulomb limit" in both engines.
  static constexpr double kMaxXmu = 1.0e4;
  double kn = 0.0;
  double en = 0.0;
  double et = 0.0;  // = en unless given
  double kt_ratio = 2.0 / 7.0;
  double dt_fraction = 50.0;  // docs/accuracy.md "DE: time step"
  bool calibrated = false;
  bool limit_damping = false;
  double xmu = kMaxXmu;
  bool set_timestep = true;
  double warn_fraction = 25.0;
  double mass = 1.0;
};
SilbertArgs parse_silbert_args(const std::vector<std::string>& args);

// Arguments after "compute ID group bagnold/coord" (coord: its keywords zmax
// and window accepted) or "... bagnold/forceratio"; style = "compute bagnold/coord" etc.
struct ContactComputeArgs {
  YRange range;
  int zmax = 12;
  bool window_given = false;
  double window = 0.0;  // young-contact window (time), > 0 when given
};
ContactComputeArgs parse_contact_compute_args(const std::string& style, const std::vector<std::string>& args,
                                              bool coord);

// The young-contact window of compute bagnold/coord: the window keyword, else
// t_c * kYoungWindowPerContactTime from the contact duration that
// bagnold/silbert defines (its variable bagnold_tc; tc_defined false when that
// variable does not exist: NaN, the collision rate is not measured). A
// bagnold_tc that is not a finite time > 0 throws ArgumentError naming it.
double young_window(const std::string& style, const ContactComputeArgs& args, bool tc_defined, double t_c);

// Arguments after "fix ID group bagnold/slab".
struct SlabFixArgs {
  // Far beyond any grid of slabs thicker than a hundredth of a particle in a
  // deep chute; a larger count only exhausts time and memory.
  static constexpr int kMaxSlabs = 100000;
  int nevery = 1;
  double y_lo = 0.0, y_hi = 1.0;
  int slabs = 1;
  bool bulk_given = false;
  YRange bulk;
  double exclude = 10.0;
  int block_size = 100;
  std::string coord_id, forceratio_id, file;  // compute IDs without "c_"
};
// Finite ylo < yhi, 1 <= nslab <= kMaxSlabs, and a bulk (given, or the grid
// less `exclude` at each end) that contains at least one slab centre;
// otherwise ArgumentError naming the values.
SlabFixArgs parse_slab_fix_args(const std::string& style, const std::vector<std::string>& args);
// How many slab centres of the grid of `a` lie in `bulk`.
int slabs_in(const SlabFixArgs& a, const YRange& bulk);

}  // namespace bagnold::diagnostics
