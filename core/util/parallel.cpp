#include "core/util/parallel.h"

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <vector>

namespace styleirl {

namespace {
thread_local int thread_cap = 0;
}  // namespace

ThreadCap::ThreadCap(int limit) : previous_(thread_cap) { thread_cap = limit > 0 ? limit : 0; }
ThreadCap::~ThreadCap() { thread_cap = previous_; }

int worker_count() {
  static const int count = [] {
    if (const char* env = std::getenv("STYLEIRL_THREADS")) {
      const int n = std::atoi(env);
      if (n > 0) return n;
    }
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  }();
  return thread_cap > 0 ? std::min(count, thread_cap) : count;
}

void parallel_for(int64_t begin, int64_t end, const std::function<void(int64_t, int64_t)>& body,
                  int64_t serial_below, int threads) {
  const int64_t n = end - begin;
  if (n <= 0) return;
  const int64_t workers =
      std::min<int64_t>(threads > 0 ? threads : worker_count(), std::max<int64_t>(1, n / 1024));
  if (n < serial_below || workers <= 1) {
    body(begin, end);
    return;
  }
  constexpr int64_t kChunksPerWorker = 16;
  const int64_t share = (n + workers * kChunksPerWorker - 1) / (workers * kChunksPerWorker);
  const int64_t chunk = std::max<int64_t>(1024, (share + 63) / 64 * 64);
  std::atomic<int64_t> next_chunk{begin};
  auto work = [&] {
    while (true) {
      const int64_t b = next_chunk.fetch_add(chunk, std::memory_order_relaxed);
      if (b >= end) return;
      body(b, std::min(end, b + chunk));
    }
  };
  std::vector<std::thread> others;
  others.reserve(static_cast<size_t>(workers - 1));
  for (int64_t w = 1; w < workers; ++w) others.emplace_back(work);
  work();
  for (auto& t : others) t.join();
}

void SpinBarrier::wait() {
  const uint32_t generation = generation_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == members_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    return;
  }
  for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
    if (spins > 2000) {
      std::this_thread::yield();
    } else {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();  // lets a hyperthread sibling run
#endif
    }
  }
}

void run_team(int members, const std::function<void(int, SpinBarrier&)>& body) {
  SpinBarrier barrier(members);
  std::vector<std::thread> threads;
  threads.reserve(static_cast<size_t>(std::max(0, members - 1)));
  for (int m = 1; m < members; ++m)
    threads.emplace_back([&body, &barrier, m] { body(m, barrier); });
  body(0, barrier);
  for (auto& t : threads) t.join();
}

}  // namespace styleirl
