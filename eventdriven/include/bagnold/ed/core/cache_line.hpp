#pragma once
// The first 64-byte (cache line) boundary at or after p: for arrays
// over-allocated by one line so that their blocks never straddle two lines
// (the engine's cell blocks, the event queue's groups of times).
#include <cstddef>
#include <cstdint>

namespace bagnold::ed {

inline constexpr std::size_t kCacheLine = 64;

template <class T>
T* cache_line_aligned(T* p) {
  const auto a = (reinterpret_cast<std::uintptr_t>(p) + (kCacheLine - 1)) & ~std::uintptr_t(kCacheLine - 1);
  return reinterpret_cast<T*>(a);
}

}  // namespace bagnold::ed
