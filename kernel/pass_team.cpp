#include "kernel/pass_team.h"

#include <algorithm>
#include <atomic>
#include <system_error>
#include <utility>

namespace ism {

namespace {
// Below this many elements a pass is cheaper on one thread than a thread's start.
constexpr std::size_t worth_helpers = 8192;
}  // namespace

// One pass: its parts are claimed through `next`; `first_decided` is the lowest part
// so far that returned true or threw (parts after it are skipped).
struct PassTeam::Pass {
  Parts parts;
  const Body* body = nullptr;
  std::atomic<std::size_t> next{0}, first_decided{0};
  // Per worker (the caller 0, helper i at i + 1): the part that threw, and what.
  std::vector<std::pair<std::size_t, std::exception_ptr>> errors;
  int inside = 0;  // helpers in this pass, guarded by mutex_

  void decide(std::size_t p) {
    std::size_t seen = first_decided.load();
    while (p < seen && !first_decided.compare_exchange_weak(seen, p)) {
    }
  }

  void work(std::size_t worker) {
    const std::size_t count = parts.count();
    std::size_t p = 0;
    try {
      for (p = next++; p < count && p < first_decided.load(); p = next++)
        if ((*body)(p * parts.size, std::min(parts.n, (p + 1) * parts.size), p)) decide(p);
    } catch (...) {
      // A throw ends the pass where it happened, as it would one part after another.
      errors[worker] = {p, std::current_exception()};
      decide(p);
    }
  }

  // The exception of the lowest part that threw, when no part before it decided the
  // pass: what running the parts one after another would have thrown.
  void rethrow() const {
    const std::pair<std::size_t, std::exception_ptr>* lowest = nullptr;
    for (const auto& e : errors)
      if (e.second && (!lowest || e.first < lowest->first)) lowest = &e;
    if (lowest && lowest->first == first_decided.load()) std::rethrow_exception(lowest->second);
  }
};

PassTeam::PassTeam(int threads, std::size_t work, std::function<void()> side)
    : reservation_(threads <= 1 || work < worth_helpers ? 0 : threads - 1), side_(std::move(side)) {
  if (!side_) side_done_ = finished_ = true;
  try {
    for (int t = 0; t < reservation_.count(); ++t)
      threads_.emplace_back(&PassTeam::help, this, std::size_t(t + 1), t == 0 && bool(side_));
  } catch (const std::system_error&) {
    // No thread to be had (a loaded machine): the team runs on the ones it has, the
    // side job on the caller when it has none.
  }
}

PassTeam::~PassTeam() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void PassTeam::help(std::size_t worker, bool side_first) {
  if (side_first) {
    std::exception_ptr error;
    try {
      side_();
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    side_error_ = error;
    side_done_ = true;
    left_.notify_all();
  }
  std::uint64_t joined = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (pass_ && generation_ != joined); });
    if (stop_) return;
    joined = generation_;
    Pass* pass = pass_;
    ++pass->inside;
    lock.unlock();
    pass->work(worker);
    lock.lock();
    if (--pass->inside == 0) left_.notify_all();
  }
}

void PassTeam::run(Parts parts, const Body& body) {
  Pass pass;
  pass.parts = parts;
  pass.body = &body;
  pass.first_decided = parts.count();
  pass.errors.resize(threads_.size() + 1);
  if (!threads_.empty() && parts.count() > 1) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pass_ = &pass;
      ++generation_;
    }
    wake_.notify_all();
  }
  pass.work(0);
  {
    // No helper joins once pass_ is cleared; wait for those inside to leave.
    std::unique_lock<std::mutex> lock(mutex_);
    if (pass_ == &pass) pass_ = nullptr;
    left_.wait(lock, [&] { return pass.inside == 0; });
  }
  pass.rethrow();
}

void PassTeam::finish() {
  if (finished_) return;
  finished_ = true;
  if (threads_.empty()) {
    side_();  // throws straight to the caller
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  left_.wait(lock, [&] { return side_done_; });
  if (side_error_) std::rethrow_exception(side_error_);
}

}  // namespace ism
