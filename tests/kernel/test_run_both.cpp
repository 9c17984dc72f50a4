// run_both: both pieces run (on two threads when there is enough work), their results
// are those of running them one after the other, and an exception from either piece
// reaches the caller instead of terminating the process.
#include <catch2/catch.hpp>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "kernel/run_both.h"
#include "kernel/run_jobs.h"
#include "kernel/thread_limit.h"

namespace ism {

TEST_CASE("run_both runs both pieces and gives the sequential result", "[kernel][run_both]") {
  for (const std::size_t work : {std::size_t(10), std::size_t(1) << 20}) {
    std::vector<long long> a(1000), b(1000);
    run_both(
        work, [&] { std::iota(a.begin(), a.end(), 0LL); }, [&] { std::iota(b.begin(), b.end(), 7LL); });
    CHECK(a.front() == 0);
    CHECK(a.back() == 999);
    CHECK(b.front() == 7);
    CHECK(b.back() == 1006);
  }
}

TEST_CASE("run_both uses a second thread only for enough work on a machine with two cores", "[kernel][run_both]") {
  CHECK_FALSE(worth_a_second_thread(100));
  CHECK(worth_a_second_thread(std::size_t(1) << 20) == (std::thread::hardware_concurrency() > 1));
  std::thread::id a_id, b_id;
  run_both(
      100, [&] { a_id = std::this_thread::get_id(); }, [&] { b_id = std::this_thread::get_id(); });
  CHECK(a_id == std::this_thread::get_id());
  CHECK(b_id == std::this_thread::get_id());  // too little work: one after the other
}

TEST_CASE("run_both carries either piece's exception to the caller", "[kernel][run_both]") {
  for (const std::size_t work : {std::size_t(10), std::size_t(1) << 20}) {
    std::atomic<bool> other_ran{false};
    CHECK_THROWS_WITH(run_both(
                          work, [&] { other_ran = true; }, [] { throw std::runtime_error("from b"); }),
                      "from b");
    CHECK(other_ran);
    CHECK_THROWS_WITH(run_both(
                          work, [] { throw std::runtime_error("from a"); }, [&] { other_ran = true; }),
                      "from a");
    // Both throw: a's exception, after b has finished.
    CHECK_THROWS_WITH(run_both(
                          work, [] { throw std::runtime_error("a"); }, [] { throw std::runtime_error("b"); }),
                      "a");
  }
}

// With the limit at two, a step inside another's second thread finds none free: N
// threads in all, not N per step.
TEST_CASE("nested parallel steps share the thread limit", "[kernel][run_both]") {
  struct Unset {
    ~Unset() { set_thread_limit(0); }
  } unset;
  set_thread_limit(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id inner_a, inner_b, outer_b;
  run_both(
      std::size_t(1) << 20,
      [&] {
        run_both(
            std::size_t(1) << 20, [&] { inner_a = std::this_thread::get_id(); },
            [&] { inner_b = std::this_thread::get_id(); });
      },
      [&] { outer_b = std::this_thread::get_id(); });
  CHECK(inner_a == caller);
  CHECK(inner_b == caller);  // the one free thread is the outer step's
  CHECK(outer_b != caller);
  {
    const ThreadReservation one(1);
    CHECK(one.count() == 1);
    CHECK(ThreadReservation(1).count() == 0);
  }
  CHECK(ThreadReservation(1).count() == 1);  // given back
}

// What `ism map --threads 1` relies on: with the process's limit at one thread, every
// step that would start a second one runs on the caller instead.
TEST_CASE("a thread limit of one keeps run_both and run_jobs on the calling thread", "[kernel][run_both]") {
  struct Unset {
    ~Unset() { set_thread_limit(0); }  // other tests see the machine's cores again
  } unset;
  const std::thread::id caller = std::this_thread::get_id();
  set_thread_limit(1);
  CHECK(thread_limit() == 1);
  CHECK(ThreadReservation(8).count() == 0);
  CHECK_FALSE(worth_a_second_thread(std::size_t(1) << 20));
  std::thread::id a_id, b_id;
  run_both(
      std::size_t(1) << 20, [&] { a_id = std::this_thread::get_id(); }, [&] { b_id = std::this_thread::get_id(); });
  CHECK(a_id == caller);
  CHECK(b_id == caller);
  b_id = {};
  run_both_if(true, [] {}, [&] { b_id = std::this_thread::get_id(); });
  CHECK(b_id == caller);
  std::vector<std::thread::id> job_ids(16);
  run_jobs(job_ids.size(), 4, [&](std::size_t j) { job_ids[j] = std::this_thread::get_id(); });
  for (const std::thread::id& id : job_ids) CHECK(id == caller);
  // Unset: the machine's cores, and a second thread where there are two.
  set_thread_limit(0);
  CHECK(thread_limit() == std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  if (std::thread::hardware_concurrency() > 1) {
    run_both(
        std::size_t(1) << 20, [] {}, [&] { b_id = std::this_thread::get_id(); });
    CHECK(b_id != caller);
  }
}

}  // namespace ism
