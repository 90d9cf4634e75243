#include "facet/core/thread_pool.hpp"

#include <atomic>
#include <barrier>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

class ThreadPoolTest : public ::testing::TestWithParam<int> {};

TEST_P(ThreadPoolTest, RunsEveryTaskExactlyOnce) {
  ThreadPool pool(GetParam());
  for (Schedule schedule : {Schedule::kShared, Schedule::kAffine}) {
    for (std::size_t tasks : {1, 3, 1000}) {
      std::vector<std::atomic<int>> hits(tasks);
      std::atomic<int> bad_worker{0};
      pool.run(
          tasks,
          [&](std::size_t task, int worker) {
            hits[task].fetch_add(1);
            if (worker < 0 || worker >= pool.concurrency()) bad_worker.fetch_add(1);
          },
          schedule);
      for (std::size_t i = 0; i < tasks; ++i) ASSERT_EQ(hits[i].load(), 1) << "task " << i;
      EXPECT_EQ(bad_worker.load(), 0);
    }
    pool.run(
        0, [&](std::size_t, int) { FAIL() << "no tasks to run"; }, schedule);
  }
}

TEST_P(ThreadPoolTest, AffineSharesStartOnTheirOwnWorkers) {
  // One task per worker, each waiting for all the others to start: no worker can finish its
  // own share and take another's first, so task w runs on worker w.
  ThreadPool pool(GetParam());
  const auto n = static_cast<std::size_t>(pool.concurrency());
  for (int batch = 0; batch < 20; ++batch) {
    std::barrier all_started(static_cast<std::ptrdiff_t>(n));
    std::vector<int> ran_on(n, -1);
    pool.run(
        n,
        [&](std::size_t task, int worker) {
          all_started.arrive_and_wait();
          ran_on[task] = worker;
        },
        Schedule::kAffine);
    for (std::size_t w = 0; w < n; ++w) ASSERT_EQ(ran_on[w], static_cast<int>(w)) << batch;
  }
}

TEST_P(ThreadPoolTest, AffineWorkersHelpFromTheBacksOfTheOthersShares) {
  // Worker 0's first task waits until another worker has taken a task of its share; whatever
  // the timing, each share's owner runs a prefix of it and the helpers the rest.
  ThreadPool pool(GetParam());
  const auto n = static_cast<std::size_t>(pool.concurrency());
  const std::size_t tasks = 40 * n, share0 = tasks / n;
  std::vector<int> ran_on(tasks, -1);
  std::atomic<bool> helped{false};
  pool.run(
      tasks,
      [&](std::size_t task, int worker) {
        if (task < share0 && worker != 0) {
          helped = true;  // (and slowly, so that worker 0 takes more of its own share)
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (task == 0 && n > 1 && !helped && std::chrono::steady_clock::now() < deadline)
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ran_on[task] = worker;
      },
      Schedule::kAffine);
  for (std::size_t w = 0; w < n; ++w) {
    const std::size_t front = tasks * w / n, back = tasks * (w + 1) / n;
    std::size_t own = front;
    while (own < back && ran_on[own] == static_cast<int>(w)) ++own;
    for (std::size_t i = own; i < back; ++i) {
      EXPECT_NE(ran_on[i], static_cast<int>(w)) << "share " << w << ", task " << i;
    }
  }
  EXPECT_EQ(helped.load(), n > 1);
}

TEST_P(ThreadPoolTest, ParallelForChunksDependOnlyOnRangeAndGrain) {
  ThreadPool pool(GetParam());
  std::mutex mutex;
  std::set<std::pair<std::size_t, std::size_t>> chunks;
  pool.parallel_for(3, 103, 7, [&](std::size_t lo, std::size_t hi) {
    const std::lock_guard lock(mutex);
    chunks.insert({lo, hi});
  });
  std::set<std::pair<std::size_t, std::size_t>> expected;
  for (std::size_t lo = 3; lo < 103; lo += 7)
    expected.insert({lo, std::min<std::size_t>(lo + 7, 103)});
  EXPECT_EQ(chunks, expected);
  int calls = 0;
  pool.parallel_for(5, 5, 1, [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST_P(ThreadPoolTest, SumIsTheSameForEveryThreadCount) {
  ThreadPool pool(GetParam());
  std::vector<double> partial(64);
  pool.run(partial.size(), [&](std::size_t task, int) {
    double s = 0;
    for (std::size_t i = task * 1000; i < (task + 1) * 1000; ++i) s += 1.0 / double(i + 1);
    partial[task] = s;
  });
  double total = 0;
  for (double p : partial) total += p;
  // Per-task results combined in task order: bit-identical to the serial sum of the same chunks.
  double serial = 0;
  for (std::size_t task = 0; task < 64; ++task) {
    double s = 0;
    for (std::size_t i = task * 1000; i < (task + 1) * 1000; ++i) s += 1.0 / double(i + 1);
    serial += s;
  }
  EXPECT_EQ(total, serial);
}

TEST_P(ThreadPoolTest, RethrowsTheFirstExceptionAndStaysUsable) {
  ThreadPool pool(GetParam());
  EXPECT_THROW(pool.run(100,
                        [&](std::size_t task, int) {
                          if (task == 17) throw std::runtime_error("task 17 failed");
                        }),
               std::runtime_error);
  std::atomic<int> count{0};
  pool.run(50, [&](std::size_t, int) { count.fetch_add(1); });
  EXPECT_EQ(count.load(), 50);
}

TEST_P(ThreadPoolTest, NestedRunsExecuteInline) {
  ThreadPool pool(GetParam());
  std::atomic<int> inner{0};
  pool.run(4,
           [&](std::size_t, int) { pool.run(10, [&](std::size_t, int) { inner.fetch_add(1); }); });
  EXPECT_EQ(inner.load(), 40);
}

TEST_P(ThreadPoolTest, ManySmallBatchesAndConcurrentSubmitters) {
  ThreadPool pool(GetParam());
  std::atomic<long> total{0};
  auto submit = [&] {
    for (int batch = 0; batch < 200; ++batch) {
      pool.run(8, [&](std::size_t task, int) { total.fetch_add(long(task)); });
    }
  };
  std::thread a(submit), b(submit);
  a.join();
  b.join();
  EXPECT_EQ(total.load(), 2L * 200 * 28);
}

INSTANTIATE_TEST_SUITE_P(Threads, ThreadPoolTest, ::testing::Values(0, 1, 2, 4),
                         [](const auto& param_info) {
                           return "t" + std::to_string(param_info.param);
                         });

TEST(ThreadPool, RejectsBadThreadCounts) {
  EXPECT_THROW(ThreadPool(-1), Error);
  EXPECT_THROW(ThreadPool(1000), Error);
  EXPECT_GE(ThreadPool::hardware_threads(), 1);
  EXPECT_EQ(ThreadPool(0).concurrency(), 1);
  EXPECT_EQ(ThreadPool(3).concurrency(), 3);
}

}  // namespace
}  // namespace facet
