#pragma once
// The summary of one run, typed, with one field table per route. The table
// is the single list of what a summary holds: its name (the key of the
// command's `--format json`, of the result file's /summary attributes and of
// what `bagnold report` reads), its unit and its member. The JSON and HDF5
// writers and the readers walk it; nothing spells a key twice.
//
// Not measured is NaN (JSON null); an Estimate is the pair <name>, <name>_err.
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "bagnold/schema/estimate.hpp"
#include "bagnold/schema/status.hpp"

namespace bagnold::schema {

// An estimate not measured (a check not made).
inline constexpr Estimate kUnmeasured{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};

// Where a field is written: everywhere; only in the command's JSON (where the
// result went); or as the result file's root attribute (status, its reason).
enum class Place { everywhere, json_only, root };

template <class S>
struct Field {
  using Member =
      std::variant<double S::*, Estimate S::*, std::int64_t S::*, bool S::*, std::string S::*, Status S::*>;
  const char* name;
  const char* unit;  // "1" for a pure number, "" for text and flags
  Member member;
  Place place = Place::everywhere;
};

// A sheared ED run (bagnold ed, shared/SPEC.md "ED model"). Lengths in
// collisions per particle; stresses as Bagnold coefficients B = P/gammadot^2
// (m = d = 1), temperatures in gammadot^2 d^2.
struct EdSummary {
  Status status = Status::failed;
  std::string reason;
  double phi = 0, en = 0, et = 0, shear = 0, tc = 0;
  std::int64_t n = 0, seed = 0;
  double equilibrate = 0, average = 0;
  std::int64_t collisions = 0;
  double collisions_per_s = 0, cpu_collisions_per_s = 0, time = 0;
  Estimate T, Trot, Bxx, Byy, Bzz, Bxy, Bxx_over_Byy, Z, collision_rate;
  // mu = B_xy/B_yy block by block: both stresses come from the same
  // collisions, so its error is far below the one B_xy and B_yy give apart.
  Estimate mu;
  Estimate gc_collision, gc_rdf, gc_rdf_fine, gc_rdf_quadratic, gc_flux;
  Estimate contact_speed_ratio, contact_approaching;
  double gc_torquato = 0;
  std::int64_t blocks = 0;
  double gc_over_torquato = 0, gc_agreement = 0, Q6 = 0, q6 = 0;
  bool ordered = false;
  std::int64_t overlaps = 0;
  double max_overlap = 0, tc_fraction = 0, dissipation = 0, strain = 0, collisions_per_strain = 0;
  // The blocking check of the block errors (blocking.hpp): <key>_err_plateau
  // is the plateau of the error as blocks double, with its uncertainty
  // (NaN: no plateau in these blocks), <key>_err_understated that a blocking
  // level exceeds the reported error beyond 2 of its uncertainties.
  Estimate Bxx_err_plateau = kUnmeasured, Byy_err_plateau = kUnmeasured, Bzz_err_plateau = kUnmeasured,
           Bxy_err_plateau = kUnmeasured, Z_err_plateau = kUnmeasured;
  bool Bxx_err_understated = false, Byy_err_understated = false, Bzz_err_understated = false,
       Bxy_err_understated = false, Z_err_understated = false;
};
const std::vector<Field<EdSummary>>& ed_fields();

// A DE chute run (bagnold chute): bulk averages over the measurement's blocks
// (fix bagnold/slab), in m = d = g = 1 units (tau = sqrt(d/g)).
struct ChuteSummary {
  Status status = Status::failed;
  std::string reason;
  double theta = 0, kn = 0, kn_start = 0, en = 0, et = 0;
  std::string preset, engine;
  std::int64_t np = 0;
  Estimate phi, ux, gammadot, Bxx, Byy, Bzz, Bxy, Z, force_ratio, force_ratio_multi, collision_rate;
  Estimate stress_ratio, tan_theta_check, ux_trend;
  double ux_change = 0, surface = 0, bulk_lo = 0, bulk_hi = 0;
  // SPEC's steady test (analysis/steady.hpp): the force balance's tolerance
  // max(3 sigma, 1 %), and the signed relative changes of the bulk u_x and
  // gammadot over the window (each with its error).
  double force_balance_tolerance = 0;
  Estimate ux_window_change, gammadot_change;
  std::int64_t samples = 0;
  double time_sampled = 0, wall_seconds = 0;
  std::string workdir, out;
  // The blocking check of the block errors, as EdSummary's (stress_ratio is mu).
  Estimate phi_err_plateau = kUnmeasured, Bxx_err_plateau = kUnmeasured, Byy_err_plateau = kUnmeasured,
           Bzz_err_plateau = kUnmeasured, Bxy_err_plateau = kUnmeasured, Z_err_plateau = kUnmeasured,
           stress_ratio_err_plateau = kUnmeasured;
  bool phi_err_understated = false, Bxx_err_understated = false, Byy_err_understated = false,
       Bzz_err_understated = false, Bxy_err_understated = false, Z_err_understated = false,
       stress_ratio_err_understated = false;
};
const std::vector<Field<ChuteSummary>>& chute_fields();

// A DE homogeneous-shear run (bagnold shear --engine lammps, shared/SPEC.md
// "DE homogeneous shear"): soft spheres at a fixed phi in a Lees-Edwards box,
// in units m = d = gammadot = 1; measured as a sheared ED run is, over the
// blocks after the transient the run found. Its stiffness is t_c gammadot;
// kn_chute is the chute stiffness (mg/d) of the same t_c gammadot at the
// chute shear rate chute_gammadot (in (g/d)^1/2).
struct ShearSummary {
  Status status = Status::failed;
  std::string reason;
  std::string engine;
  double phi = 0, en = 0, et = 0, kn = 0, tc_gd = 0, kn_chute = 0, chute_gammadot = 0, dt_fraction = 0;
  std::int64_t n = 0, seed = 0, np = 0;
  double strain_equil = 0, strain_sampled = 0, transient_strain = 0;
  std::int64_t blocks = 0;
  Estimate T, Bxx, Byy, Bzz, Bxy, mu, I, gammadot_measured, drift, Z, collision_rate, gc_collision;
  double lifetime_over_tc = 0, lifetime_fraction_over_2tc = 0;
  bool binary = false;
  double particle_steps_per_s = 0, wall_seconds = 0;
  // The estimates whose block error the blocking analysis raised (comma-separated; "" none).
  std::string errors_raised;
  std::string workdir, out;
};
const std::vector<Field<ShearSummary>>& shear_fields();

// The names of every key a table writes (an Estimate gives two), in table order.
template <class S>
std::vector<std::string> key_names(const std::vector<Field<S>>& fields) {
  std::vector<std::string> keys;
  for (const auto& f : fields) {
    keys.emplace_back(f.name);
    if (std::holds_alternative<Estimate S::*>(f.member)) keys.push_back(std::string(f.name) + "_err");
  }
  return keys;
}

}  // namespace bagnold::schema

namespace bagnold::schema {

// Calls fn with a reference to the field's member of s (double, Estimate,
// std::int64_t, bool, std::string or Status; const when s is).
template <class S, class T, class F>
void visit_field(const Field<S>& field, T& s, F&& fn) {
  std::visit([&](auto member) { fn(s.*member); }, field.member);
}

}  // namespace bagnold::schema
