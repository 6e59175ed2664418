// bagnold contact: spring-dashpot parameters for target restitution (Silbert contact).
#include <memory>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "bagnold/theory/contact.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace bagnold::apps {
namespace {

struct ContactOptions {
  double kn = 2e5;
  double en = 0.9;
  double et = 0.9;
  std::string kt_ratio = "2/7";
  double dt_fraction = 50.0;
  std::string format = "table";
};

// LAMMPS' gran/hooke/history refuses xmu > 1e4; 1e4 never caps a contact in
// these flows (|F_t|/|F_n| stays O(1)), so it stands for "no Coulomb limit".
constexpr double kNoCoulombXmu = 1e4;

void run_contact(const ContactOptions& o) {
  const auto format = parse_format("--format", o.format, {OutputFormat::table, OutputFormat::json});
  const double ratio = parse_ratio("--kt-ratio", o.kt_ratio);
  if (!(o.kn > 0 && o.kn <= 1e15))
    throw UsageError(fmt::format("--kn: k_n = {:g} is outside the valid range 0 < k_n <= 1e15 mg/d", o.kn));
  // As bagnold chute: beyond 1e4 steps per contact dt only loses digits (1e308 gave a denormal dt).
  if (!(o.dt_fraction >= 1 && o.dt_fraction <= 1e4))
    throw UsageError(fmt::format("--dt-fraction {:g}: expected 1 <= dt_fraction <= 1e4 (dt = t_c / dt_fraction)",
                                 o.dt_fraction));
  const auto c = theory::silbert_contact(o.kn, o.en, o.et, ratio);
  const double dt = theory::recommended_timestep(c.t_c, o.dt_fraction);
  const std::string pair_style = fmt::format("pair_style gran/hooke/history {:.10g} {:.10g} {:.10g} {:.10g} {:g} 1",
                                             c.kn, c.kt, c.gamma_n, c.gamma_t, kNoCoulombXmu);
  if (format == OutputFormat::json) {
    nlohmann::json out = {{"kn", c.kn},       {"kt", c.kt}, {"gamma_n", c.gamma_n},
                          {"gamma_t", c.gamma_t}, {"t_c", c.t_c}, {"dt", dt},
                          {"en", c.en},       {"et", c.et}, {"pair_style", pair_style}};
    fmt::print("{}\n", out.dump(2));
    return;
  }
  fmt::print("# linear spring-dashpot (Silbert 2001), identical solid spheres, m = d = 1\n");
  fmt::print("k_n      = {:.6g} mg/d\n", c.kn);
  fmt::print("k_t      = {:.6g} mg/d  (k_t/k_n = {:.6g})\n", c.kt, c.kn > 0 ? c.kt / c.kn : 0.0);
  fmt::print("gamma_n  = {:.6g}\n", c.gamma_n);
  fmt::print("gamma_t  = {:.6g}\n", c.gamma_t);
  fmt::print("e_n, e_t = {}, {}  (exact integration; velocity Verlet shifts them, see docs/accuracy.md)\n", c.en, c.et);
  fmt::print("t_c      = {:.6g} tau\n", c.t_c);
  fmt::print("dt       = {:.6g} tau  (t_c/{:g})\n", dt, o.dt_fraction);
  fmt::print("{}\n", pair_style);
}

}  // namespace

void register_contact(CLI::App& app) {
  auto opts = std::make_shared<ContactOptions>();
  auto* cmd = app.add_subcommand("contact", "Spring-dashpot damping, contact time and time step for target e_n, e_t");
  cmd->add_option("--kn", opts->kn, "normal stiffness k_n in mg/d (> 0)")->capture_default_str();
  cmd->add_option("--en", opts->en, "normal restitution, 0 < e_n <= 1")->capture_default_str();
  cmd->add_option("--et", opts->et, "tangential restitution, -1 (smooth) or 0 < e_t <= e_t,max(k_t)")
      ->capture_default_str();
  cmd->add_option("--kt-ratio", opts->kt_ratio, "k_t/k_n, a number or fraction")->capture_default_str();
  cmd->add_option("--dt-fraction", opts->dt_fraction, "time step dt = t_c / this (>= 1)")->capture_default_str();
  cmd->add_option("--format", opts->format, "table|json")->capture_default_str();
  refuse_empty_values(*cmd);
  cmd->callback([opts] { run_contact(*opts); });
}

}  // namespace bagnold::apps
