#include "bagnold/theory/pair_distribution.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bagnold/theory/error.hpp"

namespace bagnold::theory {

double gc_carnahan_starling(double phi) {
  require(std::isfinite(phi) && phi >= 0.0 && phi < 1.0, "phi", phi, "0 <= phi < 1");
  const double q = 1.0 - phi;
  return (1.0 - 0.5 * phi) / (q * q * q);
}

double gc_torquato(double phi) {
  require(std::isfinite(phi) && phi >= 0.0 && phi < kPhiRandomClose, "phi", phi,
          "0 <= phi < 0.64 (g_c diverges at random close packing)");
  if (phi <= kPhiFreezing) return gc_carnahan_starling(phi);
  return gc_carnahan_starling(kPhiFreezing) * (kPhiRandomClose - kPhiFreezing) /
         (kPhiRandomClose - phi);
}

ConstantModel::ConstantModel(double gc) : gc_(gc) {
  require(std::isfinite(gc) && gc > 0.0, "g_c", gc, "0 < g_c < infinity");
}

std::string ConstantModel::describe() const {
  std::ostringstream s;
  s << "constant " << gc_;
  return s.str();
}

TabulatedModel::TabulatedModel(std::vector<double> phi, std::vector<double> gc, std::string source)
    : phi_(std::move(phi)), gc_(std::move(gc)), source_(std::move(source)) {
  if (phi_.size() != gc_.size())
    throw InvalidInput(source_ + ": phi and g_c columns differ in length");
  if (phi_.size() < 2)
    throw InvalidInput(source_ + ": a g_c table needs at least 2 rows, has " +
                       std::to_string(phi_.size()));
  for (std::size_t i = 0; i < phi_.size(); ++i) {
    const std::string row = source_ + ": row " + std::to_string(i + 1) + ": ";
    if (!(std::isfinite(phi_[i]) && phi_[i] > 0.0 && phi_[i] < 1.0)) {
      std::ostringstream s;
      s << row << "phi = " << phi_[i] << " is outside the valid range 0 < phi < 1";
      throw InvalidInput(s.str());
    }
    if (!(std::isfinite(gc_[i]) && gc_[i] > 0.0)) {
      std::ostringstream s;
      s << row << "g_c = " << gc_[i] << " is outside the valid range 0 < g_c < infinity";
      throw InvalidInput(s.str());
    }
    if (i > 0 && !(phi_[i] > phi_[i - 1]))
      throw InvalidInput(source_ + ": phi must increase strictly down the table (row " +
                         std::to_string(i + 1) + ")");
  }
}

TabulatedModel TabulatedModel::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput("cannot open g_c table '" + path + "'");
  std::vector<double> phi, gc;
  std::string line;
  int lineno = 0;
  bool header_allowed = true;  // one non-numeric line before the data, e.g. "phi,gc"
  while (std::getline(in, line)) {
    ++lineno;
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    std::string a, b, extra;
    if (!(row >> a)) continue;  // blank or comment
    if (!(row >> b) || (row >> extra))
      throw InvalidInput(path + ":" + std::to_string(lineno) +
                         ": expected two columns 'phi g_c', got '" + line + "'");
    char* end_a = nullptr;
    char* end_b = nullptr;
    errno = 0;
    const double va = std::strtod(a.c_str(), &end_a);
    const double vb = std::strtod(b.c_str(), &end_b);
    const bool numeric = *end_a == '\0' && *end_b == '\0' && errno == 0;
    // A header is words ("phi gc"), never a row with a number in it: "0.5 1e999" is an error.
    const bool words = end_a == a.c_str() && end_b == b.c_str();
    if (!numeric && words && header_allowed && phi.empty()) {
      header_allowed = false;
      continue;
    }
    if (!numeric) {
      throw InvalidInput(path + ":" + std::to_string(lineno) + ": not a number in '" + line + "'");
    }
    // Checked here, where the file's line is known: a user fixes line 7, not row 5.
    const std::string where = path + ":" + std::to_string(lineno) + ": ";
    if (!(std::isfinite(va) && va > 0.0 && va < 1.0))
      throw InvalidInput(where + "phi = " + a + " is outside the valid range 0 < phi < 1");
    if (!(std::isfinite(vb) && vb > 0.0))
      throw InvalidInput(where + "g_c = " + b + " at phi = " + a +
                         " is outside the valid range 0 < g_c < infinity");
    phi.push_back(va);
    gc.push_back(vb);
  }
  return TabulatedModel(std::move(phi), std::move(gc), path);
}

double TabulatedModel::operator()(double phi) const {
  if (!(phi >= phi_.front() && phi <= phi_.back())) {
    std::ostringstream s;
    s << "phi = " << phi << " is outside the g_c table " << source_ << " (covers " << phi_.front()
      << " <= phi <= " << phi_.back() << "; no extrapolation)";
    throw InvalidInput(s.str());
  }
  auto it = std::upper_bound(phi_.begin(), phi_.end(), phi);
  if (it == phi_.end()) return gc_.back();
  const std::size_t i = static_cast<std::size_t>(it - phi_.begin());
  const double w = (phi - phi_[i - 1]) / (phi_[i] - phi_[i - 1]);
  return (1.0 - w) * gc_[i - 1] + w * gc_[i];
}

std::unique_ptr<ContactValueModel> make_contact_value_model(const std::string& spec) {
  if (spec.empty()) throw InvalidInput("g_c model is empty (valid: torquato, a number > 0, or a table file)");
  if (spec == "torquato") return std::make_unique<TorquatoModel>();
  char* end = nullptr;
  const double value = std::strtod(spec.c_str(), &end);
  if (end != spec.c_str() && *end == '\0') return std::make_unique<ConstantModel>(value);
  std::ifstream probe(spec);
  if (!probe)
    throw InvalidInput("g_c model '" + spec +
                       "' is neither 'torquato', a number, nor a readable table file");
  return std::make_unique<TabulatedModel>(TabulatedModel::from_file(spec));
}

}  // namespace bagnold::theory
