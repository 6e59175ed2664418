#include "bagnold/diagnostics/shear.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/style_args.hpp"
#include "json_number.hpp"

namespace bagnold::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kXX = 0, kYY = 1, kZZ = 2, kXY = 3, kXZ = 4, kYZ = 5;
// The pair of each Sym6 component.
constexpr int kA[6] = {0, 1, 2, 0, 0, 1};
constexpr int kB[6] = {0, 1, 2, 1, 2, 2};

using Json = nlohmann::ordered_json;

Json number(double v) { return detail::json_number(v); }

Json numbers(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

Json estimate_json(const Estimate& e, std::size_t blocks) {
  return {{"mean", number(e.mean)}, {"err", number(e.error)}, {"blocks", blocks}};
}

std::vector<double> tail(const std::vector<double>& v, std::size_t from) {
  return from >= v.size() ? std::vector<double>{} : std::vector<double>(v.begin() + static_cast<long>(from), v.end());
}

}  // namespace

ShearSums sample_shear(const std::vector<Particle>& particles, std::size_t nlocal,
                       const std::vector<Contact>& contacts) {
  ShearSums s;
  auto& v = s.v;
  const std::size_t owned = std::min(nlocal, particles.size());
  for (std::size_t i = 0; i < owned; ++i) {
    const Particle& p = particles[i];
    if (!p.selected) continue;
    const double m = p.mass, y = p.x[1];
    v[ShearSums::n] += 1.0;
    v[ShearSums::mass] += m;
    v[ShearSums::my] += m * y;
    v[ShearSums::myy] += m * y * y;
    for (int a = 0; a < 3; ++a) {
      v[ShearSums::mv + a] += m * p.v[a];
      v[ShearSums::mvy + a] += m * p.v[a] * y;
    }
    for (int c = 0; c < 6; ++c) v[ShearSums::mvv + c] += m * p.v[kA[c]] * p.v[kB[c]];
  }
  for (const Contact& c : contacts) {
    const double share = 0.5 * ((c.tally_i ? 1.0 : 0.0) + (c.tally_j ? 1.0 : 0.0));
    if (share == 0.0) continue;
    for (int k = 0; k < 6; ++k) v[ShearSums::virial + k] += share * c.branch[kA[k]] * c.force[kB[k]];
  }
  return s;
}

ShearSample reduce_shear(const ShearSums& s, double volume) {
  const auto& v = s.v;
  ShearSample out;
  const double n = v[ShearSums::n], M = v[ShearSums::mass];
  out.particles = n;
  for (int k = 0; k < 6; ++k) out.contact[k] = v[ShearSums::virial + k] / volume;
  if (n < 3 || M <= 0) {
    out.T = out.drift = out.slope = kNaN;
    return out;
  }
  const double ybar = v[ShearSums::my] / M;
  const double syy = v[ShearSums::myy] - M * ybar * ybar;
  Vec3 vbar{};
  for (int a = 0; a < 3; ++a) vbar[a] = v[ShearSums::mv + a] / M;
  // u_x = a + b y, mass-weighted least squares.
  const double b = syy > 0 ? (v[ShearSums::mvy + 0] - v[ShearSums::mv + 0] * ybar) / syy : 0.0;
  out.slope = b;
  out.drift = vbar[0];  // the profile at the centre of mass: the nominal profile has none
  // Central second moments, then the x rows about the fit: with c_x = v_x - a - b y
  // and c_j = v_j - vbar_j (j = y, z),
  //   sum m c_x c_x = S(vx vx) - b^2 syy   (S: moments about the means),
  //   sum m c_x c_j = S(vx vj) - b S(y vj).
  Sym6 central{};
  for (int c = 0; c < 6; ++c) central[c] = v[ShearSums::mvv + c] - M * vbar[kA[c]] * vbar[kB[c]];
  const double s_y_vy = v[ShearSums::mvy + 1] - v[ShearSums::mv + 1] * ybar;
  const double s_y_vz = v[ShearSums::mvy + 2] - v[ShearSums::mv + 2] * ybar;
  Sym6 k = central;
  k[kXX] -= b * b * syy;
  k[kXY] -= b * s_y_vy;
  k[kXZ] -= b * s_y_vz;
  const double fit2 = n / (n - 2.0), fit1 = n / (n - 1.0);
  for (int c : {kXX, kXY, kXZ}) k[c] *= fit2;
  for (int c : {kYY, kZZ, kYZ}) k[c] *= fit1;
  for (int c = 0; c < 6; ++c) out.kinetic[c] = k[c] / volume;
  out.T = (k[kXX] + k[kYY] + k[kZZ]) / (3.0 * M);
  return out;
}

std::uint64_t pair_key(long long tag_a, long long tag_b) {
  const auto lo = static_cast<std::uint64_t>(std::min(tag_a, tag_b));
  const auto hi = static_cast<std::uint64_t>(std::max(tag_a, tag_b));
  return (lo << 32) | (hi & 0xffffffffULL);
}

void LifetimeTracker::update(std::vector<std::uint64_t> keys, long long step) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (first_) {
    first_ = false;
    current_ = std::move(keys);
    return;
  }
  // Walk both sorted lists: gone pairs end, new pairs are born.
  std::size_t i = 0, j = 0;
  while (i < current_.size() || j < keys.size()) {
    if (j == keys.size() || (i < current_.size() && current_[i] < keys[j])) {
      auto it = born_.find(current_[i]);
      if (it != born_.end()) {
        lifetimes_.push_back(step - it->second);
        born_.erase(it);
      }
      ++i;
    } else if (i == current_.size() || keys[j] < current_[i]) {
      born_[keys[j]] = step;
      ++births_;
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
  current_ = std::move(keys);
}

ShearFixArgs parse_shear_fix_args(const std::string& style, const std::vector<std::string>& args) {
  ShearFixArgs a;
  if (args.size() < 3 || args[1] != "gammadot")
    throw ArgumentError(style, "expected: Nevery gammadot G [block N] [coord c-ID] [lifetimes yes|no] [file path.json]");
  a.nevery = parse_integer(style, "Nevery", args[0]);
  if (a.nevery < 1) throw ArgumentError(style, "Nevery = " + args[0] + " must be >= 1");
  a.gammadot = parse_number(style, "gammadot", args[2]);
  if (!(a.gammadot > 0) || !std::isfinite(a.gammadot))
    throw ArgumentError(style, "gammadot = " + args[2] + " must be > 0 and finite");
  for (std::size_t i = 3; i < args.size(); i += 2) {
    const std::string& key = args[i];
    if (i + 1 >= args.size()) throw ArgumentError(style, "keyword " + key + " needs a value");
    const std::string& val = args[i + 1];
    if (key == "block") {
      a.block = parse_integer(style, "block", val);
      if (a.block < 1) throw ArgumentError(style, "block = " + val + " must be >= 1");
    } else if (key == "coord") {
      a.coord_id = val;
    } else if (key == "lifetimes") {
      a.lifetimes = parse_yes_no(style, "lifetimes", val);
    } else if (key == "file") {
      a.file = val;
    } else {
      throw ArgumentError(style, "unknown keyword " + key + " (valid: block, coord, lifetimes, file)");
    }
  }
  return a;
}

namespace {

// MSER (White, Simulation 69, 323, 1997): the cut k of the first half that
// minimises the squared standard error of the tail's mean, sum (x - mean)^2 / (n - k)^2.
std::size_t mser_cut(const std::vector<double>& x, std::size_t last_start) {
  std::size_t best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k <= last_start; ++k) {
    const auto t = tail(x, k);
    double mean = 0;
    for (double v : t) mean += v;
    mean /= static_cast<double>(t.size());
    double ss = 0;
    for (double v : t) ss += (v - mean) * (v - mean);
    const double value = ss / (static_cast<double>(t.size()) * static_cast<double>(t.size()));
    if (value < best_value) {
      best_value = value;
      best = k;
    }
  }
  return best;
}

}  // namespace

TransientCut find_transient(const std::vector<double>& pyy_blocks, const std::vector<double>& pxy_blocks) {
  const std::size_t n = std::min(pyy_blocks.size(), pxy_blocks.size());
  TransientCut cut;
  if (n < kMinSteadyBlocks) return cut;
  const std::size_t last_start = std::min(n / 2, n - kMinSteadyBlocks);
  cut.first_block = std::max(mser_cut(pyy_blocks, last_start), mser_cut(pxy_blocks, last_start));
  auto flat = [&](const std::vector<double>& v) {
    const Estimate t = trend(tail(v, cut.first_block));
    return std::isfinite(t.error) && std::fabs(t.mean) <= 3.0 * t.error;
  };
  cut.steady = flat(pyy_blocks) && flat(pxy_blocks);
  return cut;
}

ShearRecorder::ShearRecorder(const ShearFixArgs& args) : args_(args) {
  const auto b = static_cast<std::size_t>(args.block);
  for (auto& s : p_) s = BlockSeries(b);
  for (auto& s : pk_) s = BlockSeries(b);
  t_ = slope_ = drift_ = z_ = rate_ = birth_rate_ = BlockSeries(b);
}

void ShearRecorder::add(const ShearSample& s, long long step) {
  if (first_step_ < 0) first_step_ = step;
  last_step_ = step;
  particles_ = s.particles;
  for (int c = 0; c < 6; ++c) {
    p_[c].add(s.kinetic[c] + s.contact[c]);
    pk_[c].add(s.kinetic[c]);
    running_[c] += s.kinetic[c] + s.contact[c];
  }
  t_.add(s.T);
  slope_.add(s.slope);
  drift_.add(s.drift);
  running_t_ += s.T;
  running_slope_ += s.slope;
  ++running_n_;
}

void ShearRecorder::add_coordination(const double* coord_vector, int size_vector) {
  z_.add(coord_vector[0]);
  rate_.add(coord_vector[size_vector - 1]);
}

void ShearRecorder::add_birth_rate(double rate) { birth_rate_.add(rate); }

void ShearRecorder::add_lifetimes(const std::vector<long long>& lifetimes_steps, std::size_t births) {
  lifetimes_.insert(lifetimes_.end(), lifetimes_steps.begin(), lifetimes_steps.end());
  births_ = births;
}

double ShearRecorder::vector(int i) const {
  if (i < 0 || i >= kVector) throw ArgumentError("fix bagnold/shear", "no vector element " + std::to_string(i + 1));
  if (running_n_ == 0) return 0.0;
  const double g2 = args_.gammadot * args_.gammadot;
  const double n = static_cast<double>(running_n_);
  switch (i) {
    case 0: return running_[kXX] / n / g2;
    case 1: return running_[kYY] / n / g2;
    case 2: return running_[kZZ] / n / g2;
    case 3: return -running_[kXY] / n / g2;
    case 4: return running_[kYY] != 0 ? -running_[kXY] / running_[kYY] : 0.0;
    case 5: return running_t_ / n / g2;
    case 6: return running_slope_ / n;
    default: return n;
  }
}

std::string ShearRecorder::json(double dt, double tc) const {
  const double g = args_.gammadot, g2 = g * g;
  const TransientCut cut = find_transient(p_[kYY].block_means(), p_[kXY].block_means());
  const std::size_t nblocks = p_[kYY].block_means().size();
  const std::size_t kept = nblocks > cut.first_block ? nblocks - cut.first_block : 0;
  auto est = [&](const BlockSeries& s, double scale) {
    auto v = tail(s.block_means(), cut.first_block);
    for (double& x : v) x *= scale;
    return estimate_json(schema::block_estimate(v), v.size());
  };
  auto ratio = [&](const BlockSeries& num, const BlockSeries& den, double scale) {
    const auto a = tail(num.block_means(), cut.first_block), b = tail(den.block_means(), cut.first_block);
    std::vector<double> r;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) r.push_back(scale * a[i] / b[i]);
    return estimate_json(schema::block_estimate(r), r.size());
  };
  const double sample_dt = args_.nevery * dt;
  const double block_strain = args_.block * sample_dt * g;
  Json j = Json::object();
  j["style"] = "fix bagnold/shear";
  j["samples"] = p_[kYY].samples();
  j["blocks"] = nblocks;
  j["dt"] = number(dt);
  j["nevery"] = args_.nevery;
  j["gammadot"] = number(g);
  j["tc"] = number(tc);
  j["particles"] = number(particles_);
  j["block_strain"] = number(block_strain);
  j["strain_sampled"] = number(static_cast<double>(p_[kYY].samples()) * sample_dt * g);
  j["transient"] = {{"blocks", cut.first_block},
                    {"strain", number(static_cast<double>(cut.first_block) * block_strain)},
                    {"steady", cut.steady},
                    {"rule", "MSER cut of P_yy and P_xy (the later), then no trend beyond 3 standard errors in either"}};
  j["blocks_kept"] = kept;
  j["Bxx"] = est(p_[kXX], 1.0 / g2);
  j["Byy"] = est(p_[kYY], 1.0 / g2);
  j["Bzz"] = est(p_[kZZ], 1.0 / g2);
  j["Bxy"] = est(p_[kXY], -1.0 / g2);
  j["Bxx_kinetic"] = est(pk_[kXX], 1.0 / g2);
  j["Byy_kinetic"] = est(pk_[kYY], 1.0 / g2);
  j["Bxy_kinetic"] = est(pk_[kXY], -1.0 / g2);
  j["mu"] = ratio(p_[kXY], p_[kYY], -1.0);
  j["T"] = est(t_, 1.0 / g2);
  j["gammadot_measured"] = est(slope_, 1.0);
  j["drift"] = est(drift_, 1.0);
  if (!args_.coord_id.empty()) {
    j["Z"] = est(z_, 1.0);
    j["collision_rate"] = est(rate_, 1.0);
  }
  if (args_.lifetimes) {
    j["birth_rate"] = est(birth_rate_, 1.0);
    Json lt = Json::object();
    lt["births"] = births_;
    lt["ended"] = lifetimes_.size();
    lt["resolution"] = number(sample_dt);
    if (!lifetimes_.empty()) {
      std::vector<double> t;
      for (long long s : lifetimes_) t.push_back(static_cast<double>(s) * dt);
      std::sort(t.begin(), t.end());
      double sum = 0;
      for (double x : t) sum += x;
      lt["mean"] = number(sum / static_cast<double>(t.size()));
      lt["median"] = number(t[t.size() / 2]);
      lt["p90"] = number(t[std::min(t.size() - 1, t.size() * 9 / 10)]);
      lt["max"] = number(t.back());
      if (tc > 0) {
        // Histogram in units of t_c: 0.1 t_c bins to 5 t_c, then one bin for the rest.
        std::vector<double> h(51, 0.0);
        std::size_t longer = 0;
        for (double x : t) {
          const auto bin = static_cast<std::size_t>(std::min(50.0, std::floor(x / tc / 0.1)));
          h[bin] += 1.0;
          if (x > 2.0 * tc) ++longer;
        }
        lt["mean_over_tc"] = number(sum / static_cast<double>(t.size()) / tc);
        lt["fraction_over_2tc"] = number(static_cast<double>(longer) / static_cast<double>(t.size()));
        lt["histogram_bin_tc"] = 0.1;
        lt["histogram"] = numbers(h);
      }
    }
    j["lifetimes"] = lt;
  }
  Json series = Json::object();
  auto col = [&](const BlockSeries& s, double scale) {
    std::vector<double> v = s.block_means();
    for (double& x : v) x *= scale;
    return numbers(v);
  };
  series["Bxx"] = col(p_[kXX], 1.0 / g2);
  series["Byy"] = col(p_[kYY], 1.0 / g2);
  series["Bzz"] = col(p_[kZZ], 1.0 / g2);
  series["Bxy"] = col(p_[kXY], -1.0 / g2);
  series["T"] = col(t_, 1.0 / g2);
  series["gammadot_measured"] = col(slope_, 1.0);
  series["drift"] = col(drift_, 1.0);
  if (!args_.coord_id.empty()) {
    series["Z"] = col(z_, 1.0);
    series["collision_rate"] = col(rate_, 1.0);
  }
  if (args_.lifetimes) series["birth_rate"] = col(birth_rate_, 1.0);
  j["block_series"] = series;
  return j.dump(1) + "\n";
}

}  // namespace bagnold::diagnostics
