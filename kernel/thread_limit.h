// The most threads this process runs at once: run_both, run_jobs, the consistent
// partition's candidate search and the certificate's passes each reserve the threads
// they start here and run on their caller alone when none is free, also when one
// parallel step runs inside another. A command's --threads sets the limit before any
// work, so that `--threads N` means N threads in all (a job scheduler's core count),
// not N per step. Unset, it is the machine's cores. Every parallel step gives the same
// result for any number of threads, so what a reservation gets never changes output.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>

namespace ism {

namespace detail {
inline std::atomic<int> thread_limit_value{0};  // 0: unset
inline std::atomic<int> extra_threads{0};       // started by reservations and running now
}  // namespace detail

// threads <= 0 unsets it (the machine's cores again).
inline void set_thread_limit(int threads) { detail::thread_limit_value = std::max(0, threads); }

inline int thread_limit() {
  const int set = detail::thread_limit_value.load();
  if (set > 0) return set;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Up to `wanted` threads besides the caller's, as many as the limit leaves free; they
// are given back when the reservation ends.
class ThreadReservation {
 public:
  explicit ThreadReservation(int wanted) {
    int running = detail::extra_threads.load();
    for (;;) {
      const int take = std::clamp(thread_limit() - 1 - running, 0, std::max(0, wanted));
      if (take == 0 || detail::extra_threads.compare_exchange_weak(running, running + take)) {
        count_ = take;
        return;
      }
    }
  }
  ~ThreadReservation() { detail::extra_threads -= count_; }
  ThreadReservation(const ThreadReservation&) = delete;
  ThreadReservation& operator=(const ThreadReservation&) = delete;
  int count() const { return count_; }

 private:
  int count_ = 0;
};

}  // namespace ism
