#pragma once
// An allocator for the engine's large per-sphere arrays that asks the kernel
// for transparent huge pages (2 MiB). A prediction touches ~28 records spread
// over the whole record array (neighbouring cells along x are a plane's
// n_y n_z lines apart), so with 4 KiB pages nearly every record read needs
// its own TLB entry: at N = 131072 the arrays span ~25 MB, three times what
// the second-level TLB maps, and in a virtual machine a TLB miss walks two
// page tables. Debian's default THP mode is "madvise", so the arrays have to
// ask (docs/performance.md). Small arrays (below 1 MiB) are
// allocated as usual: rounding them up to a huge page would waste more than
// it saves.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bagnold::ed {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t(2) << 20;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  static bool huge(std::size_t n) { return n * sizeof(T) >= kHugePage / 2; }
  static std::size_t rounded(std::size_t n) { return (n * sizeof(T) + kHugePage - 1) & ~(kHugePage - 1); }

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T) / 2) throw std::bad_array_new_length();
    if (!huge(n)) return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{alignof(T)}));
    void* p = std::aligned_alloc(kHugePage, rounded(n));
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // A hint: where the kernel has no THP the pages stay small, which is
    // only slower.
    ::madvise(p, rounded(n), MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (!huge(n))
      ::operator delete(p, std::align_val_t{alignof(T)});
    else
      std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

}  // namespace bagnold::ed
