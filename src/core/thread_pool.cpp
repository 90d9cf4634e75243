// The worker loop: workers sleep until a new batch (generation) is published, claim task
// indices from an atomic counter until none are left, and the last one out wakes the submitter.
#include "facet/core/thread_pool.hpp"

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

void ThreadPool::run_tasks(std::size_t count, TaskRef task) {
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
    next_task_.store(0, std::memory_order_relaxed);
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

void ThreadPool::work_on_current_job(int worker) {
  for (;;) {
    const std::size_t i = next_task_.fetch_add(1, std::memory_order_relaxed);
    if (i >= job_count_) return;
    if (failed_.load(std::memory_order_relaxed)) continue;  // drain the rest after a failure
    try {
      job_.call(job_.object, i, worker);
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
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
