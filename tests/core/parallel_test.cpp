// parallel_for / parallel_for_scratch / ExceptionCapture (core/parallel.h): an exception in an
// iteration arrives after the loop unchanged (type, message, vst::Error category) instead of
// terminating the process; the lowest failing iteration wins whatever the thread count; without
// a failure every iteration runs exactly once; each schedule is the OpenMP one asked for.
#include "core/parallel.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"

namespace vst {
namespace {

// Runs each test at 1 thread and at several (restoring the default afterwards).
class ParallelFor : public ::testing::TestWithParam<int> {
protected:
  void SetUp() override {
    saved_ = omp_get_max_threads();
    omp_set_num_threads(GetParam());
  }
  void TearDown() override { omp_set_num_threads(saved_); }
  int saved_ = 1;
};

const Schedule kSchedules[] = {Schedule::static_blocks(), Schedule::static_chunks(3), Schedule::dynamic(),
                               Schedule::dynamic(16)};

TEST_P(ParallelFor, EveryIterationRunsOnceWhenNoneThrows) {
  for (const Schedule& s : kSchedules) {
    std::vector<std::atomic<int>> runs(1000);
    parallel_for(0, 1000, s, [&](std::int64_t i) { ++runs[std::size_t(i)]; });
    for (const auto& r : runs) ASSERT_EQ(r.load(), 1);
    // Other bounds than 0 and an empty range.
    std::atomic<std::int64_t> sum{0};
    parallel_for(-5, 5, s, [&](std::int64_t i) { sum += i; });
    EXPECT_EQ(sum.load(), -5);
    parallel_for(3, 3, s, [&](std::int64_t) { ADD_FAILURE() << "no iteration in an empty range"; });
  }
}

TEST_P(ParallelFor, ErrorArrivesWithItsCategoryAndMessage) {
  for (const Schedule& s : kSchedules) {
    try {
      parallel_for(0, 200, s, [&](std::int64_t i) {
        if (i == 77) throw Error(ErrorCategory::Numerical, "radiance NaN in tet 77", SourceLocation("case.toml", 3));
      });
      FAIL() << "no exception";
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::Numerical);
      EXPECT_EQ(e.message(), "radiance NaN in tet 77");
      EXPECT_EQ(e.where().line, 3);
    }
  }
}

TEST_P(ParallelFor, OtherExceptionTypesKeepTheirType) {
  EXPECT_THROW(parallel_for(0, 50, Schedule::dynamic(),
                            [](std::int64_t i) {
                              if (i == 10) throw std::out_of_range("index 10");
                            }),
               std::out_of_range);
  try {
    parallel_for(0, 50, Schedule::static_blocks(), [](std::int64_t i) {
      if (i == 49) throw 42;  // not even a std::exception
    });
    FAIL() << "no exception";
  } catch (int v) { EXPECT_EQ(v, 42); }
}

TEST_P(ParallelFor, ManyThrowingAtOnceGiveTheLowestIteration) {
  // Every iteration from 100 on throws, in every thread at once; the reported one is 100 for
  // any thread count and schedule.
  for (const Schedule& s : kSchedules) {
    try {
      parallel_for(0, 5000, s, [](std::int64_t i) {
        if (i >= 100) throw Error(ErrorCategory::Geometry, "item " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const Error& e) {
      EXPECT_EQ(e.message(), "item 100");
      EXPECT_EQ(e.category(), ErrorCategory::Geometry);
    }
  }
}

TEST_P(ParallelFor, IterationsAboveAFailureSkipTheirWork) {
  std::atomic<int> after{0};
  EXPECT_THROW(parallel_for(0, 100000, Schedule::dynamic(),
                            [&](std::int64_t i) {
                              if (i == 0) throw Error(ErrorCategory::Internal, "first");
                              ++after;
                            }),
               Error);
  // With one thread nothing runs after the failure; with several, iterations that other
  // threads began before it still finish (how many depends on timing, so not checked).
  if (GetParam() == 1) { EXPECT_EQ(after.load(), 0); }
}

TEST(ExceptionCapture, SkipsOnlyAboveTheLowestFailure) {
  ExceptionCapture c;
  EXPECT_FALSE(c.skips(0));
  c.run(40, [] { throw Error(ErrorCategory::Internal, "40"); });
  EXPECT_TRUE(c.failed());
  EXPECT_TRUE(c.skips(41));
  EXPECT_FALSE(c.skips(39));
  bool ran = false;
  c.run(50, [&] { ran = true; });
  EXPECT_FALSE(ran);
  c.run(10, [] { throw Error(ErrorCategory::Internal, "10"); });  // a lower one replaces it
  EXPECT_TRUE(c.skips(11));
  c.run(20, [&] { ran = true; });
  EXPECT_FALSE(ran);
  try {
    c.rethrow();
    FAIL() << "no exception";
  } catch (const Error& e) { EXPECT_EQ(e.message(), "10"); }
  // A set-up failure comes before every iteration.
  c.run([] { throw Error(ErrorCategory::Internal, "setup"); });
  EXPECT_TRUE(c.skips(0));
  EXPECT_TRUE(c.skips(-1000));
  EXPECT_THROW(c.rethrow(), Error);
}

TEST_P(ParallelFor, ScratchIsPerThreadAndFailuresArrive) {
  std::vector<std::atomic<int>> runs(500);
  std::atomic<int> made{0};
  parallel_for_scratch(
      0, 500, Schedule::dynamic(8),
      [&] {
        ++made;
        return std::vector<int>(4, omp_get_thread_num());
      },
      [&](std::vector<int>& scratch, std::int64_t i) {
        EXPECT_EQ(scratch[0], omp_get_thread_num());  // this thread's own object
        ++runs[std::size_t(i)];
      });
  for (const auto& r : runs) ASSERT_EQ(r.load(), 1);
  EXPECT_LE(made.load(), GetParam());
  EXPECT_GE(made.load(), 1);

  try {
    parallel_for_scratch(
        0, 500, Schedule::static_blocks(), [] { return 0; },
        [](int&, std::int64_t i) {
          if (i % 7 == 3) throw Error(ErrorCategory::Io, "write " + std::to_string(i));
        });
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::Io);
    EXPECT_EQ(e.message(), "write 3");
  }
  // A failing set-up is reported and no iteration runs with a missing scratch.
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for_scratch(
                   0, 100, Schedule::dynamic(), []() -> int { throw std::runtime_error("no memory"); },
                   [&](int&, std::int64_t) { ++ran; }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 0);
}

TEST_P(ParallelFor, CaptureInsideAnOwnRegion) {
  // The pattern for regions with reductions or `omp single`: capture.run around the body.
  ExceptionCapture capture;
  long sum = 0;
#pragma omp parallel reduction(+ : sum)
  {
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t i = 0; i < 300; ++i)
      capture.run(i, [&] {
        if (i == 250 || i == 299) throw Error(ErrorCategory::Numerical, "row " + std::to_string(i));
        sum += 1;
      });
  }
  EXPECT_TRUE(capture.failed());
  EXPECT_LE(sum, 298);
  EXPECT_GE(sum, 250);  // every row below the failure ran
  try {
    capture.rethrow();
    FAIL() << "no exception";
  } catch (const Error& e) { EXPECT_EQ(e.message(), "row 250"); }
  ExceptionCapture clean;
  EXPECT_FALSE(clean.failed());
  EXPECT_NO_THROW(clean.rethrow());
}

TEST_P(ParallelFor, SchedulesAreOpenMPs) {
  // schedule(static): contiguous blocks, the first block on thread 0 (OpenMP 5.2, 11.5.3).
  const int n = 64;
  std::vector<int> owner(n, -1);
  parallel_for(0, n, Schedule::static_blocks(), [&](std::int64_t i) { owner[std::size_t(i)] = omp_get_thread_num(); });
  EXPECT_EQ(owner[0], 0);
  for (int i = 1; i < n; ++i) EXPECT_GE(owner[std::size_t(i)], owner[std::size_t(i) - 1]);
  // schedule(static, 3): chunk k on thread k mod T.
  int threads = 1;
#pragma omp parallel
#pragma omp single
  threads = omp_get_num_threads();
  parallel_for(0, n, Schedule::static_chunks(3), [&](std::int64_t i) { owner[std::size_t(i)] = omp_get_thread_num(); });
  for (int i = 0; i < n; ++i) EXPECT_EQ(owner[std::size_t(i)], (i / 3) % threads);
}

INSTANTIATE_TEST_SUITE_P(Threads, ParallelFor, ::testing::Values(1, 4));

}  // namespace
}  // namespace vst
