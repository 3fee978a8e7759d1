#pragma once
// Large buffers (the samples of a long piece: 106 MB for ten minutes at 44.1 kHz; its
// spectrogram) cost more in page faults than in computing when touched 4 KB at a time: measured
// on this machine's kernel, faulting in the samples took half of load_audio's time. Asking for
// transparent huge pages before the first touch makes that 512 times fewer faults. Linux only;
// elsewhere, and when the kernel declines, nothing changes.
#include <cstddef>
#include <vector>

namespace kp {

void advise_huge_pages(void* data, std::size_t bytes);

// v.resize(n) with huge pages requested before the new elements are first written.
template <typename T>
void resize_with_huge_pages(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) {
    v.reserve(n);
    advise_huge_pages(v.data(), v.capacity() * sizeof(T));
  }
  v.resize(n);
}

}  // namespace kp
