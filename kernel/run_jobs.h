// Independent jobs 0 .. jobs - 1 on up to `threads` threads (and no more than the
// process's limit, kernel/thread_limit.h): each thread takes the next
// job not yet started (so a long job does not hold back a range of short ones), the
// calling thread included. Returns when all are done; an exception from a job reaches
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
  const std::size_t count = std::clamp<std::size_t>(static_cast<std::size_t>(allowed_threads(threads)), 1, jobs);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < count; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ism
