// ThreadPool — a fixed set of worker threads that run batches of indexed tasks.
//
// `run(count, fn)` calls fn(task, worker) for every task in [0, count) and returns when all are
// done; which worker runs a task varies, but what the tasks are never does, so results that are
// written per task are the same for any thread count (parallel_for's chunks depend only on the
// range and the grain). With 0 threads everything runs synchronously on the calling thread, for
// debugging and as the reference. The first exception a task throws is rethrown by run().
//
// Tasks are handed out in one of two ways (Schedule). Shared: each worker takes the next task
// nobody has taken. Affine: the tasks are cut into concurrency() contiguous shares, worker w
// takes the tasks of share w from its front, and a worker whose share is done takes tasks from
// the backs of the others'. Batches of the same count then run each task on the same worker
// from one batch to the next, as far as the load allows, so data a task touched last time is
// still in that core's caches: tiles of a framebuffer drawn frame after frame, for instance.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace facet {

enum class Schedule : std::uint8_t { kShared, kAffine };

class ThreadPool {
 public:
  // `threads` worker threads, in [0, 256]; 0 runs tasks on the caller.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int thread_count() const noexcept { return static_cast<int>(workers_.size()); }
  // How many tasks may run at once: the `worker` argument of a task is below this.
  int concurrency() const noexcept { return workers_.empty() ? 1 : thread_count(); }

  // Calls fn(std::size_t task, int worker) for each task in [0, count). A call from inside one of
  // this pool's tasks runs its tasks inline on that worker rather than deadlocking.
  template <typename F>
  void run(std::size_t count, F&& fn, Schedule schedule = Schedule::kShared) {
    using Fn = std::remove_reference_t<F>;
    run_tasks(
        count,
        {&fn, [](void* f, std::size_t task, int worker) { (*static_cast<Fn*>(f))(task, worker); }},
        schedule);
  }

  // Splits [begin, end) into consecutive chunks of `grain` elements (the last may be shorter)
  // and calls fn(chunk_begin, chunk_end) for each, in parallel.
  template <typename F>
  void parallel_for(std::size_t begin, std::size_t end, std::size_t grain, F&& fn,
                    Schedule schedule = Schedule::kShared) {
    if (end <= begin) return;
    if (grain == 0) grain = 1;
    const std::size_t chunks = (end - begin + grain - 1) / grain;
    run(
        chunks,
        [&](std::size_t chunk, int) {
          const std::size_t lo = begin + chunk * grain;
          fn(lo, lo + grain < end ? lo + grain : end);
        },
        schedule);
  }

  // A default for callers with no preference: the machine's hardware threads.
  static int hardware_threads() noexcept;

 private:
  struct TaskRef {
    void* object = nullptr;
    void (*call)(void*, std::size_t, int) = nullptr;
  };

  // An affine share: the tasks [front, back) not yet taken, as front | back << 32, on a cache
  // line of its own.
  struct alignas(64) Share {
    std::atomic<std::uint64_t> range{0};
  };
  static constexpr std::size_t kNoTask = ~std::size_t{0};

  void run_tasks(std::size_t count, TaskRef task, Schedule schedule);
  void worker_loop(int index);
  void work_on_current_job(int worker);
  void run_task(std::size_t i, int worker);
  std::size_t take_from_share(int share, bool front) noexcept;

  std::vector<std::thread> workers_;
  std::mutex submit_mutex_;  // one batch at a time from outside the pool
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  TaskRef job_;
  std::size_t job_count_ = 0;
  bool job_affine_ = false;
  std::atomic<std::size_t> next_task_{0};
  std::unique_ptr<Share[]> shares_;  // one per worker
  std::atomic<bool> failed_{false};
  std::size_t busy_workers_ = 0;
  std::exception_ptr error_;
};

}  // namespace facet
