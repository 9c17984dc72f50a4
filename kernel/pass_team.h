// Passes run one after another by a team of threads that also has one side job: the
// map certificate's passes over cells and faces, and its partition check beside them.
//
// A pass is [0, n) cut into parts of `size` elements, handed out in increasing order.
// The caller's thread runs the passes in turn; the team's other threads (as many as
// the process's thread limit leaves free, kernel/thread_limit.h) join whichever pass
// is running whenever they are free and take its next part until none is left. One of
// them starts with the side job, so a long side job does not hold a thread the passes
// then lack for their whole length: they run on one thread fewer until it is done.
// Without a free thread the side job runs on the caller in finish().
//
// Invariant: results that a body keeps per part and that are read in part order do
// not depend on the thread count or on the timing. A body returns true when its part
// decided the pass (a failure that comes first); parts after the first such part are
// then skipped, since their results could not come first. A part that throws decides
// the pass too: run() rethrows, after every thread has left the pass, the exception of
// the lowest part that threw when no part before it decided the pass (what running
// the parts one after another would have thrown). One from the side job is rethrown
// by finish().
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "kernel/thread_limit.h"

namespace ism {

struct Parts {
  std::size_t n = 0, size = 1;
  std::size_t count() const { return (n + size - 1) / size; }
};

class PassTeam {
 public:
  using Body = std::function<bool(std::size_t begin, std::size_t end, std::size_t part)>;

  // Up to threads - 1 helpers; none when `work` (the elements the passes touch) is too
  // little to pay for a thread. `side` may be empty.
  PassTeam(int threads, std::size_t work, std::function<void()> side = {});
  ~PassTeam();  // waits for the helpers; an exception not collected by finish() is dropped
  PassTeam(const PassTeam&) = delete;
  PassTeam& operator=(const PassTeam&) = delete;

  // Runs body over the parts of `parts` on the caller and every free helper.
  void run(Parts parts, const Body& body);
  // Waits for the side job (runs it here when no helper was free) and rethrows its
  // exception. Call once, after the passes whose results come before the side job's.
  void finish();

  int helpers() const { return int(threads_.size()); }

 private:
  struct Pass;
  void help(std::size_t worker, bool side_first);

  ThreadReservation reservation_;
  std::function<void()> side_;
  std::exception_ptr side_error_;
  bool side_done_ = false;  // guarded by mutex_
  bool finished_ = false;   // finish() ran the side job or collected it

  std::mutex mutex_;
  std::condition_variable wake_, left_;
  Pass* pass_ = nullptr;          // the pass helpers may join, guarded by mutex_
  std::uint64_t generation_ = 0;  // counts passes, so a helper joins each once
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace ism
