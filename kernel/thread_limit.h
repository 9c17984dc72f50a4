// The most threads this process's parallel steps may run at once: run_both,
// run_jobs, the consistent partition's candidate search and the certificate's passes
// all stay under it. A command's --threads sets it once before any work, so that
// `--threads 1` means one thread everywhere (a job scheduler's core count), not only
// in the steps whose options carry a thread count. Unset, it is the machine's cores.
// Every parallel step gives the same result for any limit.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>

namespace ism {

namespace detail {
inline std::atomic<int> thread_limit_value{0};  // 0: unset
}

// threads <= 0 unsets it (the machine's cores again).
inline void set_thread_limit(int threads) { detail::thread_limit_value = std::max(0, threads); }

inline int thread_limit() {
  const int set = detail::thread_limit_value.load();
  if (set > 0) return set;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// `wanted` threads, capped by the limit.
inline int allowed_threads(int wanted) { return std::clamp(wanted, 1, thread_limit()); }

}  // namespace ism
