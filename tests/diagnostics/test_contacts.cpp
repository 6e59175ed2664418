// Coordination number, P(Z) and force ratio on hand-built contact sets.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/diagnostics/contacts.hpp"
#include "bagnold/diagnostics/style_args.hpp"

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
  auto c = contact(0, 1, {1, 0, 0});
  c.tally_j = false;
  std::vector<bd::ContactTally> t(2);
  bd::tally_contacts({c}, t);
  EXPECT_EQ(t[0].count, 1);
  EXPECT_EQ(t[1].count, 0);
}

// The reverse-communication round trip an MPI adapter performs: a ghost's
// tally packed on one rank merges into its owner's on another.
TEST(ContactTally, PackUnpackMergesIntoOwners) {
  std::vector<bd::ContactTally> sender(3), receiver(3);
  sender[1].add(2.0);
  sender[1].add(5.0);
  sender[2].add(1.0);
  receiver[0].add(4.0);
  double buf[2 * bd::kTallyValues];
  EXPECT_EQ(bd::pack_tallies(sender, 1, 2, buf), 2 * bd::kTallyValues);
  const int owners[2] = {0, 2};
  bd::unpack_tallies(receiver, 2, owners, buf);
  EXPECT_EQ(receiver[0].count, 3);  // its own contact plus the two of sender[1]
  EXPECT_EQ(receiver[0].f_max, 5.0);
  EXPECT_EQ(receiver[0].f_second, 4.0);
  EXPECT_EQ(receiver[2].count, 1);
  EXPECT_EQ(receiver[1].count, 0);
}

TEST(ContactSums, BufferRoundTripAndOutputVectors) {
  bd::CoordinationSums c(3);
  c.add(1);
  c.add(3);
  c.add(5);  // last bin: Z >= 3
  const auto back = bd::coordination_from_buffer(bd::to_buffer(c));
  EXPECT_EQ(back.particles, 3.0);
  EXPECT_EQ(back.contacts, c.contacts);
  EXPECT_EQ(back.histogram, c.histogram);
  const auto v = bd::coordination_vector(back);
  ASSERT_EQ(v.size(), 2u + 4u);
  EXPECT_DOUBLE_EQ(v[0], c.contacts / 3.0);
  EXPECT_EQ(v[1], 3.0);
  EXPECT_DOUBLE_EQ(v[3], 1.0 / 3.0);  // P(1)
  EXPECT_DOUBLE_EQ(v[5], 2.0 / 3.0);  // P(>=3)
  // An empty selection reads 0, not NaN.
  EXPECT_EQ(bd::coordination_vector(bd::CoordinationSums(3))[0], 0.0);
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
}
