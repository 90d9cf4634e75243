// The worker loop: workers sleep until a new batch (generation) is published, claim task
// indices (from an atomic counter, or from the atomic ranges of the affine shares) until none
// are left, and the last one out wakes the submitter.
#include "facet/core/thread_pool.hpp"

#include <cstdint>

#include "facet/core/error.hpp"

namespace facet {
namespace {

// The pool and worker index of the current thread, so nested run() calls execute inline.
thread_local const ThreadPool* tls_pool = nullptr;
thread_local int tls_worker = 0;

}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads < 0 || threads > 256)
    throw_invalid_argument("threads", threads, "must be in [0, 256]");
  shares_ = std::make_unique<Share[]>(static_cast<std::size_t>(threads > 0 ? threads : 1));
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

int ThreadPool::hardware_threads() noexcept {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void ThreadPool::run_tasks(std::size_t count, TaskRef task, Schedule schedule) {
  if (count == 0) return;
  if (workers_.empty() || tls_pool == this) {
    for (std::size_t i = 0; i < count; ++i) task.call(task.object, i, tls_worker);
    return;
  }
  const std::lock_guard submit(submit_mutex_);
  {
    const std::lock_guard lock(mutex_);
    job_ = task;
    job_count_ = count;
    // (A share's bounds are 32-bit: a larger batch is shared.)
    job_affine_ = schedule == Schedule::kAffine && count <= UINT32_MAX;
    next_task_.store(0, std::memory_order_relaxed);
    if (job_affine_) {
      const std::size_t n = workers_.size();
      for (std::size_t w = 0; w < n; ++w) {
        const std::uint64_t front = count * w / n, back = count * (w + 1) / n;
        shares_[w].range.store(front | back << 32, std::memory_order_relaxed);
      }
    }
    failed_.store(false, std::memory_order_relaxed);
    error_ = nullptr;
    busy_workers_ = workers_.size();
    ++generation_;
  }
  wake_.notify_all();
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return busy_workers_ == 0; });
    error = std::exchange(error_, nullptr);
  }
  if (error) std::rethrow_exception(error);
}

std::size_t ThreadPool::take_from_share(int share, bool front) noexcept {
  std::atomic<std::uint64_t>& range = shares_[static_cast<std::size_t>(share)].range;
  std::uint64_t r = range.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t lo = r & 0xFFFFFFFF, hi = r >> 32;
    if (lo >= hi) return kNoTask;
    const std::uint64_t taken = front ? lo : hi - 1;
    const std::uint64_t rest = front ? (lo + 1) | hi << 32 : lo | (hi - 1) << 32;
    if (range.compare_exchange_weak(r, rest, std::memory_order_relaxed)) return taken;
  }
}

void ThreadPool::run_task(std::size_t i, int worker) {
  if (failed_.load(std::memory_order_relaxed)) return;  // drain the rest after a failure
  try {
    job_.call(job_.object, i, worker);
  } catch (...) {
    const std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    failed_.store(true, std::memory_order_relaxed);
  }
}

void ThreadPool::work_on_current_job(int worker) {
  if (!job_affine_) {
    for (;;) {
      const std::size_t i = next_task_.fetch_add(1, std::memory_order_relaxed);
      if (i >= job_count_) return;
      run_task(i, worker);
    }
  }
  // This worker's share from its front, then the others' from their backs (shares only
  // shrink, so one pass over them finds every task left).
  const int n = thread_count();
  for (std::size_t i; (i = take_from_share(worker, true)) != kNoTask;) run_task(i, worker);
  for (int k = 1; k < n; ++k) {
    const int other = (worker + k) % n;
    for (std::size_t i; (i = take_from_share(other, false)) != kNoTask;) run_task(i, worker);
  }
}

void ThreadPool::worker_loop(int index) {
  tls_pool = this;
  tls_worker = index;
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    work_on_current_job(index);
    const std::lock_guard lock(mutex_);
    if (--busy_workers_ == 0) done_.notify_one();
  }
}

}  // namespace facet
