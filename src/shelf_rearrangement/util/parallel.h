#pragma once
#include <atomic>
#include <thread>
#include <vector>

namespace shelf {

// Runs fn(thread_index, item) for item in [0, count) on `threads` threads, items handed out one
// by one; thread_index selects the caller's per-thread state (e.g. its CollisionWorld).
template <class Fn>
void parallelFor(int count, int threads, Fn&& fn) {
  std::atomic<int> next{0};
  auto work = [&](int t) {
    for (int i = next++; i < count; i = next++) fn(t, i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& th : pool) th.join();
}

}  // namespace shelf
