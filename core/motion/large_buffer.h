#pragma once
// Large numeric buffers (a 10-minute take is ~35 MB of coordinates): reserved first and marked
// for transparent huge pages before they are touched, so that filling them costs one page fault
// per 2 MB rather than one per 4 KB (page faults were a quarter of the processing time).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <sys/mman.h>

namespace kp {

template <typename T>
void resize_large(std::vector<T>& v, std::size_t n) {
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (v.capacity() < n && n * sizeof(T) >= 4 * kHuge) {
    v.reserve(n);
#ifdef MADV_HUGEPAGE
    const auto begin = (reinterpret_cast<std::uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(v.data()) + n * sizeof(T)) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
  }
  v.resize(n);
}

}  // namespace kp
