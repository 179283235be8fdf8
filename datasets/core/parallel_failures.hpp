#pragma once
// An exception may not leave an OpenMP region (the runtime calls std::terminate). Every parallel
// loop that can throw runs its body through ParallelFailures::run and calls rethrow() after the
// region. The failure of the lowest iteration index is the one rethrown, so the message does not
// depend on the thread count or the schedule; iterations above a recorded failure are skipped
// (every iteration below it still runs, so the lowest failing index is always found).
#include <atomic>
#include <cstddef>
#include <exception>
#include <limits>
#include <mutex>

namespace hf::core {

class ParallelFailures {
 public:
  // Runs body() for iteration `index`, keeping its exception instead of letting it escape.
  template <typename Body>
  void run(std::size_t index, Body&& body) noexcept {
    if (index > lowest_.load(std::memory_order_relaxed)) return;
    try {
      body();
    } catch (...) {
      record(index, std::current_exception());
    }
  }
  bool failed() const { return lowest_.load() != kNone; }
  // After the region: rethrows the failure of the lowest index, if any.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  void record(std::size_t index, std::exception_ptr e) noexcept {
    std::lock_guard lock(mutex_);
    if (index < lowest_.load()) {
      lowest_.store(index);
      error_ = std::move(e);
    }
  }
  std::atomic<std::size_t> lowest_{kNone};
  std::mutex mutex_;
  std::exception_ptr error_;
};

}  // namespace hf::core
