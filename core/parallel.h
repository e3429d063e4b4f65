#pragma once
// Exception-safe OpenMP loops. An exception that leaves an OpenMP parallel region calls
// std::terminate, so a vst::Error thrown by one pixel, tet or ray would kill vst instead of
// reaching main's catch. Every parallel loop that can throw goes through this header:
//
// | tool                                      | for                                             |
// |-------------------------------------------|-------------------------------------------------|
// | parallel_for(b, e, schedule, body(i))     | a plain `#pragma omp parallel for`              |
// | parallel_for_scratch(b, e, schedule,      | a region with per-thread working memory (made   |
// |   make(), body(scratch&, i))              | once per thread) around its `omp for`           |
// | ExceptionCapture: run(i, f), rethrow()    | inside a region of one's own (reductions,       |
// |                                           | `omp single`, per-thread sums merged at the end)|
//
// Which exception arrives: the one of the lowest failing iteration, whatever the thread count
// and schedule, so an error message is as reproducible as the results. After a failure at
// iteration k, iterations above k skip their work (one relaxed atomic load each); those below
// k still run, since one of them may fail too and then is the one reported. The exception is
// rethrown unchanged (same type, message, vst::Error category) once the region has ended.
//
// Schedules are the caller's: static vs dynamic and the chunk decide which thread computes
// what, and with per-thread state (seeds, scratch) the results and their determinism depend
// on them, so each loop keeps the schedule it had as a bare pragma.
//
// Needs OpenMP at compile time in every includer (vst_core passes it on); without it the loops
// run serially with the same results.
#include <atomic>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <utility>

namespace vst {

// How the iterations of a loop are dealt to threads (OpenMP's schedule clause).
struct Schedule {
  enum class Kind { Static, Dynamic };
  Kind kind = Kind::Static;
  int chunk = 0;  // 0 with Static: one contiguous block per thread (schedule(static))

  // schedule(static): contiguous equal blocks, one per thread.
  static constexpr Schedule static_blocks() { return {Kind::Static, 0}; }
  // schedule(static, chunk): chunks dealt round-robin.
  static constexpr Schedule static_chunks(int chunk) { return {Kind::Static, chunk < 1 ? 1 : chunk}; }
  // schedule(dynamic, chunk): chunks to whichever thread is free (uneven work per iteration).
  static constexpr Schedule dynamic(int chunk = 1) { return {Kind::Dynamic, chunk < 1 ? 1 : chunk}; }
};

// Catches the exceptions of the iterations of one parallel loop and keeps the one of the
// lowest iteration. Thread-safe; one object per loop, shared by all threads of the region.
class ExceptionCapture {
public:
  // Iteration index of work outside the loop's iterations (per-thread set-up): a failure there
  // is reported before any iteration's and makes every iteration skip.
  static constexpr std::int64_t kSetup = std::numeric_limits<std::int64_t>::min();

  // Runs body() as iteration `index` unless a lower iteration has already failed; an exception
  // it throws is kept (if it is the lowest so far) instead of leaving the region.
  template <class F>
  void run(std::int64_t index, F&& body) noexcept {
    if (skips(index)) return;
    try {
      std::forward<F>(body)();
    } catch (...) { record(index, std::current_exception()); }
  }
  // Per-thread set-up inside a region (index kSetup).
  template <class F>
  void run(F&& body) noexcept {
    run(kSetup, std::forward<F>(body));
  }

  // Whether iteration `index` has nothing left to do (a lower one failed). Lets a long
  // iteration stop early between its own steps.
  bool skips(std::int64_t index) const noexcept { return index > lowest_.load(std::memory_order_relaxed); }
  bool failed() const noexcept { return lowest_.load(std::memory_order_relaxed) != kNone; }

  // After the region: rethrows the kept exception, if any.
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

private:
  static constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();

  void record(std::int64_t index, std::exception_ptr e) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_ || index < error_index_) {
      error_ = std::move(e);
      error_index_ = index;
      lowest_.store(index, std::memory_order_relaxed);
    }
  }

  std::atomic<std::int64_t> lowest_{kNone};  // lowest failed iteration; kNone while none failed
  std::mutex mutex_;                         // guards error_ and error_index_
  std::exception_ptr error_;
  std::int64_t error_index_ = kNone;
};

namespace detail {

// The worksharing loop of an enclosing parallel region (an orphaned `omp for`): every thread
// of the region must call it. One pragma per schedule kind, since OpenMP's schedule kind is
// not an expression; chunk sizes are.
template <class Body>
void omp_for(std::int64_t begin, std::int64_t end, Schedule schedule, ExceptionCapture& capture, Body& body) {
  const int chunk = schedule.chunk;
  if (schedule.kind == Schedule::Kind::Dynamic) {
#pragma omp for schedule(dynamic, chunk)
    for (std::int64_t i = begin; i < end; ++i) capture.run(i, [&] { body(i); });
  } else if (chunk > 0) {
#pragma omp for schedule(static, chunk)
    for (std::int64_t i = begin; i < end; ++i) capture.run(i, [&] { body(i); });
  } else {
#pragma omp for schedule(static)
    for (std::int64_t i = begin; i < end; ++i) capture.run(i, [&] { body(i); });
  }
}

// Holds a per-thread object made by make() in place (no copy or move needed).
template <class Make>
struct Scratch {
  explicit Scratch(Make& make) : value(make()) {}
  decltype(std::declval<Make&>()()) value;
};

}  // namespace detail

// `#pragma omp parallel for schedule(...)` over [begin, end): body(i) for each i.
template <class Body>
void parallel_for(std::int64_t begin, std::int64_t end, Schedule schedule, Body&& body) {
  ExceptionCapture capture;
#pragma omp parallel
  detail::omp_for(begin, end, schedule, capture, body);
  capture.rethrow();
}

// The same with per-thread working memory: each thread calls make() once (inside the region)
// and then body(scratch, i) for its iterations with a reference to what make() returned. A
// failing make() is reported like a failing iteration (before all of them).
template <class Make, class Body>
void parallel_for_scratch(std::int64_t begin, std::int64_t end, Schedule schedule, Make&& make, Body&& body) {
  ExceptionCapture capture;
#pragma omp parallel
  {
    std::optional<detail::Scratch<Make>> scratch;
    capture.run([&] { scratch.emplace(make); });
    // A thread whose make() failed never runs an iteration (all skip), so *scratch is set.
    auto one = [&](std::int64_t i) { body(scratch->value, i); };
    detail::omp_for(begin, end, schedule, capture, one);
  }
  capture.rethrow();
}

}  // namespace vst
