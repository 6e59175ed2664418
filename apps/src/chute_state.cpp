// bagnold chute: state transfer between engines (chute_run.hpp): restarts and
// their sidecars, a DE state read for the ED chute or the other DE engine.
#include "chute_run.hpp"

namespace bagnold::apps::chute {

namespace {

// One text dump of chute_state.lmp: the box along x and z, and one sphere a row.
struct DumpSpheres {
  double Lx = 0, Lz = 0, ylo = 0, yhi = 0;
  std::vector<ed::ChuteSphere> spheres;
};

DumpSpheres read_dump(const std::string& path, bool frozen) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("the DE state dump {} was not written", path));
  DumpSpheres d;
  std::string line;
  std::vector<std::string> cols;
  double bounds[3][2] = {};
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (auto& b : bounds) {
        std::getline(in, line);
        std::istringstream(line) >> b[0] >> b[1];
      }
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream words(line.substr(11));
      for (std::string w; words >> w;) cols.push_back(w);
      break;
    }
  }
  auto col = [&](const char* name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
  };
  const int x = col("x"), vx = col("vx"), wx = col("omegax"), rad = col("radius");
  if (x < 0 || rad < 0 || (!frozen && (vx < 0 || wx < 0)))
    throw std::runtime_error(fmt::format("{}: not a dump of chute_state.lmp (columns '{}')", path, line));
  d.Lx = bounds[0][1] - bounds[0][0];
  d.Lz = bounds[2][1] - bounds[2][0];
  d.ylo = bounds[1][0];
  d.yhi = bounds[1][1];
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<double> v;
    for (double value; words >> value;) v.push_back(value);
    if (v.empty()) continue;
    if (v.size() != cols.size()) throw std::runtime_error(fmt::format("{}: a row of {} values, not {}", path, v.size(), cols.size()));
    if (std::fabs(v[static_cast<std::size_t>(rad)] - 0.5) > 1e-12)
      throw std::runtime_error(fmt::format("{}: a sphere of diameter {:g}: the ED chute has d = 1 only", path,
                                           2 * v[static_cast<std::size_t>(rad)]));
    ed::ChuteSphere s;
    const auto at = [&](int c, int k) { return v[static_cast<std::size_t>(c + k)]; };
    s.r = {at(x, 0) - bounds[0][0], at(x, 1), at(x, 2) - bounds[2][0]};
    if (!frozen) {
      s.v = {at(vx, 0), at(vx, 1), at(vx, 2)};
      s.w = {at(wx, 0), at(wx, 1), at(wx, 2)};
    }
    s.frozen = frozen;
    d.spheres.push_back(s);
  }
  return d;
}

// The base and the flowing spheres of the DE chute restart `restart`, read
// by bagnold-lmp (chute_state.lmp) in dir, checked against the preset's box.
std::pair<DumpSpheres, DumpSpheres> read_de_state(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir,
                                                  const std::string& restart, const char* flag) {
  Launch launch;
  launch.cwd = dir.path();
  launch.argv = {state_reader(o), "-in", fs::absolute(default_state_deck()).string(), "-log",
                 "log.lammps", "-echo", "none", "-var", "restart_in", fs::absolute(restart).string(),
                 "-var", "base", dir.path() + "/base.dump", "-var", "flow", dir.path() + "/flow.dump"};
  launch.stdout_file = launch.stderr_file = dir.path() + "/screen.txt";
  launch.die_with_parent = true;
  const Exit ended = run(launch);
  if (ended.stopped_by) {
    dir.remove_if_temporary();
    throw Interrupted(ended.stopped_by);
  }
  if (!ended.ok())
    throw std::runtime_error(fmt::format("reading {} {} with {} failed ({}); see {}/screen.txt", flag, restart,
                                         launch.argv[0], ended.describe(), dir.path()));
  DumpSpheres base = read_dump(dir.path() + "/base.dump", true);
  DumpSpheres flow = read_dump(dir.path() + "/flow.dump", false);
  if (std::fabs(flow.Lx - plan.preset.Lx) > 1e-9 || std::fabs(flow.Lz - plan.preset.Lz) > 1e-9)
    throw UsageError(fmt::format("{} {}: a box of {:g} x {:g} d, not --preset {}'s {:g} x {:g} d", flag, restart,
                                 flow.Lx, flow.Lz, o.preset, plan.preset.Lx, plan.preset.Lz));
  return {std::move(base), std::move(flow)};
}

}  // namespace

// A restart kept by --restart-out has a sidecar <restart>.json naming the
// chute it holds; a stage must continue it with the same geometry, angle and
// k_n (the deck takes the box from the restart but the bulk from the preset).
std::string sidecar_of(const std::string& restart) { return restart + ".json"; }

void refuse_packing_flags(const ChuteOptions& o, const std::string& start) {
  if (!o.u_surface_given && !o.seed_given) return;
  const bool both = o.u_surface_given && o.seed_given;
  throw UsageError(fmt::format("{}: {} a packing, and {} continues one",
                               both ? "--u-surface and --seed" : o.u_surface_given ? "--u-surface" : "--seed",
                               both ? "they build" : "it builds", start));
}

void check_restart_matches(const ChuteOptions& o) {
  std::ifstream in(sidecar_of(o.restart_in));
  if (!in) return;  // a restart from elsewhere: the user vouches for it
  nlohmann::json side;
  try {
    side = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw UsageError(fmt::format("--restart-in {}: its sidecar {} is not valid JSON", o.restart_in,
                                 sidecar_of(o.restart_in)));
  }
  const std::string preset = side.value("preset", std::string());
  const double theta = side.value("theta", std::nan("")), kn = side.value("kn", std::nan(""));
  if (preset != o.preset)
    throw UsageError(fmt::format("--restart-in {} holds a chute of geometry '{}', not --preset {}", o.restart_in,
                                 preset, o.preset));
  if (!(std::fabs(theta - o.theta) < 1e-9))
    throw UsageError(fmt::format("--restart-in {} holds a chute at theta = {:g} deg, not --theta {:g}", o.restart_in,
                                 theta, o.theta));
  if (!(std::fabs(kn / o.kn_from - 1) < 1e-9))
    throw UsageError(fmt::format("--restart-in {} holds a chute at k_n = {:g}, not --kn-from {:g}", o.restart_in, kn,
                                 o.kn_from));
}

// The bagnold-lmp that reads a DE restart: --lmp unless that is another engine's.
std::string state_reader(const ChuteOptions& o) {
  return o.lmp.empty() || o.engine == "liggghts" ? default_lmp() : o.lmp;
}

// --state-in must hold this very chute (geometry, angle, stiffness,
// restitution): the cross-check compares two engines from one state, so a
// restart without the sidecar that names its chute is refused, not vouched for.
void check_state_matches(const ChuteOptions& o) {
  if (!fs::is_regular_file(o.state_in))
    throw UsageError(fmt::format("--state-in {}: no such restart file", o.state_in));
  std::ifstream in(sidecar_of(o.state_in));
  if (!in)
    throw UsageError(fmt::format("--state-in {}: no sidecar {} naming the chute it holds (expected a restart kept by "
                                 "bagnold chute --restart-out, e.g. a campaign's work/<id>.restart)",
                                 o.state_in, sidecar_of(o.state_in)));
  nlohmann::json side;
  try {
    side = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw UsageError(fmt::format("--state-in {}: its sidecar {} is not valid JSON", o.state_in, sidecar_of(o.state_in)));
  }
  const std::string preset = side.value("preset", std::string());
  if (preset != o.preset)
    throw UsageError(fmt::format("--state-in {} holds a chute of geometry '{}', not --preset {}", o.state_in, preset,
                                 o.preset));
  for (const auto& [key, flag, want] : {std::tuple{"theta", "--theta", o.theta}, std::tuple{"kn", "--kn", o.kn},
                                        std::tuple{"en", "--en", o.en}, std::tuple{"et", "--et", o.et}}) {
    const double have = side.value(key, std::nan(""));
    if (!(std::fabs(have - want) <= 1e-9 * std::fabs(want)))
      throw UsageError(fmt::format("--state-in {} holds a chute at {} = {:g}, not {} {:g}", o.state_in, key, have, flag,
                                   want));
  }
}

void check_ed_state_matches(const ChuteOptions& o, const ChutePlan& plan) {
  if (!fs::is_regular_file(o.ed_state_in))
    throw UsageError(fmt::format("--ed-state-in {}: no such ED chute checkpoint", o.ed_state_in));
  EdChute::Spheres s;
  try {
    s = EdChute::spheres_in(o.ed_state_in);
  } catch (const ed::CheckpointError& e) {
    throw UsageError(fmt::format("--ed-state-in: {} (expected an ED chute checkpoint: bagnold chute --engine ed "
                                 "--checkpoint, or a window's w<k>.ckpt)",
                                 e.what()));
  }
  const auto& c = s.config;
  const Preset& p = plan.preset;
  for (const auto& [key, flag, have, want] :
       {std::tuple{"theta", "--theta", c.theta, o.theta}, std::tuple{"e_n", "--en", c.restitution.en, o.en},
        std::tuple{"e_t", "--et", c.restitution.et, o.et}, std::tuple{"L_x", "--preset", c.geometry.Lx, p.Lx},
        std::tuple{"L_z", "--preset", c.geometry.Lz, p.Lz}, std::tuple{"H", "--preset", c.geometry.H, p.H},
        std::tuple{"the base thickness", "the decks' base_cut", c.geometry.base_cut, kDeckBaseCut}})
    if (!(std::fabs(have - want) <= 1e-9 * std::fabs(want)))
      throw UsageError(fmt::format("--ed-state-in {} holds an ED chute with {} = {:g}, not {:g} of {}{}", o.ed_state_in,
                                   key, have, want, flag, std::string(flag) == "--preset" ? " " + o.preset : ""));
  if (s.spheres.empty()) throw UsageError(fmt::format("--ed-state-in {} holds no spheres", o.ed_state_in));
}

// Copies from to to through the checked atomic writer, so `to` is either
// absent, the old file or the whole new one, never a part on a full disk.
void copy_atomically(const std::string& from, const std::string& to) {
  schema::write_file_atomically(to, read_whole_file(from));
}

// --restart-out: the final state and its sidecar naming the chute it holds.
void keep_restart(const ChuteOptions& o, const RunDir& dir) {
  const std::string restart = dir.path() + "/chute.restart";
  if (!fs::exists(restart)) throw std::runtime_error(fmt::format("the run wrote no restart ({})", restart));
  copy_atomically(restart, o.restart_out);
  const nlohmann::json side = {{"preset", o.preset}, {"theta", o.theta}, {"kn", o.kn}, {"en", o.en}, {"et", o.et}};
  analysis::write_file_atomically(sidecar_of(o.restart_out), side.dump(1) + "\n");
}

// The spheres of a DE chute restart (its base frozen), overlaps removed.
std::vector<ed::ChuteSphere> de_state(const ChuteOptions& o, const ChutePlan& plan, ed::OverlapRemoval& removed) {
  const RunDir dir(o.workdir, o.keep, "bagnold-chute");
  auto [base, flow] = read_de_state(o, plan, dir, o.restart_in, "--restart-in");
  dir.remove_if_temporary();
  std::vector<ed::ChuteSphere> spheres = base.spheres;
  spheres.insert(spheres.end(), flow.spheres.begin(), flow.spheres.end());
  removed = ed::remove_overlaps(spheres, plan.preset.Lx, plan.preset.Lz);
  return spheres;
}

namespace {
// The spheres of an ED chute checkpoint as the two groups of a DE state: the
// box of its geometry along x and z, along y from below the lowest sphere to
// above the highest (the decks' y boundary is shrink-wrapped above).
std::pair<DumpSpheres, DumpSpheres> ed_state(const ChuteOptions& o) {
  const auto s = EdChute::spheres_in(o.ed_state_in);
  DumpSpheres base, flow;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& sp : s.spheres) {
    (sp.frozen ? base : flow).spheres.push_back(sp);
    lo = std::min(lo, sp.r[1]), hi = std::max(hi, sp.r[1]);
  }
  for (auto* d : {&base, &flow}) {
    d->Lx = s.config.geometry.Lx;
    d->Lz = s.config.geometry.Lz;
    d->ylo = std::min(0.0, lo - 0.5);
    d->yhi = hi + 0.5;
  }
  return {base, flow};
}
}  // namespace

// --state-in (a DE restart) or --ed-state-in (an ED chute checkpoint) as the
// data file both DE engines read (dir/state.data): the base spheres type 2,
// frozen by the decks, the flowing spheres type 1 with their velocities and
// spins; d = 1, m = 1. No contact history: a data file has none, so both
// engines start their shear springs at zero (hard spheres touch without
// overlap, so from an ED state the contacts start at zero force too).
void write_state_data(const ChuteOptions& o, const ChutePlan& plan, const RunDir& dir) {
  const auto [base, flow] = plan.from_ed_state ? ed_state(o) : read_de_state(o, plan, dir, o.state_in, "--state-in");
  constexpr double kDensity = 6.0 / kPi;  // m = 1 for d = 1
  const std::size_t n = base.spheres.size() + flow.spheres.size();
  std::string text = fmt::format("bagnold chute {} {} (base type 2, flow type 1)\n\n{} atoms\n2 atom types\n\n"
                                 "0 {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms\n\n",
                                 plan.from_ed_state ? "--ed-state-in" : "--state-in",
                                 fs::absolute(plan.from_ed_state ? o.ed_state_in : o.state_in).string(), n, flow.Lx, flow.ylo, flow.yhi, flow.Lz);
  std::size_t id = 0;
  for (const auto* d : {&base, &flow})
    for (const auto& s : d->spheres)
      text += fmt::format("{} {} 1 {:.17g} {:.17g} {:.17g} {:.17g}\n", ++id, d == &base ? 2 : 1, kDensity, s.r[0],
                          s.r[1], s.r[2]);
  text += "\nVelocities\n\n";
  id = 0;
  for (const auto* d : {&base, &flow})
    for (const auto& s : d->spheres)
      text += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", ++id, s.v[0], s.v[1], s.v[2], s.w[0],
                          s.w[1], s.w[2]);
  analysis::write_file_atomically(dir.path() + "/state.data", text);
}

}  // namespace bagnold::apps::chute
