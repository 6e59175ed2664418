#include "bagnold/ed/core/validation.hpp"

#include <cmath>

#include "bagnold/schema/format.hpp"

namespace bagnold::ed {

std::string ValidationReport::describe() const {
  std::string s;
  for (const auto& p : problems) s += p + "; ";
  if (s.empty()) s = "ok";
  return s;
}

void ValidationReport::close_overlaps() {
  if (overlaps)
    problem(std::to_string(overlaps) + " overlapping pairs, max overlap " + schema::format_number(max_overlap));
}

void ValidationReport::pair_meets_no_earlier(std::size_t i, std::size_t j, const Vec3& dr, const Vec3& dv, double now,
                                             double earliest) {
  const double b = dot(dr, dv);
  if (b >= 0.0) return;
  const double c = norm2(dr) - 1.0, disc = b * b - norm2(dv) * c;
  if (disc <= 0.0) return;
  const double t = now + std::max(0.0, c / (-b + std::sqrt(disc)));
  if (t < earliest - 1e-9 * (1.0 + std::abs(t)))
    problem("pair " + std::to_string(i) + "," + std::to_string(j) + " collides at t = " + schema::format_number(t) +
            " before either pending event (" + schema::format_number(earliest) + ")");
}

}  // namespace bagnold::ed
