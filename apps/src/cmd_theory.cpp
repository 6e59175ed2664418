// bagnold theory: kinetic-theory Bagnold coefficients over a phi list.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "bagnold/theory/kinetic.hpp"
#include "bagnold/theory/pair_distribution.hpp"
#include "cli_support.hpp"
#include "commands.hpp"

namespace bagnold::apps {
namespace {

struct TheoryOptions {
  std::string phi = "0.52:0.58:0.01";
  std::string gc = "torquato";
  double en = 0.9;
  double et = 0.9;
  std::string format = "table";
  bool sensitivity = false;
};

struct Row {
  double phi, gc;
  theory::BagnoldCoefficients b;
  theory::Sensitivity s;
};

nlohmann::json to_json(const theory::BagnoldCoefficients& b) {
  return {{"T", b.T}, {"Bxx", b.Bxx}, {"Byy", b.Byy}, {"Bzz", b.Bzz}, {"Bxy", b.Bxy}};
}

void run_theory(const TheoryOptions& o) {
  const auto format = parse_format("--format", o.format,
                                   {OutputFormat::table, OutputFormat::csv, OutputFormat::json});
  const auto phis = parse_number_list("--phi", o.phi);
  const auto model = theory::make_contact_value_model(o.gc);
  // Everything is computed before anything is printed: a bad phi late in the
  // list leaves no partial table behind.
  if (o.sensitivity && format == OutputFormat::csv)
    throw UsageError("--sensitivity has no csv form: use --format table or json");
  std::vector<Row> rows;
  for (double phi : phis) {
    const double gc = (*model)(phi);
    rows.push_back({phi, gc, theory::bagnold_coefficients(phi, gc, o.en, o.et),
                    o.sensitivity ? theory::sensitivities(phi, gc, o.en, o.et) : theory::Sensitivity{}});
    if (!(phi >= 1e-6)) throw UsageError(fmt::format("--phi {:g} is outside the valid range 1e-6 <= phi < 0.64", phi));
    if (!(gc > 0 && gc <= 1e12))
      throw UsageError(fmt::format("g_c = {:g} at phi = {:g} (--gc {}) is outside the valid range 0 < g_c <= 1e12", gc, phi, o.gc));
    // Whatever else makes a result that is not a finite number is refused, naming the input.
    const auto& b = rows.back().b;
    for (const double v : {b.T, b.Bxx, b.Byy, b.Bzz, b.Bxy})
      if (!std::isfinite(v))
        throw UsageError(fmt::format("phi = {:g} with g_c = {:g} (--gc {}) gives a result that is not a finite number", phi, gc, o.gc));
  }
  switch (format) {
    case OutputFormat::json: {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& r : rows) {
        nlohmann::json row = {{"phi", r.phi}, {"gc", r.gc}, {"T", r.b.T}, {"Bxx", r.b.Bxx},
                              {"Byy", r.b.Byy}, {"Bzz", r.b.Bzz}, {"Bxy", r.b.Bxy}};
        if (o.sensitivity)
          row["sensitivity"] = {{"gc", to_json(r.s.to_gc)},
                                {"one_minus_en", to_json(r.s.to_one_minus_en)},
                                {"one_minus_et", to_json(r.s.to_one_minus_et)}};
        out.push_back(row);
      }
      fmt::print("{}\n", out.dump(2));
      break;
    }
    case OutputFormat::csv:
      fmt::print("phi,gc,T,Bxx,Byy,Bzz,Bxy\n");
      for (const auto& r : rows)
        fmt::print("{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}\n", r.phi, r.gc, r.b.T, r.b.Bxx,
                   r.b.Byy, r.b.Bzz, r.b.Bxy);
      break;
    case OutputFormat::table: {
      const auto dense = theory::dense_limit(o.en, o.et);
      fmt::print("# kinetic theory (Kumaran 2006), e_n = {}, e_t = {}, g_c: {}\n", o.en, o.et,
                 model->describe());
      fmt::print("# T in gammadot^2 d^2; B in m/d (normal: compression-positive)\n");
      if (o.en >= 0.99)
        fmt::print("# note: nearly elastic (1 - e_n = {:g}): T and the normal B grow like 1/(1 - e_n), B_xy like (1 - e_n)^-1/2; all diverge at e_n = 1\n",
                   1.0 - o.en);
      fmt::print("{:>7} {:>10} {:>8} {:>10} {:>10} {:>10} {:>10}\n", "phi", "g_c", "T", "B_xx",
                 "B_yy", "B_zz", "B_xy");
      for (const auto& r : rows)
        fmt::print("{:>7.4f} {:>10.4f} {:>8.4f} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.4f}\n", r.phi,
                   r.gc, r.b.T, r.b.Bxx, r.b.Byy, r.b.Bzz, r.b.Bxy);
      fmt::print("# dense limit (g_c -> inf): T = {:.4f}, B_xy/B_yy = {:.4f}\n", dense.T,
                 dense.Bxy_over_Byy);
      if (o.sensitivity) {
        fmt::print("# logarithmic sensitivities d ln B / d ln x\n");
        fmt::print("{:>7} {:>14} {:>8} {:>8} {:>8} {:>8}\n", "phi", "x", "T", "B_yy", "B_zz", "B_xy");
        for (const auto& r : rows)
          for (const auto& [name, d] : {std::pair{"g_c", r.s.to_gc}, std::pair{"1-e_n", r.s.to_one_minus_en},
                                        std::pair{"1-e_t", r.s.to_one_minus_et}})
            fmt::print("{:>7.4f} {:>14} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.4f}\n", r.phi, name, d.T, d.Byy, d.Bzz, d.Bxy);
      }
      break;
    }
  }
}

}  // namespace

void register_theory(CLI::App& app) {
  auto opts = std::make_shared<TheoryOptions>();
  auto* cmd = app.add_subcommand("theory", "Kinetic-theory Bagnold coefficients B_ij(phi, g_c, e_n, e_t)");
  cmd->add_option("--phi", opts->phi, "volume fractions: 0.56, 0.52,0.55 or start:stop:step (0 < phi < 0.64)")
      ->capture_default_str();
  cmd->add_option("--gc", opts->gc, "contact value model: torquato, a number, or a table file 'phi gc'")
      ->capture_default_str();
  cmd->add_option("--en", opts->en, "normal restitution, 0 < e_n < 1")->capture_default_str();
  cmd->add_option("--et", opts->et, "tangential restitution, -1 (smooth) <= e_t <= 1 (rough)")
      ->capture_default_str();
  cmd->add_option("--format", opts->format, "table|csv|json")->capture_default_str();
  cmd->add_flag("--sensitivity", opts->sensitivity, "also print d ln B / d ln x for x = g_c, 1-e_n, 1-e_t");
  refuse_empty_values(*cmd);
  cmd->callback([opts] { run_theory(*opts); });
}

}  // namespace bagnold::apps
