#pragma once
// Restitution of a two-sphere collision run by tests/plugin/decks/collision.lmp,
// read from its final dump (shared by test_collision.cpp and
// test_chute_extremes.cpp).
#include <string>

namespace bagnold::test {

struct MeasuredCollision {
  double en, et;   // et NaN for a head-on impact (no tangential velocity)
  double max_spin; // largest |omega| component of either sphere after the collision
};

// From the final dump: extrapolate the free flight back to the instant of
// separation, take the contact normal there, and compare the contact-point
// velocity with the initial one (body 1 came in at `speed` along -x at
// `angle_deg` between the line of centres and x, body 2 was at rest).
MeasuredCollision measure_collision(const std::string& dump, double angle_deg, double speed);

}  // namespace bagnold::test
