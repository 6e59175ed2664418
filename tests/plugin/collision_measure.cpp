#include "collision_measure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace bagnold::test {

namespace {
constexpr double kPi = 3.14159265358979323846;
using V = std::array<double, 3>;
V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V scale(double s, V a) { return {s * a[0], s * a[1], s * a[2]}; }
}  // namespace

MeasuredCollision measure_collision(const std::string& dump, double angle_deg, double speed) {
  std::istringstream in(dump);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) break;
  double a[2][10];
  for (auto& row : a)
    for (double& v : row) in >> v;
  // rows sorted by id: row 0 = atom 1 (the target, at rest initially), row 1 = atom 2 (projectile)
  const V x1{a[1][1], a[1][2], a[1][3]}, v1{a[1][4], a[1][5], a[1][6]}, w1{a[1][7], a[1][8], a[1][9]};
  const V x2{a[0][1], a[0][2], a[0][3]}, v2{a[0][4], a[0][5], a[0][6]}, w2{a[0][7], a[0][8], a[0][9]};
  const V r0 = sub(x1, x2), g = sub(v1, v2);
  const double A = dot(g, g), B = 2 * dot(r0, g), C = dot(r0, r0) - 1.0;
  const double disc = std::sqrt(B * B - 4 * A * C);
  const double t = std::max((-B + disc) / (2 * A), (-B - disc) / (2 * A));
  const V r{r0[0] + t * g[0], r0[1] + t * g[1], r0[2] + t * g[2]};
  const V n = scale(1 / std::sqrt(dot(r, r)), r);
  const V gc = sub(g, cross(scale(0.5, V{w1[0] + w2[0], w1[1] + w2[1], w1[2] + w2[2]}), n));
  const double ang = angle_deg * kPi / 180;
  const V n_in{std::cos(ang), std::sin(ang), 0}, g_in{-speed, 0, 0};
  MeasuredCollision m{};
  m.en = -dot(gc, n) / dot(g_in, n_in);
  const V gt_in = sub(g_in, scale(dot(g_in, n_in), n_in));
  const V gt_out = sub(gc, scale(dot(gc, n), n));
  m.et = dot(gt_in, gt_in) > 0 ? -dot(gt_out, gt_in) / dot(gt_in, gt_in) : std::nan("");
  m.max_spin = 0;
  for (double w : {w1[0], w1[1], w1[2], w2[0], w2[1], w2[2]}) m.max_spin = std::max(m.max_spin, std::fabs(w));
  return m;
}

}  // namespace bagnold::test
