// The local runner of a campaign: which runs are still to do, in what order,
// up to --jobs at once, each locked, checkpointed (ED) and recorded.
#include "campaign.hpp"

#include "campaign_estimate.hpp"
#include "chute_deck.hpp"

#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/core.h>

#include "bagnold/analysis/report.hpp"
#include "bagnold/analysis/result_file.hpp"
#include "bagnold/schema/atomic_file.hpp"
#include "bagnold/theory/contact.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "process.hpp"

namespace bagnold::apps {

namespace fs = std::filesystem;

bool run_is_complete(const std::string& result_path) {
  if (!fs::exists(result_path)) return false;
  try {
    return analysis::ResultFile::read(result_path).status() != schema::Status::failed;
  } catch (const analysis::ResultFileError&) {
    return false;  // unreadable: run it again (the new file replaces it atomically)
  }
}

namespace {
// A chute run's engine: its --engine, lammps when not given.
std::string chute_engine_of(const RunSpec& spec) {
  std::string engine = "lammps";
  for (std::size_t i = 0; i + 1 < spec.args.size(); ++i)
    if (spec.args[i] == "--engine") engine = spec.args[i + 1];
  return engine;
}
}  // namespace

bool chute_deck_changed(const std::string& result_path, const RunSpec& spec) {
  if (spec.kind != "chute") return false;
  const std::string engine = chute_engine_of(spec);
  if (engine == "ed") return false;  // no deck: the engine is this build's
  const bool stage = !spec.after.empty();
  return result_deck_changed(result_path, spec.from_state ? default_from_state_deck(engine)
                                          : stage         ? default_continue_deck()
                                                          : default_chute_deck(engine));
}

bool result_deck_changed(const std::string& result_path, const std::string& deck) {
  try {
    const auto r = analysis::ResultFile::read(result_path);
    // The physics fingerprint where the result has one; a result written
    // before it is current while its deck's bytes are.
    if (r.parameters().count("deck_physics_fingerprint"))
      return r.parameter_string("deck_physics_fingerprint") != deck_physics_fingerprint(deck);
    if (!r.parameters().count("deck_fingerprint")) return true;  // written before fingerprints: unknown deck
    return r.parameter_string("deck_fingerprint") != deck_fingerprint(deck);
  } catch (const analysis::ResultFileError&) {
    return true;
  }
}

std::string restart_of(const RunSpec& spec, const std::string& out_dir) {
  return (fs::path(out_dir) / "work" / (spec.id + ".restart")).string();
}

namespace {

// How a message names the run whose final state s starts from.
std::string source_of(const RunSpec& s) { return s.from_state ? "the run it starts from, " : "the stage it continues, "; }

// A complete stage (or run from a state) whose lower stage's restart is not the one it started from.
bool stage_is_stale(const std::string& result_path, const RunSpec& spec, const std::string& out_dir) {
  if (spec.after.empty()) return false;
  const std::string below = (fs::path(out_dir) / "work" / (spec.after + ".restart")).string();
  if (!fs::exists(below)) return false;  // nothing to compare with; the lower stage is not re-run for it
  const char* key = spec.from_state ? "state_in_fingerprint" : "restart_in_fingerprint";
  try {
    const auto r = analysis::ResultFile::read(result_path);
    if (!r.parameters().count(key)) return true;
    return r.parameter_string(key) != deck_fingerprint(below);
  } catch (const analysis::ResultFileError&) {
    return true;
  }
}

// ED runs checkpoint into DIR/work/<id>.ckpt every kCheckpointEvery collisions
// per particle; a run killed part-way resumes from it on the next invocation
// (bitwise identical to an uninterrupted run, tests/ed/test_checkpoint.cpp).
constexpr const char* kCheckpointEvery = "2000";
// ED chutes: every 10 tau of flow (~5-10 s of a narrow chute).
constexpr const char* kChuteCheckpointTau = "10";

// Every LAMMPS and ED chute writes a text dump <id>.dump beside its result,
// a frame every 20 tau of flow and the final state (the report's snapshot):
// 8 frames of ~73 kB (1208 spheres) for a quick chute of 140 tau, ~0.6 MB; no
// measurable time (a 12 tau chute: 26.7 s with 2 frames, 27.1 s without).
constexpr const char* kChuteDumpTau = "20";

std::string checkpoint_of(const RunSpec& s, const std::string& out_dir) {
  return (fs::path(out_dir) / "work" / (s.id + ".ckpt")).string();
}

// work/<id>.args: the arguments the run was started with, one per line (the
// rank count left out: it changes no result but the chaos of the trajectory).
// A checkpoint or result whose run had other arguments is not this run's.
std::string args_of(const RunSpec& s) {
  std::string out;
  for (std::size_t i = 0; i < s.args.size(); ++i) {
    if (s.args[i] == "--np" && i + 1 < s.args.size()) {
      ++i;
      continue;
    }
    out += s.args[i] + "\n";
  }
  return out;
}
std::string args_file(const RunSpec& s, const std::string& out_dir) {
  return (fs::path(out_dir) / "work" / (s.id + ".args")).string();
}
// "" (no record: a run from before the records, taken as it is), "same" or "other".
std::string recorded_args(const RunSpec& s, const std::string& out_dir) {
  std::ifstream in(args_file(s, out_dir));
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  return text.str() == args_of(s) ? "same" : "other";
}

std::vector<std::string> command_of(const RunSpec& s, const std::string& out_dir) {
  std::vector<std::string> cmd = s.args;
  if (s.kind == "ed") {
    const std::string ckpt = checkpoint_of(s, out_dir);
    if (fs::exists(ckpt) && recorded_args(s, out_dir) == "other") {
      // Made with other parameters (the preset changed): never merged into this run.
      fs::rename(ckpt, ckpt + ".other-parameters");
    }
    if (fs::exists(ckpt))
      cmd = {"ed", "--resume", ckpt};  // the checkpoint fixes the run's parameters
    cmd.insert(cmd.end(), {"--checkpoint", ckpt, "--checkpoint-every", kCheckpointEvery});
  }
  if (s.kind == "chute" && chute_engine_of(s) == "ed") {
    // Checkpointed every kChuteCheckpointTau of flow, resumed after a kill.
    const std::string ckpt = checkpoint_of(s, out_dir);
    if (fs::exists(ckpt) && recorded_args(s, out_dir) == "other") fs::rename(ckpt, ckpt + ".other-parameters");
    if (fs::exists(ckpt)) cmd.insert(cmd.end(), {"--resume", ckpt});
    cmd.insert(cmd.end(), {"--checkpoint", ckpt, "--checkpoint-every", kChuteCheckpointTau});
    if (!s.after.empty()) cmd.insert(cmd.end(), {"--restart-in", (fs::path(out_dir) / "work" / (s.after + ".restart")).string()});
  }
  if (s.kind == "chute" && s.from_state)  // the spheres of the run it starts from, in either engine
    cmd.insert(cmd.end(), {"--state-in", (fs::path(out_dir) / "work" / (s.after + ".restart")).string()});
  if (s.kind == "chute" && s.args.size() > 0 && std::find(s.args.begin(), s.args.end(), "--engine") == s.args.end()) {
    // Every LAMMPS chute keeps its final state: a ladder stage continues it.
    cmd.insert(cmd.end(), {"--restart-out", restart_of(s, out_dir)});
    if (!s.after.empty()) cmd.insert(cmd.end(), {"--restart-in", (fs::path(out_dir) / "work" / (s.after + ".restart")).string()});
  }
  // The engine cross-check from one state is one more sample of its source's flow: no snapshot of its own.
  if (s.kind == "chute" && chute_engine_of(s) != "liggghts" && !s.from_state)
    cmd.insert(cmd.end(), {"--dump", kChuteDumpTau});
  cmd.insert(cmd.end(), {"--out", (fs::path(out_dir) / (s.id + ".h5")).string(), "--format", "json"});
  return cmd;
}

std::string tail_of(const std::string& path, std::size_t max_lines = 3) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i)
    out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

void record_failure(const RunSpec& s, const std::string& out_dir, const std::string& reason) {
  analysis::ResultWriter w((fs::path(out_dir) / (s.id + ".h5")).string(), s.kind);
  w.set_status(schema::Status::failed, reason);
  for (std::size_t i = 1; i + 1 < s.args.size(); i += 2)
    if (s.args[i].rfind("--", 0) == 0) {
      const std::string& v = s.args[i + 1];
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (end != v.c_str() && *end == '\0')
        w.parameter(s.args[i].substr(2), d);
      else
        w.parameter(s.args[i].substr(2), v);
    }
  try {
    w.commit();
  } catch (const schema::WriteError& e) {
    // The folder is full or read-only: no later run could write either, so
    // the campaign stops here, naming the run, why it failed and the file.
    throw schema::WriteError("run " + s.id + " failed (" + reason + ") and its failure cannot be recorded: " + e.what());
  }
}

// Removes the temporary result files <id>.h5.tmp-<pid> a killed run of this
// invocation's runs left behind. Another job of the same campaign (a Slurm
// job beside this one) may be writing its own run's temporary right now:
// only this invocation's runs are touched, and none whose writer still lives.
void remove_stale_temporaries(const std::string& out_dir, const std::vector<const RunSpec*>& runs) {
  std::set<std::string> mine;
  for (const auto* s : runs) mine.insert(s->id + ".h5.tmp-");
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    const auto at = name.find(".h5.tmp-");
    if (at == std::string::npos || !mine.count(name.substr(0, at + 8))) continue;
    const long pid = std::strtol(name.c_str() + at + 8, nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == 0) continue;  // still being written
    std::error_code ec;
    fs::remove(e.path(), ec);
  }
}

}  // namespace

namespace {

struct Running {
  const RunSpec* spec;
  std::chrono::steady_clock::time_point start;
  std::string log;
  int lock_fd = -1;
};

// What a campaign does with each run of todo, in todo's order. A stage is
// run again when the stage below it is (its restart will change).
std::vector<RunPlan> plan_of(const std::vector<const RunSpec*>& todo, const Preset& preset, const std::string& out_dir) {
  std::vector<RunPlan> plans;
  std::set<std::string> rerun;
  auto has_pending_stage_above = [&](const RunSpec& s) {
    for (const auto& up : preset.runs)
      if (up.after == s.id && !run_is_complete((fs::path(out_dir) / (up.id + ".h5")).string())) return true;
    return false;
  };
  for (const auto* s : todo) {
    const auto path = (fs::path(out_dir) / (s->id + ".h5")).string();
    const bool complete = run_is_complete(path);
    RunPlan p{s, false, schema::Status::failed, "", !complete && fs::exists(path)};
    if (complete && recorded_args(*s, out_dir) == "other") p.why = "result was made with other parameters (the preset changed)";
    else if (complete && chute_deck_changed(path, *s)) p.why = "result is from another version of the chute deck";
    else if (complete && !s->after.empty() && rerun.count(s->after)) p.why = "the stage it continues is run again";
    else if (complete && stage_is_stale(path, *s, out_dir)) p.why = "the stage it continues has changed since";
    else if (complete && s->kind == "chute" && !fs::exists(restart_of(*s, out_dir)) && has_pending_stage_above(*s))
      p.why = "a stage above it needs its final state (restart), which is missing";
    if (complete && p.why.empty()) {
      p.skip = true;
      p.status = analysis::ResultFile::read(path).status();
    } else {
      rerun.insert(s->id);
    }
    plans.push_back(p);
  }
  return plans;
}

// The preset's runs, or those `only` names.
std::vector<const RunSpec*> selected(const Preset& preset, const std::vector<std::string>& only_ids) {
  const std::set<std::string> only(only_ids.begin(), only_ids.end());
  for (const auto& id : only)
    if (std::none_of(preset.runs.begin(), preset.runs.end(), [&](const RunSpec& s) { return s.id == id; }))
      throw UsageError("--run = '" + id + "' is not a run of preset " + preset.name + " (see --list)");
  std::vector<const RunSpec*> todo;
  for (const auto& s : preset.runs)
    if (only.empty() || only.count(s.id)) todo.push_back(&s);
  return todo;
}

// work/<id>.lock, locked (flock) for as long as the run or anything it started
// lives: the descriptor is inherited by the run and by its engine, so a second
// campaign in the same folder (or one started after this one was killed with
// its runs still going) sees the run as taken. -1 when another process holds
// it for longer than a run stopped by its campaign's death takes to end.
int lock_run(const RunSpec& s, const std::string& out_dir) {
  const std::string path = (fs::path(out_dir) / "work" / (s.id + ".lock")).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path);
  for (int attempt = 0; ::flock(fd, LOCK_EX | LOCK_NB) != 0; ++attempt) {
    if (attempt == 50) {
      ::close(fd);
      return -1;
    }
    ::usleep(100000);
  }
  return fd;
}

pid_t start_run(const RunSpec& s, const std::string& out_dir, const std::string& exe, int lock_fd) {
  const auto cmd = command_of(s, out_dir);
  analysis::write_file_atomically(args_file(s, out_dir), args_of(s));
  const std::string log = (fs::path(out_dir) / "logs" / (s.id + ".log")).string();
  const std::string json = (fs::path(out_dir) / "logs" / (s.id + ".json")).string();
  Launch launch;
  launch.argv.push_back(exe);
  launch.argv.insert(launch.argv.end(), cmd.begin(), cmd.end());
  launch.stdout_file = json;
  launch.stderr_file = log;
  // Its own process group, so that stopping the campaign stops the run and
  // the engine it launched; SIGTERM if the campaign dies without a chance to
  // stop it; the run and its engine inherit the lock.
  launch.own_group = true;
  launch.die_with_parent = true;
  launch.inherit_fd = lock_fd;
  return spawn(launch);
}

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int sig) { stop_signal = sig; }

// SIGINT, SIGTERM and SIGHUP stop the campaign between events (waitpid
// returns EINTR: no SA_RESTART); the previous handlers come back at the end.
class StopOnSignal {
 public:
  StopOnSignal() {
    stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = request_stop;
    sigemptyset(&sa.sa_mask);
    for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &sa, &old_[k]);
  }
  ~StopOnSignal() {
    for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &old_[k], nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[3];
};

// The outcome of a finished run from its result file; a run that left none is
// recorded as failed with its exit status and the tail of its log.
RunOutcome collect_run(const Running& r, int wstatus, const std::string& out_dir) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  const auto path = (fs::path(out_dir) / (r.spec->id + ".h5")).string();
  RunOutcome out{r.spec->id, schema::Status::failed, "", secs, false};
  const bool exited_ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
  bool have_file = false;
  try {
    const auto rf = analysis::ResultFile::read(path);
    out.status = rf.status();
    out.reason = rf.status_reason();
    have_file = true;
  } catch (const analysis::ResultFileError&) {
  }
  const bool write_fault = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 1 && !have_file;
  if ((!have_file || out.status == schema::Status::failed) && !write_fault) {
    // A checkpoint that could not be resumed (refused: exit 2) must not block
    // every later attempt. A run that stopped on an error of its own (exit 1:
    // e.g. a full disk or a read-only folder) keeps it, for the resume.
    const std::string ckpt = checkpoint_of(*r.spec, out_dir);
    if (r.spec->kind == "ed" && fs::exists(ckpt)) fs::rename(ckpt, ckpt + ".failed");
  }
  if (!have_file) {
    std::string reason = exited_ok ? "exited 0 but wrote no result file"
                         : WIFSIGNALED(wstatus) ? "killed by signal " + std::to_string(WTERMSIG(wstatus))
                                                : "exit status " + std::to_string(WEXITSTATUS(wstatus));
    const auto tail = tail_of(r.log);
    if (!tail.empty()) reason += ": " + tail;
    record_failure(*r.spec, out_dir, reason);
    out.status = schema::Status::failed;
    out.reason = reason;
  }
  return out;
}

}  // namespace

namespace {

// Stops every running run (its whole process group: the run and its engine)
// and waits for them; what they leave is a temporary, removed by the next
// campaign, and an ED checkpoint, resumed by it.
void stop_runs(std::map<pid_t, Running>& running, int sig, bool quiet) {
  if (!quiet)
    fmt::print(stderr, "campaign: {} received: stopping {} running run{}; finished results are kept, "
                       "a re-run resumes the rest\n", strsignal(sig), running.size(), running.size() == 1 ? "" : "s");
  for (const auto& [pid, r] : running) ::kill(-pid, SIGTERM);
  for (auto& [pid, r] : running) {
    int wstatus = 0;
    while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    ::close(r.lock_fd);
  }
  running.clear();
}

}  // namespace

namespace {

// One invocation of a campaign on this machine: the runs still to do, started
// up to --jobs at once as they become ready, and their outcomes.
class LocalRunner {
 public:
  LocalRunner(const Preset& preset, const CampaignOptions& o) : preset_(preset), o_(o), jobs_(std::max(1, o.jobs)) {}

  std::vector<RunOutcome> run() {
    const StopOnSignal stop_on_signal;
    prepare_folder();
    const auto todo = selected(preset_, o_.only);
    remove_stale_temporaries(o_.out_dir, todo);
    const auto plans = plan_of(todo, preset_, o_.out_dir);
    for (const auto& p : plans) {
      const RunCost c = estimate_run_cost(*p.spec);
      estimate_[p.spec->id] = c;
      if (p.skip)
        outcomes_.push_back({p.spec->id, p.status, "", 0, true});
      else
        pending_.push_back(p.spec);
    }
    order_longest_first(preset_, pending_);
    total_ = todo.size();
    const CampaignEstimate e = estimate_campaign(preset_, pending_, total_, jobs_);
    cpu_to_run_ = e.cpu_seconds;
    if (!o_.quiet) {
      // The first line: what is to run and how long it should take.
      fmt::print(stderr, "{} '{}' into {}: {}, {} MPI rank{} per chute\n", o_.label, preset_.name, o_.out_dir,
                 estimate_words(e), o_.np, o_.np == 1 ? "" : "s");
      for (const auto& p : plans)
        if (!p.why.empty()) fmt::print(stderr, "{:>24}: {}: run again\n", p.spec->id, p.why);
    }
    while (!pending_.empty() || !running_.empty()) {
      fail_stages_above_failures();
      start_ready();
      if (running_.empty()) {
        if (pending_.empty()) break;
        continue;  // what is left waits for a failed stage: recorded at the top
      }
      wait_for_one();
    }
    return outcomes_;
  }

 private:
  void prepare_folder() const {
    for (const auto& sub : {fs::path(), fs::path("logs"), fs::path("work")})
      fs::create_directories(fs::path(o_.out_dir) / sub);
    // Keep the preset beside its results: a report names what produced it.
    // Written whole or not at all, and not again when it is the same.
    const auto kept = (fs::path(o_.out_dir) / "preset.toml").string();
    const std::string text = read_whole_file(preset_.path);
    if (!fs::exists(kept) || read_whole_file(kept) != text) analysis::write_file_atomically(kept, text);
  }

  // measured / estimated wall time of the runs that ran to a result here (a
  // failure ends early, a run held elsewhere took no time here); 1 before any.
  double measured_over_estimated() const {
    double measured = 0, estimated = 0;
    for (const auto& r : outcomes_)
      if (!r.skipped && r.seconds > 0 && r.status != schema::Status::failed && r.status != kRunningElsewhere) {
        measured += r.seconds;
        estimated += estimate_.at(r.id).seconds_on_np;
      }
    return measured > 0 && estimated > 0 ? measured / estimated : 1.0;
  }

  // Wall time left: the running runs' rest and the pending runs, each
  // estimate scaled by measured_over_estimated, in the runner's schedule. A
  // stage above a failure will not run and costs nothing.
  double seconds_left() const {
    const double ratio = measured_over_estimated();
    const auto now = std::chrono::steady_clock::now();
    std::vector<PlannedRun> plan;
    for (const auto& [pid, r] : running_) {
      const double elapsed = std::chrono::duration<double>(now - r.start).count();
      plan.push_back({r.spec->id, "", std::max(0.0, estimate_.at(r.spec->id).seconds_on_np * ratio - elapsed)});
    }
    std::set<std::string> doomed = failed_;
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto* s : pending_)
        if (!s->after.empty() && doomed.count(s->after) && doomed.insert(s->id).second) grew = true;
    }
    for (const auto* s : pending_)
      if (!doomed.count(s->id)) plan.push_back({s->id, s->after, estimate_.at(s->id).seconds_on_np * ratio});
    return simulate_wall_seconds(plan, jobs_);
  }

  // One line per run ended: k of n runs, the estimated CPU time of the runs
  // ended here of the time to run, the wall time left.
  void finish(RunOutcome out) {
    if (out.status == schema::Status::failed) failed_.insert(out.id);
    outcomes_.push_back(out);
    cpu_done_ += estimate_.at(out.id).single_rank_seconds;
    if (o_.quiet) return;
    const double left = seconds_left();
    fmt::print(stderr, "[{}/{}] {}: {}{} ({:.0f} s; {} of {} done, {})\n", outcomes_.size(), total_, out.id,
               schema::to_string(out.status), out.reason.empty() ? "" : ": " + out.reason, out.seconds,
               cpu_words(cpu_done_), cpu_words(cpu_to_run_),
               pending_.empty() && running_.empty() ? std::string("nothing left")
                                                    : "about " + duration_words(left) + " left");
  }

  void fail(const RunSpec& s, const std::string& reason) {
    record_failure(s, o_.out_dir, reason);
    finish({s.id, schema::Status::failed, reason, 0, false});
  }

  // Stages above a failed stage fail without running.
  void fail_stages_above_failures() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (!(*it)->after.empty() && failed_.count((*it)->after)) {
        fail(**it, source_of(**it) + (*it)->after + ", failed");
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // A stage waits while the stage below it is still to run or running.
  bool waits_for_its_stage(const RunSpec& s) const {
    if (s.after.empty()) return false;
    return std::any_of(running_.begin(), running_.end(), [&](const auto& kv) { return kv.second.spec->id == s.after; }) ||
           std::any_of(pending_.begin(), pending_.end(), [&](const RunSpec* q) { return q->id == s.after; });
  }

  // Starts s, or records why it cannot start (the result is kept either way).
  void start(const RunSpec& s) {
    if (!s.after.empty() && !fs::exists(fs::path(o_.out_dir) / "work" / (s.after + ".restart")))
      return fail(s, source_of(s) + s.after + ", left no restart in " +
                         (fs::path(o_.out_dir) / "work").string() + " (run it first)");
    const int lock_fd = lock_run(s, o_.out_dir);
    if (lock_fd < 0)
      return finish({s.id, kRunningElsewhere,
                     "being run by another process (it holds " +
                         (fs::path(o_.out_dir) / "work" / (s.id + ".lock")).string() +
                         "); not started here, its result is kept when it ends",
                     0, false});
    pid_t pid;
    try {
      pid = start_run(s, o_.out_dir, exe_, lock_fd);
    } catch (const std::runtime_error& e) {
      ::close(lock_fd);
      return fail(s, e.what());  // a run that cannot be started fails alone; the others go on
    }
    running_[pid] = {&s, std::chrono::steady_clock::now(),
                     (fs::path(o_.out_dir) / "logs" / (s.id + ".log")).string(), lock_fd};
    if (!o_.quiet)
      fmt::print(stderr, "        {}: started{} ({} running, {} of {} done)\n", s.id,
                 s.kind == "ed" && fs::exists(checkpoint_of(s, o_.out_dir)) ? " from its checkpoint" : "",
                 running_.size(), outcomes_.size(), total_);
  }

  // Start what can start: a stage once the stage below it has its restart.
  void start_ready() {
    for (auto it = pending_.begin(); it != pending_.end() && static_cast<int>(running_.size()) < jobs_;) {
      if (waits_for_its_stage(**it)) {
        ++it;
        continue;
      }
      const RunSpec& s = **it;
      it = pending_.erase(it);
      start(s);
    }
  }

  // Waits for a run to end and records it; on a stop signal stops every run.
  void wait_for_one() {
    int wstatus = 0;
    const pid_t done = stop_signal ? -1 : waitpid(-1, &wstatus, 0);
    if (stop_signal) {
      stop_runs(running_, stop_signal, o_.quiet);
      throw Interrupted(stop_signal);
    }
    if (done < 0) {
      if (errno == EINTR) return;
      throw std::runtime_error("waitpid failed");
    }
    const auto rit = running_.find(done);
    if (rit == running_.end()) return;
    const Running r = rit->second;
    running_.erase(rit);
    ::close(r.lock_fd);
    finish(collect_run(r, wstatus, o_.out_dir));
  }

  const Preset& preset_;
  const CampaignOptions& o_;
  const int jobs_;
  const std::string exe_ = self_executable();
  std::vector<RunOutcome> outcomes_;
  std::vector<const RunSpec*> pending_;
  std::map<pid_t, Running> running_;
  std::set<std::string> failed_;  // this invocation's failures: the stages above them cannot start
  std::size_t total_ = 0;
  std::map<std::string, RunCost> estimate_;  // estimate_run_cost of each run
  double cpu_to_run_ = 0, cpu_done_ = 0;  // estimated CPU seconds: of the runs to run; of those ended here
};

}  // namespace

std::vector<RunPlan> plan_campaign(const Preset& preset, const CampaignOptions& o) {
  return plan_of(selected(preset, o.only), preset, o.out_dir);
}

std::vector<RunOutcome> run_campaign(const Preset& preset, const CampaignOptions& o) {
  return LocalRunner(preset, o).run();
}

}  // namespace bagnold::apps
