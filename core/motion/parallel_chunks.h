#pragma once
// Splitting independent work (the points of a clip, the frames of forward kinematics) across
// the machine's cores: chunk(begin, end, worker) is called once per worker on a contiguous range.
// Small jobs run on the calling thread only, where starting threads would cost more than it saves.
#include <algorithm>
#include <thread>
#include <vector>

namespace kp {

template <typename Chunk>
void for_each_chunk(int count, long work_per_item, const Chunk& chunk) {
  const long total = long(count) * work_per_item;
  const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = total < 2'000'000 ? 1 : std::min({hardware, 8, count});
  if (workers <= 1) {
    chunk(0, count, 0);
    return;
  }
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w)
    threads.emplace_back([&, w] { chunk(count * w / workers, count * (w + 1) / workers, w); });
  chunk(0, count / workers, 0);
  for (std::thread& t : threads) t.join();
}

}  // namespace kp
