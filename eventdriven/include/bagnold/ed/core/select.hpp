#pragma once
// Branch-free selection: c ? a : b by masks. For choices the branch
// predictor cannot learn (which of two event times is earlier), where a
// mispredicted branch costs more than the few integer operations; the
// compiler keeps a plain ?: on doubles as a branch.
#include <cstdint>
#include <cstring>

namespace bagnold::ed {

inline std::uint64_t select_bits(bool c, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t m = std::uint64_t{0} - static_cast<std::uint64_t>(c);
  return (a & m) | (b & ~m);
}

inline double select(bool c, double a, double b) {
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof a);
  std::memcpy(&ub, &b, sizeof b);
  const std::uint64_t r = select_bits(c, ua, ub);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

template <class I>
I select(bool c, I a, I b) {
  static_assert(sizeof(I) <= sizeof(std::uint64_t));
  return static_cast<I>(select_bits(c, static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b)));
}

}  // namespace bagnold::ed
