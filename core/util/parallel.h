#pragma once
// parallel_for: splits [begin, end) into contiguous chunks, one per worker thread, and calls
// body(chunk_begin, chunk_end) on each. Chunks are disjoint, so bodies may write to
// per-index outputs without locks. Ranges shorter than `serial_below` run on the caller's
// thread (thread start-up costs tens of microseconds, more than small MDPs take to sweep).

#include <atomic>
#include <cstdint>
#include <functional>

namespace styleirl {

// Number of worker threads: STYLEIRL_THREADS if set to a positive integer, else the
// hardware concurrency (at least 1).
int worker_count();

void parallel_for(int64_t begin, int64_t end, const std::function<void(int64_t, int64_t)>& body,
                  int64_t serial_below = 1 << 15);

// A barrier for a team of threads that meet often (hundreds of times an evaluation): waiting
// spins briefly (no system call while every member runs), then yields, so it does not starve a
// member that the system preempted.
class SpinBarrier {
 public:
  explicit SpinBarrier(int members) : members_(members) {}
  // Returns once all members have called it (the same number of times).
  void wait();

 private:
  const int members_;
  std::atomic<int> arrived_{0};
  std::atomic<uint32_t> generation_{0};
};

// Runs body(member, barrier) on `members` threads (the caller is member 0) and returns when all
// are done. Every member must call barrier.wait() the same number of times.
void run_team(int members, const std::function<void(int, SpinBarrier&)>& body);

}  // namespace styleirl
