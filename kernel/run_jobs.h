// Independent jobs 0 .. jobs - 1 on up to `threads` threads, the caller's included (as
// many as the process's thread limit leaves free, kernel/thread_limit.h): each thread
// takes the next job not yet started (so a long job does not hold back a range of
// short ones). Returns when all are done; an exception from a job reaches
// the caller, the lowest job's first when several throw. For jobs that write only
// their own results, put together in job order afterwards, so that the output is the
// same for any thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

#include "kernel/thread_limit.h"

namespace ism {

template <class Work>
void run_jobs(std::size_t jobs, int threads, Work&& work) {
  if (jobs == 0) return;
  std::vector<std::exception_ptr> errors(jobs);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs; j = next++) {
      try {
        work(j);
      } catch (...) {
        errors[j] = std::current_exception();
      }
    }
  };
  const std::size_t wanted = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, jobs);
  const ThreadReservation extra(static_cast<int>(wanted - 1));
  std::vector<std::thread> pool;
  for (int t = 0; t < extra.count(); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ism
