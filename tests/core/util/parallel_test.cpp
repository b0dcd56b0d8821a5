#include "core/util/parallel.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <utility>
#include <vector>

namespace styleirl {
namespace {

// The chunks one parallel_for call made, in any order.
std::vector<std::pair<int64_t, int64_t>> chunks_of(int64_t begin, int64_t end, int threads) {
  std::mutex mutex;
  std::vector<std::pair<int64_t, int64_t>> chunks;
  parallel_for(
      begin, end,
      [&](int64_t b, int64_t e) {
        const std::lock_guard<std::mutex> lock(mutex);
        chunks.emplace_back(b, e);
      },
      /*serial_below=*/1 << 15, threads);
  std::sort(chunks.begin(), chunks.end());
  return chunks;
}

TEST_CASE("parallel_for covers each index once, in chunks aligned to 64", "[util]") {
  for (const int threads : {1, 2, 3}) {
    for (const auto& [begin, end] : std::vector<std::pair<int64_t, int64_t>>{
             {0, 0}, {5, 5}, {0, 1000}, {7, 40000}, {0, 1000000}, {3, 1234567}}) {
      INFO("threads " << threads << ", [" << begin << ", " << end << ")");
      const auto chunks = chunks_of(begin, end, threads);
      if (begin == end) {
        CHECK(chunks.empty());
        continue;
      }
      REQUIRE(!chunks.empty());
      CHECK(chunks.front().first == begin);
      CHECK(chunks.back().second == end);
      for (size_t i = 0; i < chunks.size(); ++i) {
        CHECK(chunks[i].first < chunks[i].second);
        CHECK((chunks[i].first - begin) % 64 == 0);
        if (i > 0) CHECK(chunks[i].first == chunks[i - 1].second);  // contiguous, no overlap
      }
      // Below serial_below, one call on the caller's thread; above it, several chunks.
      if (end - begin < (1 << 15) || threads == 1) {
        CHECK(chunks.size() == 1);
      } else {
        // About 16 a thread, unless that would make them shorter than 1,024.
        const int64_t at_least = std::min<int64_t>(16 * threads, (end - begin) / 1024);
        CHECK(static_cast<int64_t>(chunks.size()) >= at_least);
      }
    }
  }
}

TEST_CASE("parallel_for gives a slowed thread's share to the others", "[util]") {
  // The thread that takes the first chunk stalls (as a preempted virtual CPU would); the other
  // takes every chunk after it. With one fixed share a thread it would do half.
  const int64_t n = 1 << 20;
  const std::thread::id caller = std::this_thread::get_id();
  std::mutex mutex;
  std::thread::id stalled;
  int64_t done_by_stalled = 0, done_by_other = 0;
  parallel_for(
      0, n,
      [&](int64_t b, int64_t e) {
        if (b == 0) std::this_thread::sleep_for(std::chrono::milliseconds(300));
        const std::lock_guard<std::mutex> lock(mutex);
        if (b == 0) stalled = std::this_thread::get_id();
        (std::this_thread::get_id() == stalled ? done_by_stalled : done_by_other) += e - b;
      },
      /*serial_below=*/1 << 15, /*threads=*/2);
  INFO("caller took the stalled chunk: " << (stalled == caller));
  CHECK(done_by_stalled + done_by_other == n);
  CHECK(done_by_other >= n * 3 / 4);
}

TEST_CASE("ThreadCap caps worker_count on its own thread only, and nests", "[util]") {
  const int uncapped = worker_count();
  {
    const ThreadCap cap(1);
    CHECK(worker_count() == 1);
    int other = 0;
    std::thread t([&] { other = worker_count(); });
    t.join();
    CHECK(other == uncapped);  // another thread keeps its own count
    {
      const ThreadCap none(0);
      CHECK(worker_count() == uncapped);
    }
    CHECK(worker_count() == 1);
    // parallel_for on the capped thread runs every chunk on it.
    std::set<std::thread::id> threads;
    std::mutex mutex;
    parallel_for(0, 1 << 20, [&](int64_t, int64_t) {
      const std::lock_guard<std::mutex> lock(mutex);
      threads.insert(std::this_thread::get_id());
    });
    CHECK(threads.size() == 1);
  }
  CHECK(worker_count() == uncapped);
}

}  // namespace
}  // namespace styleirl
