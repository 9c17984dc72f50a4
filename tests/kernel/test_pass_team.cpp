// PassTeam: every part of every pass runs exactly once, on any number of threads; the
// side job runs once (on a helper, or on the caller in finish() when none is free) and
// its helper then works on the passes; a part that decides its pass stops only the
// parts after it; exceptions reach the caller.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "kernel/pass_team.h"
#include "kernel/thread_limit.h"

namespace ism {

namespace {
constexpr std::size_t much_work = std::size_t(1) << 20;
}

// Raises the process's thread limit for one test (3 threads on a 2-core machine: a
// helper in the side job while another runs the passes), and restores it.
struct ThreadLimitFor {
  explicit ThreadLimitFor(int threads) { set_thread_limit(threads); }
  ~ThreadLimitFor() { set_thread_limit(0); }
};

TEST_CASE("a team runs every part of every pass once and the side job once", "[kernel][pass_team]") {
  const ThreadLimitFor limit(3);
  for (const int threads : {1, 2, 3}) {
    for (const std::size_t work : {std::size_t(10), much_work}) {
      std::atomic<int> side_runs{0};
      std::vector<std::atomic<int>> runs(1000);
      PassTeam team(threads, work, [&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));  // still busy as the first pass starts
        ++side_runs;
      });
      std::atomic<bool> bounds_ok{true};  // Catch2's assertions are for the caller's thread only
      for (int pass = 0; pass < 3; ++pass) {
        team.run(Parts{runs.size(), 7}, [&](std::size_t begin, std::size_t end, std::size_t part) {
          if (begin != 7 * part || end != std::min(runs.size(), begin + 7)) bounds_ok = false;
          for (std::size_t i = begin; i < end; ++i) ++runs[i];
          return false;
        });
        for (const std::atomic<int>& r : runs) CHECK(r.load() == pass + 1);
      }
      CHECK(bounds_ok);
      team.finish();
      CHECK(side_runs == 1);
      if (work == 10) CHECK(team.helpers() == 0);
      else CHECK(team.helpers() == threads - 1);
    }
  }
}

TEST_CASE("the side job's helper joins the passes once it is done", "[kernel][pass_team]") {
  if (thread_limit() < 2) return;
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id side_thread;
  std::atomic<bool> side_done{false}, helper_took_one{false};
  std::set<std::thread::id> pass_threads;
  std::mutex seen;
  PassTeam team(2, much_work, [&] {
    side_thread = std::this_thread::get_id();
    side_done = true;
  });
  REQUIRE(team.helpers() == 1);
  // The caller's first part waits (up to 10 s) until another thread has taken a part:
  // only the helper, free after its side job, can.
  team.run(Parts{64, 1}, [&](std::size_t, std::size_t, std::size_t) {
    if (std::this_thread::get_id() != caller) {
      helper_took_one = true;
    } else {
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!helper_took_one && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    }
    std::lock_guard<std::mutex> lock(seen);
    pass_threads.insert(std::this_thread::get_id());
    return false;
  });
  team.finish();
  CHECK(side_done);
  CHECK(helper_took_one);
  CHECK(side_thread != caller);
  CHECK(pass_threads.count(side_thread) == 1);
}

TEST_CASE("a deciding part skips only the parts after it", "[kernel][pass_team]") {
  for (const int threads : {1, 2}) {
    PassTeam team(threads, much_work);
    std::vector<std::atomic<int>> ran(100);
    team.run(Parts{100, 1}, [&](std::size_t, std::size_t, std::size_t part) {
      ++ran[part];
      return part == 40 || part == 70;
    });
    for (std::size_t p = 0; p <= 40; ++p) CHECK(ran[p].load() == 1);
    for (const std::atomic<int>& r : ran) CHECK(r.load() <= 1);
    if (threads == 1)
      for (std::size_t p = 41; p < 100; ++p) CHECK(ran[p].load() == 0);
  }
}

TEST_CASE("a team carries exceptions from parts and from the side job to the caller", "[kernel][pass_team]") {
  for (const int threads : {1, 2}) {
    {
      PassTeam team(threads, much_work, [] { throw std::runtime_error("side"); });
      CHECK_THROWS_WITH(team.run(Parts{50, 1},
                                 [](std::size_t, std::size_t, std::size_t part) -> bool {
                                   if (part == 20) throw std::runtime_error("part");
                                   return false;
                                 }),
                        "part");
      // The team still works after a pass threw.
      std::atomic<int> parts{0};
      team.run(Parts{50, 1}, [&](std::size_t, std::size_t, std::size_t) {
        ++parts;
        return false;
      });
      CHECK(parts == 50);
      CHECK_THROWS_WITH(team.finish(), "side");
    }
    {
      // As one part after another: the lowest part that throws or decides ends the pass.
      PassTeam team(threads, much_work);
      CHECK_THROWS_WITH(team.run(Parts{50, 1},
                                 [](std::size_t, std::size_t, std::size_t part) -> bool {
                                   if (part == 10) throw std::runtime_error("ten");
                                   if (part == 20) throw std::runtime_error("twenty");
                                   return false;
                                 }),
                        "ten");
      CHECK_NOTHROW(team.run(Parts{50, 1}, [](std::size_t, std::size_t, std::size_t part) -> bool {
        if (part == 20) throw std::runtime_error("after the deciding part");
        return part == 10;
      }));
    }
    // Destroyed without finish(): the side job's exception is dropped, not terminate().
    PassTeam team(threads, much_work, [] { throw std::runtime_error("dropped"); });
  }
}

}  // namespace ism
