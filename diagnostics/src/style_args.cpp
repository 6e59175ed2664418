#include "bagnold/diagnostics/style_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "bagnold/diagnostics/contacts.hpp"

namespace bagnold::diagnostics {

namespace {

// kt_ratio: a number or a fraction "a/b".
double parse_ratio(const std::string& style, const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return parse_number(style, "kt_ratio", text);
  const double num = parse_number(style, "kt_ratio", text.substr(0, slash));
  const double den = parse_number(style, "kt_ratio", text.substr(slash + 1));
  if (den == 0.0) throw ArgumentError(style, "kt_ratio " + text + " divides by zero");
  return num / den;
}

// Parses "ylo Y" / "yhi Y" at args[i]; true (and i advanced) if it did.
bool parse_range_keyword(const std::string& style, const std::vector<std::string>& args, std::size_t& i,
                         YRange& range) {
  const std::string& key = args[i];
  if (key != "ylo" && key != "yhi") return false;
  if (i + 1 >= args.size()) throw ArgumentError(style, "keyword " + key + " needs a value (a y coordinate)");
  (key == "ylo" ? range.lo : range.hi) = parse_number(style, key, args[i + 1]);
  if (!(range.lo < range.hi))
    throw ArgumentError(style, "ylo = " + schema::format_number(range.lo) + " must be below yhi = " + schema::format_number(range.hi));
  i += 2;
  return true;
}

}  // namespace

ArgumentError::ArgumentError(const std::string& style, const std::string& message)
    : std::runtime_error(style + ": " + message) {}

double parse_number(const std::string& style, const std::string& what, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || errno == ERANGE)
    throw ArgumentError(style, what + " = " + text + " is not a number");
  return v;
}

int parse_integer(const std::string& style, const std::string& what, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end == nullptr || *end != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L)
    throw ArgumentError(style, what + " = " + text + " is not an integer");
  return static_cast<int>(v);
}

bool parse_yes_no(const std::string& style, const std::string& what, const std::string& text) {
  if (text == "yes" || text == "on" || text == "true" || text == "1") return true;
  if (text == "no" || text == "off" || text == "false" || text == "0") return false;
  throw ArgumentError(style, what + " = " + text + " must be yes or no");
}

SilbertArgs parse_silbert_args(const std::vector<std::string>& args) {
  const std::string who = "bagnold/silbert";
  SilbertArgs a;
  bool kn_given = false, en_given = false, et_given = false;
  for (std::size_t i = 0; i < args.size(); i += 2) {
    const std::string& key = args[i];
    if (i + 1 >= args.size()) throw ArgumentError(who, "keyword " + key + " needs a value");
    const std::string& val = args[i + 1];
    // Every keyword of the contact is a finite number: kn inf or dt_fraction
    // inf would pass their one-sided ranges and make dt 0.
    auto number = [&] {
      const double v = parse_number(who, key, val);
      if (!std::isfinite(v)) throw ArgumentError(who, key + " = " + val + " must be a finite number");
      return v;
    };
    auto require = [&](bool ok, const std::string& range) {
      if (!ok) throw ArgumentError(who, key + " = " + val + " must be " + range);
    };
    if (key == "kn") {
      a.kn = number();
      require(a.kn > 0.0, "> 0");
      kn_given = true;
    } else if (key == "en") {
      a.en = number();
      require(a.en > 0.0 && a.en <= 1.0, "in (0, 1]");
      en_given = true;
    } else if (key == "et") {
      a.et = number();
      require(a.et >= -1.0 && a.et <= 1.0, "in [-1, 1]");
      et_given = true;
    } else if (key == "kt_ratio") {
      a.kt_ratio = parse_ratio(who, val);
      require(std::isfinite(a.kt_ratio) && a.kt_ratio >= 0.0, "a finite number >= 0");
    } else if (key == "dt_fraction") {
      a.dt_fraction = number();
      require(a.dt_fraction >= 1.0, ">= 1 (dt = t_c / dt_fraction)");
    } else if (key == "calibrated") {
      a.calibrated = parse_yes_no(who, key, val);
    } else if (key == "limit_damping") {
      a.limit_damping = parse_yes_no(who, key, val);
    } else if (key == "xmu") {
      a.xmu = number();
      require(a.xmu > 0.0 && a.xmu <= SilbertArgs::kMaxXmu, "in (0, 1e4] (1e4: no Coulomb limit)");
    } else if (key == "timestep") {
      a.set_timestep = parse_yes_no(who, key, val);
    } else if (key == "warn_fraction") {
      a.warn_fraction = number();
      require(a.warn_fraction >= 1.0, ">= 1");
    } else if (key == "mass") {
      a.mass = number();
      require(a.mass > 0.0, "> 0");
    } else {
      throw ArgumentError(who, "unknown keyword " + key +
                                   " (valid: kn en et kt_ratio dt_fraction calibrated limit_damping xmu timestep "
                                   "warn_fraction mass)");
    }
  }
  if (!kn_given) throw ArgumentError(who, "missing required keyword kn (normal stiffness, > 0)");
  if (!en_given) throw ArgumentError(who, "missing required keyword en (normal restitution, (0,1])");
  if (!et_given) a.et = a.en;
  if (a.calibrated && a.mass != 1.0)
    throw ArgumentError(who, "calibrated yes assumes mass 1 (reduced units); got mass " + schema::format_number(a.mass));
  return a;
}

ContactComputeArgs parse_contact_compute_args(const std::string& style, const std::vector<std::string>& args,
                                              bool coord) {
  ContactComputeArgs a;
  for (std::size_t i = 0; i < args.size();) {
    if (parse_range_keyword(style, args, i, a.range)) continue;
    const std::string& key = args[i];
    if (coord && key == "zmax") {
      if (i + 1 >= args.size()) throw ArgumentError(style, "keyword zmax needs a value (integer >= 1)");
      a.zmax = parse_integer(style, "zmax", args[i + 1]);
      if (a.zmax < 1 || a.zmax > 100) throw ArgumentError(style, "zmax = " + args[i + 1] + " must be in [1, 100]");
      i += 2;
    } else if (coord && key == "window") {
      if (i + 1 >= args.size()) throw ArgumentError(style, "keyword window needs a value (a time > 0)");
      a.window = parse_number(style, "window", args[i + 1]);
      if (!(std::isfinite(a.window) && a.window > 0.0))
        throw ArgumentError(style, "window = " + args[i + 1] + " must be a time > 0 (the young-contact window)");
      a.window_given = true;
      i += 2;
    } else {
      throw ArgumentError(style, "unknown keyword " + key +
                                     (coord ? " (valid: ylo yhi zmax window)" : " (valid: ylo yhi)"));
    }
  }
  return a;
}

double young_window(const std::string& style, const ContactComputeArgs& args, bool tc_defined, double t_c) {
  if (args.window_given) return args.window;
  if (!tc_defined) return std::numeric_limits<double>::quiet_NaN();
  if (!(std::isfinite(t_c) && t_c > 0.0))
    throw ArgumentError(style, "variable bagnold_tc = " + schema::format_number(t_c) +
                                   " is not a contact duration (> 0); give the young-contact window with "
                                   "the window keyword");
  return kYoungWindowPerContactTime * t_c;
}

SlabFixArgs parse_slab_fix_args(const std::string& style, const std::vector<std::string>& args) {
  if (args.size() < 4)
    throw ArgumentError(style, "expected 'fix ID group bagnold/slab Nevery ylo yhi nslab [keywords]', got " +
                                   std::to_string(args.size() + 3) + " arguments");
  SlabFixArgs a;
  a.nevery = parse_integer(style, "Nevery", args[0]);
  if (a.nevery < 1) throw ArgumentError(style, "Nevery = " + args[0] + " must be >= 1");
  a.y_lo = parse_number(style, "ylo", args[1]);
  a.y_hi = parse_number(style, "yhi", args[2]);
  if (!(a.y_lo < a.y_hi)) throw ArgumentError(style, "ylo = " + args[1] + " must be below yhi = " + args[2]);
  for (int k : {1, 2})
    if (!std::isfinite(k == 1 ? a.y_lo : a.y_hi))
      throw ArgumentError(style, std::string(k == 1 ? "ylo" : "yhi") + " = " + args[k] + " must be a finite height");
  a.slabs = parse_integer(style, "nslab", args[3]);
  if (a.slabs < 1 || a.slabs > SlabFixArgs::kMaxSlabs)
    throw ArgumentError(style, "nslab = " + args[3] + " is outside 1 <= nslab <= " +
                                   std::to_string(SlabFixArgs::kMaxSlabs));

  for (std::size_t i = 4; i < args.size();) {
    const std::string& key = args[i];
    auto need = [&](std::size_t n, const char* what) {
      if (i + n >= args.size()) throw ArgumentError(style, "keyword " + key + " needs " + what);
    };
    if (key == "bulk") {
      need(2, "two values (lo hi)");
      a.bulk.lo = parse_number(style, "bulk lo", args[i + 1]);
      a.bulk.hi = parse_number(style, "bulk hi", args[i + 2]);
      if (!std::isfinite(a.bulk.lo) || !std::isfinite(a.bulk.hi))
        throw ArgumentError(style, "bulk " + args[i + 1] + " " + args[i + 2] + " must be two finite heights");
      if (!(a.bulk.lo < a.bulk.hi))
        throw ArgumentError(style, "bulk lo = " + args[i + 1] + " must be below bulk hi = " + args[i + 2]);
      a.bulk_given = true;
      i += 3;
    } else if (key == "exclude") {
      need(1, "a value (distance in d, >= 0)");
      a.exclude = parse_number(style, "exclude", args[i + 1]);
      if (!(a.exclude >= 0.0 && std::isfinite(a.exclude)))
        throw ArgumentError(style, "exclude = " + args[i + 1] + " must be a finite distance >= 0");
      i += 2;
    } else if (key == "block") {
      need(1, "a value (samples per block, >= 1)");
      a.block_size = parse_integer(style, "block", args[i + 1]);
      if (a.block_size < 1) throw ArgumentError(style, "block = " + args[i + 1] + " must be >= 1");
      i += 2;
    } else if (key == "coord" || key == "forceratio") {
      need(1, "a compute ID");
      std::string id = args[i + 1];
      if (id.compare(0, 2, "c_") == 0) id = id.substr(2);
      (key == "coord" ? a.coord_id : a.forceratio_id) = id;
      i += 2;
    } else if (key == "file") {
      need(1, "a file name");
      a.file = args[i + 1];
      i += 2;
    } else {
      throw ArgumentError(style, "unknown keyword " + key + " (valid: bulk exclude block coord forceratio file)");
    }
  }
  // The bulk averages over the slabs whose centres it contains: one without
  // any would report nothing but NaN for the whole run.
  const double width = (a.y_hi - a.y_lo) / a.slabs;
  const auto grid = "the slab grid ylo = " + schema::format_number(a.y_lo) + " .. yhi = " + schema::format_number(a.y_hi) + " (" +
                    std::to_string(a.slabs) + " slabs, centres " + schema::format_number(a.y_lo + width / 2) + " .. " +
                    schema::format_number(a.y_hi - width / 2) + ")";
  const YRange bulk = a.bulk_given ? a.bulk : YRange{a.y_lo + a.exclude, a.y_hi - a.exclude};
  if (slabs_in(a, bulk) == 0) {
    if (a.bulk_given)
      throw ArgumentError(style, "bulk " + schema::format_number(a.bulk.lo) + " " + schema::format_number(a.bulk.hi) +
                                     " contains no slab of " + grid);
    throw ArgumentError(style, "exclude = " + schema::format_number(a.exclude) + " leaves no slab of " + grid +
                                   " for the bulk (ylo + exclude = " + schema::format_number(bulk.lo) +
                                   ", yhi - exclude = " + schema::format_number(bulk.hi) +
                                   "): give a smaller exclude or bulk lo hi");
  }
  return a;
}

int slabs_in(const SlabFixArgs& a, const YRange& bulk) {
  const double width = (a.y_hi - a.y_lo) / a.slabs;
  int n = 0;
  for (int k = 0; k < a.slabs; ++k) n += bulk.contains(a.y_lo + (k + 0.5) * width) ? 1 : 0;
  return n;
}

}  // namespace bagnold::diagnostics
