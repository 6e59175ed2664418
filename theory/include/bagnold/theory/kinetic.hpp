#pragma once
// Kinetic-theory Bagnold coefficients for rough, nearly elastic spheres
// (Kumaran, J. Fluid Mech. 561, 2006; Table I as corrected in shared/SPEC.md).
//
// Reduced units: particle diameter d = 1, mass m = 1. Temperature T is per
// component, T = <|c|^2>/3. Bagnold coefficients are in m/d and normal ones are
// compression-positive: B_ii = -sigma_ii / gammadot^2, B_xy = sigma_xy / gammadot^2.
//
// chi is the contact value of the pair distribution g_c. e_n in (0,1),
// e_t in [-1,1]; eps^2 = 1 - e_n, a_t = (1 - e_t)/(1 - e_n). The theory is
// singular as e_n -> 1 at fixed a_t (T and the normal B ~ 1/eps^2, B_xy ~ 1/eps):
// e_n = 1 is rejected, not returned as inf.

namespace bagnold::theory {

inline constexpr double kPi = 3.14159265358979323846;

// The phi-functions of Table I (dimensionless).
double pressure_phi(double phi, double chi, double en);       // p / (T/d^3)
double viscosity_phi(double phi, double chi);                  // mu / (T^1/2/d^2)
double dissipation_phi(double phi, double chi, double en, double et);  // D / (eps^2 T^3/2/d^4)
double conductivity_phi(double phi, double chi);               // K / (T^1/2/d^2)
double b_xx_phi(double phi, double chi);                       // = b_yy, 1/d
double b_zz_phi(double phi, double chi);                       // 1/d

struct BagnoldCoefficients {
  double T;    // T / (gammadot^2 d^2), from the local energy balance
  double Bxx;  // = Byy in this theory
  double Byy;
  double Bzz;
  double Bxy;
};

// Simple shear: 2 mu S_ij S_ji = D with S_ij S_ji = gammadot^2/2 gives
// T = mu_phi gammadot^2 d^2 / (D_phi eps^2).
// Valid: 0 < phi < 0.64, chi > 0 finite, 0 < e_n < 1, -1 <= e_t <= 1.
BagnoldCoefficients bagnold_coefficients(double phi, double chi, double en, double et);

// The chi -> infinity limit at fixed (e_n, e_t): T/gammadot^2 and B_xy/B_yy
// become independent of phi (0.602 and 0.446 for e_n = e_t = 0.9).
struct DenseLimit {
  double T;
  double Bxy_over_Byy;
};
DenseLimit dense_limit(double en, double et);

// Logarithmic sensitivities d ln B_ij / d ln x of the Bagnold coefficients
// (and of T) to x = g_c, 1 - e_n and 1 - e_t: how far an error in the measured
// g_c, or in the restitution a DE run achieves, moves the prediction. Central
// differences in ln x with a relative step of 1e-4 (truncation error ~1e-8).
// For e_t = 1 the e_t derivative is taken one-sided (1 - e_t cannot shrink below 0).
struct Sensitivity {
  BagnoldCoefficients to_gc;
  BagnoldCoefficients to_one_minus_en;
  BagnoldCoefficients to_one_minus_et;
};
Sensitivity sensitivities(double phi, double chi, double en, double et);

// Checks shared by every entry point; throw InvalidInput naming the range.
void check_volume_fraction(double phi);
void check_restitution(double en, double et);
void check_contact_value(double chi);

}  // namespace bagnold::theory
