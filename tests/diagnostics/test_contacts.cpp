// Coordination number, P(Z), force ratio and collision rate on hand-built
// contact sets; the collision-rate estimator's bias on the exact binary
// collision of the linear spring-dashpot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/style_args.hpp"
#include "bagnold/theory/contact.hpp"

namespace bd = bagnold::diagnostics;

namespace {
bd::Particle at(double y, bool selected = true) {
  bd::Particle p;
  p.x = {0.0, y, 0.0};
  p.selected = selected;
  return p;
}
bd::Contact contact(int i, int j, bd::Vec3 f) {
  bd::Contact c;
  c.i = i;
  c.j = j;
  c.overlap = 1e-3;
  c.force = f;
  c.branch = {0.0, 1.0, 0.0};
  return c;
}
bd::Contact growing(int i, int j, double overlap, double overlap_rate) {
  bd::Contact c = contact(i, j, {1, 0, 0});
  c.overlap = overlap;
  c.overlap_rate = overlap_rate;
  return c;
}
}  // namespace

TEST(ContactTally, KeepsTwoLargestInAnyOrder) {
  bd::ContactTally t;
  for (double f : {2.0, 5.0, 3.0, 1.0}) t.add(f);
  EXPECT_EQ(t.count, 4);
  EXPECT_DOUBLE_EQ(t.f_max, 5.0);
  EXPECT_DOUBLE_EQ(t.f_second, 3.0);
  EXPECT_DOUBLE_EQ(t.ratio(), 0.6);
}

TEST(ContactTally, MergeEqualsAddingAll) {
  // Merging the tallies of two processes' halves of a particle's contacts
  // must give the same as tallying them all in one place.
  const double forces[] = {0.5, 4.0, 2.5, 3.9, 0.1, 4.5};
  for (int split = 0; split <= 6; ++split) {
    bd::ContactTally all, a, b;
    for (int k = 0; k < 6; ++k) {
      all.add(forces[k]);
      (k < split ? a : b).add(forces[k]);
    }
    a.merge(b);
    EXPECT_EQ(a.count, all.count);
    EXPECT_DOUBLE_EQ(a.f_max, all.f_max);
    EXPECT_DOUBLE_EQ(a.f_second, all.f_second) << "split " << split;
  }
}

TEST(ContactTally, OneContactGivesZeroRatio) {
  bd::ContactTally t;
  t.add(7.0);
  EXPECT_DOUBLE_EQ(t.ratio(), 0.0);
}

// A chain 0-1-2-3 plus a base particle 4 (not selected) touching 0:
// Z = {2, 2, 2, 1}, base excluded from the mean, its contact counted for 0.
TEST(Coordination, ChainWithBaseParticle) {
  std::vector<bd::Particle> ps{at(1), at(2), at(3), at(4), at(0, false)};
  std::vector<bd::Contact> cs{contact(0, 1, {0, 3, 0}), contact(1, 2, {0, 1, 0}), contact(2, 3, {4, 0, 0}),
                              contact(4, 0, {0, 0, 2})};
  std::vector<bd::ContactTally> t(ps.size());
  bd::tally_contacts(cs, t);
  const auto z = bd::coordination(ps, t, {});
  EXPECT_DOUBLE_EQ(z.particles, 4.0);
  EXPECT_DOUBLE_EQ(z.mean(), 7.0 / 4.0);
  const auto p = z.distribution();
  EXPECT_DOUBLE_EQ(p[1], 0.25);
  EXPECT_DOUBLE_EQ(p[2], 0.75);

  const auto fr = bd::force_ratio(ps, t, {});
  // ratios: particle 0: forces {3, 2} -> 2/3; 1: {3, 1} -> 1/3; 2: {1, 4} -> 1/4; 3: one contact -> 0.
  EXPECT_DOUBLE_EQ(fr.mean(), (2.0 / 3 + 1.0 / 3 + 0.25 + 0.0) / 4.0);
  EXPECT_DOUBLE_EQ(fr.mean_multi(), (2.0 / 3 + 1.0 / 3 + 0.25) / 3.0);
}

TEST(Coordination, RangeSelectsByHeight) {
  std::vector<bd::Particle> ps{at(1), at(2), at(3), at(4)};
  std::vector<bd::Contact> cs{contact(0, 1, {1, 0, 0}), contact(1, 2, {1, 0, 0}), contact(2, 3, {1, 0, 0})};
  std::vector<bd::ContactTally> t(ps.size());
  bd::tally_contacts(cs, t);
  bd::YRange r{1.5, 3.5};  // particles 1 and 2, each with Z = 2
  EXPECT_DOUBLE_EQ(bd::coordination(ps, t, r).mean(), 2.0);
  EXPECT_DOUBLE_EQ(bd::force_ratio(ps, t, r).mean(), 1.0);
}

TEST(Coordination, EmptySelectionIsNaNNotZeroDivision) {
  std::vector<bd::Particle> ps{at(1, false)};
  std::vector<bd::ContactTally> t(1);
  EXPECT_TRUE(std::isnan(bd::coordination(ps, t, {}).mean()));
  EXPECT_TRUE(std::isnan(bd::force_ratio(ps, t, {}).mean()));
}

TEST(Coordination, HistogramTopBinCollectsLargeZ) {
  bd::CoordinationSums s(3);
  s.add(5);
  s.add(1);
  EXPECT_DOUBLE_EQ(s.histogram[3], 1.0);
  EXPECT_DOUBLE_EQ(s.mean(), 3.0);
}

TEST(Contacts, GhostFlagsSkipTallies) {
  std::vector<bd::Particle> ps{at(1), at(2)};
  auto c = growing(0, 1, 0.5, 4.0);
  c.tally_j = false;
  std::vector<bd::ContactTally> t(2);
  bd::tally_contacts({c}, t, 1.0);
  EXPECT_EQ(t[0].count, 1);
  EXPECT_EQ(t[0].young, 1);
  EXPECT_EQ(t[1].count, 0);
  EXPECT_EQ(t[1].young, 0);
}

// Ages overlap/overlap_rate against the window W = 0.25 (exact binary
// fractions, so the boundary case is exactly at W). Particles 0-4 selected,
// 5 a base particle: young contacts 0-1 (age 1/8), 0-4 (3/16) and 5-2 (1/16);
// 1-2 separating, 2-3 older than W, 3-4 not growing, 3-0 exactly W (not
// younger). Young per particle: 0: 2, 1: 1, 2: 1, 3: 0, 4: 1 (5 not counted).
TEST(CollisionRate, CountsContactsYoungerThanTheWindow) {
  const double window = 0.25;
  std::vector<bd::Particle> ps{at(1), at(2), at(3), at(4), at(5), at(0, false)};
  const std::vector<bd::Contact> cs{growing(0, 1, 0.25, 2.0),  growing(1, 2, 0.25, -2.0), growing(2, 3, 0.75, 2.0),
                                    growing(3, 4, 0.25, 0.0),  growing(0, 4, 0.375, 2.0), growing(5, 2, 0.125, 2.0),
                                    growing(3, 0, 0.5, 2.0)};
  std::vector<bd::ContactTally> t(ps.size());
  bd::tally_contacts(cs, t, window);
  const int expected[] = {2, 1, 1, 0, 1, 1};
  for (std::size_t k = 0; k < ps.size(); ++k) EXPECT_EQ(t[k].young, expected[k]) << "particle " << k;
  const auto sums = bd::coordination(ps, t, {});
  EXPECT_EQ(sums.particles, 5.0);
  EXPECT_EQ(sums.young, 5.0);
  EXPECT_DOUBLE_EQ(sums.collision_rate(window), 5.0 / (5.0 * window));
  const auto v = bd::coordination_vector(sums, window);
  ASSERT_EQ(v.size(), static_cast<std::size_t>(bd::coordination_vector_size(12)));
  EXPECT_DOUBLE_EQ(v[v.size() - 2], 1.0);           // young contacts per particle
  EXPECT_DOUBLE_EQ(v[v.size() - 1], 1.0 / window);  // collision rate
  // The height range selects particles as for Z: 1 and 2 (y in [1.5, 3.5)), one young contact each.
  EXPECT_DOUBLE_EQ(bd::coordination(ps, t, {1.5, 3.5}).collision_rate(window), 1.0 / window);
}

TEST(CollisionRate, WithoutAWindowNothingIsMeasured) {
  std::vector<bd::Particle> ps{at(1), at(2)};
  const std::vector<bd::Contact> cs{growing(0, 1, 1e-3, 10.0)};
  for (double window : {0.0, -1.0, std::nan("")}) {
    std::vector<bd::ContactTally> t(ps.size());
    bd::tally_contacts(cs, t, window);
    EXPECT_EQ(t[0].young, 0) << window;
    const auto sums = bd::coordination(ps, t, {});
    EXPECT_TRUE(std::isnan(sums.collision_rate(window)));
    const auto v = bd::coordination_vector(sums, window);
    EXPECT_EQ(v[0], 1.0);  // Z is measured all the same
    EXPECT_TRUE(std::isnan(v[v.size() - 2]));
    EXPECT_TRUE(std::isnan(v[v.size() - 1]));
  }
  // An empty selection with a window reads 0, as Z does.
  const auto empty = bd::coordination_vector(bd::CoordinationSums(3), 0.1);
  EXPECT_EQ(empty[empty.size() - 2], 0.0);
  EXPECT_EQ(empty[empty.size() - 1], 0.0);
}

// Head-on binary collision of the linear spring-dashpot (k_n = 2e5 mg/d,
// e_n = 0.9, m = 1; bagnold::theory closed forms): the exact overlap
// delta(t) = (v/w) exp(-gamma_n t/2) sin(w t), w = pi/t_c, sampled at M
// midpoints over the contact. The estimator calls the contact young on
// [0, t_y), one interval because delta/delta' grows monotonically, so the
// young fraction of the contact time must equal theory::young_contact_time /
// t_c to the sampling resolution 1/M. Against the W/t_c the estimator assumes,
// that is the bias t_y/W - 1: -3.11 % elastic, -4.06 % at e_n = 0.9
// (W = t_c/10), independent of the impact speed v.
TEST(CollisionRate, YoungFractionOfABinaryContactGivesTheBias) {
  const double kn = 2e5;
  const int samples = 200000;
  for (double en : {1.0, 0.9}) {
    const double gamma_n = bagnold::theory::normal_damping(kn, en);
    const double t_c = bagnold::theory::contact_duration(kn, gamma_n);
    const double window = bd::kYoungWindowPerContactTime * t_c;
    const double w = std::acos(-1.0) / t_c;
    for (double speed : {0.1, 3.0}) {
      int young = 0;
      for (int k = 0; k < samples; ++k) {
        const double t = (k + 0.5) * t_c / samples;
        const double decay = std::exp(-0.5 * gamma_n * t);
        bd::Contact c;
        c.overlap = speed / w * decay * std::sin(w * t);
        c.overlap_rate = speed / w * decay * (w * std::cos(w * t) - 0.5 * gamma_n * std::sin(w * t));
        if (bd::is_young(c, window)) ++young;
      }
      const double fraction = static_cast<double>(young) / samples;
      const double t_y = bagnold::theory::young_contact_time(kn, gamma_n, window);
      EXPECT_NEAR(fraction, t_y / t_c, 1.0 / samples) << "e_n " << en << " speed " << speed;
      const double bias = fraction / (window / t_c) - 1.0;
      EXPECT_NEAR(bias, t_y / window - 1.0, 10.0 / samples) << "e_n " << en;
      if (speed == 3.0) std::printf("e_n = %.2f: young fraction %.6f of t_c, W/t_c = 0.1, bias %+.2f %%\n", en, fraction,
                                    100.0 * bias);
    }
  }
  EXPECT_NEAR(bagnold::theory::young_contact_time(kn, 0.0, 0.1) * std::sqrt(2.0 * kn), std::atan(0.1 * std::sqrt(2.0 * kn)),
              1e-15);
}

// The reverse-communication round trip an MPI adapter performs: a ghost's
// tally packed on one rank merges into its owner's on another.
TEST(ContactTally, PackUnpackMergesIntoOwners) {
  std::vector<bd::ContactTally> sender(3), receiver(3);
  sender[1].add(2.0);
  sender[1].add(5.0);
  sender[1].young = 1;
  sender[2].add(1.0);
  receiver[0].add(4.0);
  double buf[2 * bd::kTallyValues];
  EXPECT_EQ(bd::pack_tallies(sender, 1, 2, buf), 2 * bd::kTallyValues);
  const int owners[2] = {0, 2};
  bd::unpack_tallies(receiver, 2, owners, buf);
  EXPECT_EQ(receiver[0].count, 3);  // its own contact plus the two of sender[1]
  EXPECT_EQ(receiver[0].young, 1);
  EXPECT_EQ(receiver[0].f_max, 5.0);
  EXPECT_EQ(receiver[0].f_second, 4.0);
  EXPECT_EQ(receiver[2].count, 1);
  EXPECT_EQ(receiver[1].count, 0);
}

TEST(ContactSums, BufferRoundTripAndOutputVectors) {
  bd::CoordinationSums c(3);
  c.add(1);
  c.add(3, 1);
  c.add(5);  // last bin: Z >= 3
  const auto back = bd::coordination_from_buffer(bd::to_buffer(c));
  EXPECT_EQ(back.particles, 3.0);
  EXPECT_EQ(back.contacts, c.contacts);
  EXPECT_EQ(back.young, 1.0);
  EXPECT_EQ(back.histogram, c.histogram);
  const auto v = bd::coordination_vector(back, 0.5);
  ASSERT_EQ(v.size(), 2u + 4u + 2u);
  EXPECT_EQ(static_cast<int>(v.size()), bd::coordination_vector_size(3));
  EXPECT_DOUBLE_EQ(v[0], c.contacts / 3.0);
  EXPECT_EQ(v[1], 3.0);
  EXPECT_DOUBLE_EQ(v[3], 1.0 / 3.0);  // P(1)
  EXPECT_DOUBLE_EQ(v[5], 2.0 / 3.0);  // P(>=3)
  EXPECT_DOUBLE_EQ(v[6], 1.0 / 3.0);  // young contacts per particle
  EXPECT_DOUBLE_EQ(v[7], 2.0 / 3.0);  // collision rate: young per particle / window
  // An empty selection reads 0, not NaN.
  EXPECT_EQ(bd::coordination_vector(bd::CoordinationSums(3), 0.5)[0], 0.0);
  const auto fr = bd::force_ratio_vector(bd::ForceRatioSums{});
  for (double x : fr) EXPECT_EQ(x, 0.0);
}

TEST(StyleArgs, ContactComputeKeywordsAndMessages) {
  const std::string who = "compute bagnold/coord";
  const auto a = bd::parse_contact_compute_args(who, {"ylo", "2", "yhi", "8.5", "zmax", "6"}, true);
  EXPECT_EQ(a.range.lo, 2.0);
  EXPECT_EQ(a.range.hi, 8.5);
  EXPECT_EQ(a.zmax, 6);
  EXPECT_EQ(bd::parse_contact_compute_args(who, {}, true).zmax, 12);
  auto message = [&](const std::vector<std::string>& args, bool with_zmax) {
    try {
      bd::parse_contact_compute_args(who, args, with_zmax);
    } catch (const bd::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"zmax", "0"}, true), "compute bagnold/coord: zmax = 0 must be in [1, 100]");
  EXPECT_EQ(message({"zmax", "2.5"}, true), "compute bagnold/coord: zmax = 2.5 is not an integer");
  EXPECT_EQ(message({"ylo", "abc"}, true), "compute bagnold/coord: ylo = abc is not a number");
  EXPECT_EQ(message({"ylo", "5", "yhi", "1"}, true), "compute bagnold/coord: ylo = 5 must be below yhi = 1");
  EXPECT_EQ(message({"yhi"}, true), "compute bagnold/coord: keyword yhi needs a value (a y coordinate)");
  EXPECT_EQ(message({"zmax", "3"}, false), "compute bagnold/coord: unknown keyword zmax (valid: ylo yhi)");
  EXPECT_EQ(message({"bogus", "3"}, true), "compute bagnold/coord: unknown keyword bogus (valid: ylo yhi zmax window)");
}

TEST(StyleArgs, CoordWindowKeywordAndDefault) {
  const std::string who = "compute bagnold/coord";
  const auto given = bd::parse_contact_compute_args(who, {"window", "2.5e-4", "zmax", "6"}, true);
  EXPECT_TRUE(given.window_given);
  EXPECT_EQ(given.window, 2.5e-4);
  EXPECT_FALSE(bd::parse_contact_compute_args(who, {}, true).window_given);
  auto message = [&](const std::vector<std::string>& args, bool coord) {
    try {
      bd::parse_contact_compute_args(who, args, coord);
    } catch (const bd::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"window", "0"}, true), "compute bagnold/coord: window = 0 must be a time > 0 (the young-contact window)");
  EXPECT_EQ(message({"window", "-1e-3"}, true),
            "compute bagnold/coord: window = -1e-3 must be a time > 0 (the young-contact window)");
  EXPECT_EQ(message({"window", "inf"}, true),
            "compute bagnold/coord: window = inf must be a time > 0 (the young-contact window)");
  EXPECT_EQ(message({"window", "abc"}, true), "compute bagnold/coord: window = abc is not a number");
  EXPECT_EQ(message({"window"}, true), "compute bagnold/coord: keyword window needs a value (a time > 0)");
  EXPECT_EQ(message({"window", "1"}, false), "compute bagnold/coord: unknown keyword window (valid: ylo yhi)");

  // The window keyword wins; else t_c/10 from bagnold_tc; else not measured.
  EXPECT_EQ(bd::young_window(who, given, true, 5e-3), 2.5e-4);
  const auto plain = bd::parse_contact_compute_args(who, {}, true);
  EXPECT_DOUBLE_EQ(bd::young_window(who, plain, true, 5e-3), 5e-4);
  EXPECT_TRUE(std::isnan(bd::young_window(who, plain, false, 0.0)));
  try {
    bd::young_window(who, plain, true, 0.0);
    ADD_FAILURE() << "bagnold_tc = 0 accepted";
  } catch (const bd::ArgumentError& e) {
    EXPECT_EQ(std::string(e.what()),
              "compute bagnold/coord: variable bagnold_tc = 0 is not a contact duration (> 0); give the "
              "young-contact window with the window keyword");
  }
}
