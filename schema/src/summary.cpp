#include "bagnold/schema/summary.hpp"

namespace bagnold::schema {

const std::vector<Field<EdSummary>>& ed_fields() {
  using S = EdSummary;
  static const std::vector<Field<S>> fields = {
      {"status", "", &S::status, Place::root},
      {"reason", "", &S::reason, Place::root},
      {"phi", "1", &S::phi},
      {"n", "1", &S::n},
      {"en", "1", &S::en},
      {"et", "1", &S::et},
      {"shear", "1/t", &S::shear},
      {"tc", "1/gammadot", &S::tc},
      {"seed", "1", &S::seed},
      {"equilibrate", "collisions/particle", &S::equilibrate},
      {"average", "collisions/particle", &S::average},
      {"collisions", "1", &S::collisions},
      {"collisions_per_s", "1/s", &S::collisions_per_s},
      {"cpu_collisions_per_s", "1/s", &S::cpu_collisions_per_s},
      {"time", "d (m/T0)^1/2", &S::time},
      {"T", "gammadot^2 d^2", &S::T},
      {"Trot", "gammadot^2 d^2", &S::Trot},
      {"Bxx", "m/d", &S::Bxx},
      {"Byy", "m/d", &S::Byy},
      {"Bzz", "m/d", &S::Bzz},
      {"Bxy", "m/d", &S::Bxy},
      {"Bxx_over_Byy", "1", &S::Bxx_over_Byy},
      {"Z", "1", &S::Z},
      {"collision_rate", "gammadot", &S::collision_rate},
      {"gc_collision", "1", &S::gc_collision},
      {"gc_rdf", "1", &S::gc_rdf},
      {"gc_rdf_fine", "1", &S::gc_rdf_fine},
      {"gc_rdf_quadratic", "1", &S::gc_rdf_quadratic},
      {"gc_flux", "1", &S::gc_flux},
      {"contact_speed_ratio", "1", &S::contact_speed_ratio},
      {"contact_approaching", "1", &S::contact_approaching},
      {"gc_torquato", "1", &S::gc_torquato},
      {"blocks", "1", &S::blocks},
      {"gc_over_torquato", "1", &S::gc_over_torquato},
      {"gc_agreement", "1", &S::gc_agreement},
      {"Q6", "1", &S::Q6},
      {"q6", "1", &S::q6},
      {"ordered", "", &S::ordered},
      {"overlaps", "1", &S::overlaps},
      {"max_overlap", "d", &S::max_overlap},
      {"tc_fraction", "1", &S::tc_fraction},
      {"dissipation", "m/d gammadot", &S::dissipation},
      {"strain", "1", &S::strain},
      {"collisions_per_strain", "1", &S::collisions_per_strain},
  };
  return fields;
}

const std::vector<Field<ChuteSummary>>& chute_fields() {
  using S = ChuteSummary;
  static const std::vector<Field<S>> fields = {
      // The run: which engine, geometry and contact, on how many ranks.
      {"engine", "", &S::engine},
      {"preset", "", &S::preset},
      {"theta", "deg", &S::theta},
      {"kn", "mg/d", &S::kn},
      {"kn_start", "mg/d", &S::kn_start},
      {"en", "1", &S::en},
      {"et", "1", &S::et},
      {"np", "1", &S::np},
      {"status", "", &S::status, Place::root},
      {"status_reason", "", &S::reason, Place::root},
      // The bulk, block by block (fix bagnold/slab, compute bagnold/coord and bagnold/forceratio).
      {"phi", "1", &S::phi},
      {"ux", "(g d)^1/2", &S::ux},
      {"gammadot", "1/tau", &S::gammadot},
      {"Bxx", "m/d", &S::Bxx},
      {"Byy", "m/d", &S::Byy},
      {"Bzz", "m/d", &S::Bzz},
      {"Bxy", "m/d", &S::Bxy},
      {"Z", "1", &S::Z},
      {"force_ratio", "1", &S::force_ratio},
      {"force_ratio_multi", "1", &S::force_ratio_multi},
      {"collision_rate", "1/tau", &S::collision_rate},
      {"stress_ratio", "1", &S::stress_ratio},
      {"tan_theta_check", "1", &S::tan_theta_check},
      {"ux_trend", "(g d)^1/2 per block", &S::ux_trend},
      {"ux_change", "1", &S::ux_change},
      {"surface", "d", &S::surface},
      {"bulk_lo", "d", &S::bulk_lo},
      {"bulk_hi", "d", &S::bulk_hi},
      {"samples", "1", &S::samples},
      {"time_sampled", "tau", &S::time_sampled},
      {"wall_seconds", "s", &S::wall_seconds},
      {"workdir", "", &S::workdir},
      {"out", "", &S::out, Place::json_only},
  };
  return fields;
}

const std::vector<Field<ShearSummary>>& shear_fields() {
  using S = ShearSummary;
  static const std::vector<Field<S>> fields = {
      {"engine", "", &S::engine},
      {"status", "", &S::status, Place::root},
      {"status_reason", "", &S::reason, Place::root},
      {"phi", "1", &S::phi},
      {"n", "1", &S::n},
      {"en", "1", &S::en},
      {"et", "1", &S::et},
      {"kn", "m gammadot^2/d", &S::kn},
      {"tc_gd", "1", &S::tc_gd},
      {"kn_chute", "mg/d", &S::kn_chute},
      {"chute_gammadot", "(g/d)^1/2", &S::chute_gammadot},
      {"dt_fraction", "1", &S::dt_fraction},
      {"seed", "1", &S::seed},
      {"np", "1", &S::np},
      {"strain_equil", "1", &S::strain_equil},
      {"strain_sampled", "1", &S::strain_sampled},
      {"transient_strain", "1", &S::transient_strain},
      {"blocks", "1", &S::blocks},
      {"T", "gammadot^2 d^2", &S::T},
      {"Bxx", "m/d", &S::Bxx},
      {"Byy", "m/d", &S::Byy},
      {"Bzz", "m/d", &S::Bzz},
      {"Bxy", "m/d", &S::Bxy},
      {"mu", "1", &S::mu},
      {"I", "1", &S::I},
      {"gammadot_measured", "gammadot", &S::gammadot_measured},
      {"drift", "gammadot d", &S::drift},
      {"Z", "1", &S::Z},
      {"collision_rate", "gammadot", &S::collision_rate},
      {"gc_collision", "1", &S::gc_collision},
      {"lifetime_over_tc", "1", &S::lifetime_over_tc},
      {"lifetime_fraction_over_2tc", "1", &S::lifetime_fraction_over_2tc},
      {"binary", "", &S::binary},
      {"particle_steps_per_s", "1/s", &S::particle_steps_per_s},
      {"wall_seconds", "s", &S::wall_seconds},
      {"workdir", "", &S::workdir},
      {"out", "", &S::out, Place::json_only},
  };
  return fields;
}

}  // namespace bagnold::schema
