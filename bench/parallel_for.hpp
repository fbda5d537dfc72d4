// Runs body(i) for every i in [0, n) on up to `jobs` threads (the calling thread one of them), each
// thread taking the next index when it finishes one: the work queue of the bench's runner, the band
// studies and the consistent reading, whose items (cases, points) differ in cost by orders of
// magnitude, so a static split would leave threads idle.
//
//   parallel_for(points.size(), threads, [&](std::size_t i) { results[i] = run(points[i]); });
//
// `body` must not throw (each caller records its item's error in the item's result); items are
// started in index order.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace railvv::harness {

template <class Body>
void parallel_for(std::size_t n, int jobs, Body&& body) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) body(i);
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(n)));
  std::vector<std::thread> pool;
  for (int j = 1; j < threads; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace railvv::harness
