// RunParallelTasks: independent tasks shared among worker threads.
//
// Each task is a whole unit of work (a child labeling, a candidate hex mesh), so the results do
// not depend on the thread count as long as every task writes only its own output. An exception
// of a task (out of memory, say) stops the tasks not yet started and is rethrown on the calling
// thread: an exception leaving a thread would end the process.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace polycube
{

/// The worker threads to use for `count` tasks: `requested` when positive, else every core; at
/// least 1 and at most `count`.
inline int ParallelTaskThreads(int requested, int count)
{
  const int available = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, std::min(available, count));
}

/// Runs task(i, worker) for i = 0..count-1 on `threads` threads (worker in [0, threads)). With
/// more than one thread the tasks run on new threads and the calling thread calls `poll`, when
/// given, about every `pollSeconds` until they end (a progress report that must come from the
/// calling thread); with one, they run on the calling thread, in order.
inline void RunParallelTasks(int count, int threads, const std::function<void(int, int)>& task,
  const std::function<void()>& poll = {}, double pollSeconds = 0.1)
{
  std::atomic<int> next(0);
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  int running = 0;
  auto work = [&](int worker) {
    try
    {
      for (int i = next++; i < count; i = next++)
      {
        task(i, worker);
      }
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(mutex);
      failure = failure ? failure : std::current_exception();
      next = count;
    }
  };
  const int used = std::max(1, std::min(threads, count));
  if (used == 1)
  {
    work(0);
  }
  else
  {
    std::vector<std::thread> pool;
    running = used;
    for (int w = 0; w < used; ++w)
    {
      pool.emplace_back([&, w]() {
        work(w);
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        finished.notify_all();
      });
    }
    if (poll)
    {
      const auto interval = std::chrono::duration<double>(pollSeconds);
      std::unique_lock<std::mutex> lock(mutex);
      while (!finished.wait_for(lock, interval, [&]() { return running == 0; }))
      {
        lock.unlock();
        poll();
        lock.lock();
      }
    }
    for (std::thread& th : pool)
    {
      th.join();
    }
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

} // namespace polycube
