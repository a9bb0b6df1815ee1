#pragma once
// Room for big arrays on 2 MiB pages where the kernel offers them (Linux transparent huge pages
// in "madvise" mode, the common default): a first touch of a fresh 4 KiB page is a fault, about
// 6 us each on a virtual machine, and a cloud of 2.5 M points touches 10^5 of them across the
// geometry load (docs/performance.md, "The geometry load, session 9"). Only speed changes: the
// memory's contents and the results are the same on either page size.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace skydome {

/// Advises the kernel to back the whole 2 MiB pages within [data, data + bytes) with huge pages;
/// a no-op below 2 MiB, where the call is refused, or off Linux.
inline void AdviseHugePages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (data == nullptr || last <= first) return;
  madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // a refusal only costs speed
#else
  (void)data;
  (void)bytes;
#endif
}

/// v.reserve(n) on huge pages (AdviseHugePages) before anything is written: call it on an empty
/// vector, then resize or push_back as usual.
template <class T, class A>
void ReserveOnHugePages(std::vector<T, A>& v, std::size_t n) {
  v.reserve(n);
  AdviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace skydome
