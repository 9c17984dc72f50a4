// Two independent pieces of work at once: b on a second thread when asked to (or, for
// run_both, when there is enough work, `work` elements, at least 16 K) and the
// process's thread limit leaves one free (kernel/thread_limit.h), otherwise a then b.
// Returns when both are done; an exception from either reaches the caller (a's when
// both throw). For pieces whose results are
// put together in a fixed order afterwards, so that the output is the same either way.
#pragma once

#include <cstddef>
#include <future>
#include <thread>
#include <utility>

#include "kernel/thread_limit.h"

namespace ism {

inline bool worth_a_second_thread(std::size_t work) {
  return work >= (std::size_t(1) << 14) && thread_limit() > 1;
}

template <class A, class B>
void run_both_if(bool at_once, A&& a, B&& b) {
  const ThreadReservation second_thread(at_once ? 1 : 0);
  if (second_thread.count() == 0) {
    a();
    b();
    return;
  }
  std::future<void> second = std::async(std::launch::async, std::forward<B>(b));
  a();  // when a throws, `second` waits for b as it is destroyed
  second.get();
}

template <class A, class B>
void run_both(std::size_t work, A&& a, B&& b) {
  run_both_if(worth_a_second_thread(work), std::forward<A>(a), std::forward<B>(b));
}

}  // namespace ism
