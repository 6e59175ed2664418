#pragma once
// Contact value g_c(phi) of the pair distribution function for hard spheres.
// Equilibrium: Carnahan–Starling below freezing, Torquato (J. Chem. Phys. 1995)
// above it, diverging at random close packing. Also: a constant, and a table
// (e.g. g_c measured by the event-driven engine) read from a file.
#include <memory>
#include <string>
#include <vector>

namespace bagnold::theory {

inline constexpr double kPhiFreezing = 0.49;      // phi_f
inline constexpr double kPhiRandomClose = 0.64;   // phi_c

// (1 - phi/2)/(1 - phi)^3; valid 0 <= phi < 1.
double gc_carnahan_starling(double phi);
// Carnahan–Starling up to phi_f, then g(phi_f)(phi_c - phi_f)/(phi_c - phi).
// Continuous at phi_f (SPEC: the source's (1 - phi_f)^2 is a typo). Valid 0 <= phi < phi_c.
double gc_torquato(double phi);

// A g_c model chosen at run time.
class ContactValueModel {
 public:
  virtual ~ContactValueModel() = default;
  virtual double operator()(double phi) const = 0;
  virtual std::string describe() const = 0;
};

class TorquatoModel final : public ContactValueModel {
 public:
  double operator()(double phi) const override { return gc_torquato(phi); }
  std::string describe() const override { return "torquato"; }
};

class ConstantModel final : public ContactValueModel {
 public:
  explicit ConstantModel(double gc);  // gc > 0 finite
  double operator()(double) const override { return gc_; }
  std::string describe() const override;

 private:
  double gc_;
};

// Piecewise-linear interpolation in phi of tabulated (phi, g_c) points; phi
// outside the table's range is an error, not an extrapolation.
class TabulatedModel final : public ContactValueModel {
 public:
  TabulatedModel(std::vector<double> phi, std::vector<double> gc, std::string source = "table");
  // Text file: two whitespace- or comma-separated columns phi g_c, '#' comments,
  // an optional header line "phi,gc". Throws InvalidInput naming file and line.
  static TabulatedModel from_file(const std::string& path);
  double operator()(double phi) const override;
  std::string describe() const override { return source_; }
  double phi_min() const { return phi_.front(); }
  double phi_max() const { return phi_.back(); }

 private:
  std::vector<double> phi_, gc_;
  std::string source_;
};

// "torquato", a number ("25.3"), or a path to a table file.
std::unique_ptr<ContactValueModel> make_contact_value_model(const std::string& spec);

}  // namespace bagnold::theory
