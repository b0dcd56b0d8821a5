#pragma once
// parallel_for: splits [begin, end) into contiguous, disjoint chunks and calls
// body(chunk_begin, chunk_end) once on each, from the worker threads, so bodies may write to
// per-index outputs without locks. The workers take the chunks in order as they finish the
// ones before, about 16 each: on a shared machine one thread may run slower than the other
// (another tenant's load, a preempted virtual CPU), and with one fixed share a thread the
// whole call waited for the slower (improvement sweeps on the 2-core host: 12-17 % less time
// cold, 10 % warm). A body may thus be called several times on one thread. Chunks start at
// multiples of 64 indices from begin (and are at least 1,024 long). Ranges shorter than
// `serial_below` run on the caller's thread (thread start-up costs tens of microseconds, more
// than small MDPs take to sweep).

#include <atomic>
#include <cstdint>
#include <functional>

namespace styleirl {

// Number of worker threads: STYLEIRL_THREADS if set to a positive integer, else the
// hardware concurrency (at least 1); at most the calling thread's cap (ThreadCap) when it has one.
int worker_count();

// Caps worker_count() on the thread that makes it, for its lifetime (caps nest; the innermost
// holds). The studio's preview worker takes one while a preview plays, so the solver leaves the
// renderer its share of the cores. limit <= 0: no cap.
class ThreadCap {
 public:
  explicit ThreadCap(int limit);
  ~ThreadCap();
  ThreadCap(const ThreadCap&) = delete;
  ThreadCap& operator=(const ThreadCap&) = delete;

 private:
  int previous_;
};

// threads: how many run the chunks (0: worker_count()), at most one per 1,024 indices.
void parallel_for(int64_t begin, int64_t end, const std::function<void(int64_t, int64_t)>& body,
                  int64_t serial_below = 1 << 15, int threads = 0);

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
