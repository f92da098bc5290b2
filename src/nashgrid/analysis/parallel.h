// A small fixed pool of worker threads for loops whose iterations are independent: the
// caller's thread takes part, chunks are handed out through an atomic counter, and run()
// returns when every chunk is done. Whatever the number of threads, every iteration runs
// exactly once, so a loop whose iterations write disjoint data and whose reductions are
// order-free (max, xor, or combined in chunk order) gives the same bits for any N.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace nashgrid {

// The number of threads "--threads 0" means: the machine's cores (at least 1).
int default_thread_count();

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 1: everything runs on the caller's thread
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(begin, end, worker) over [0, count) in chunks of `chunk`; worker in [0, size()).
  // The first exception thrown by fn is rethrown here (the remaining chunks are skipped).
  void run(std::size_t count, std::size_t chunk,
           const std::function<void(std::size_t, std::size_t, int)>& fn);

 private:
  void work(int worker);
  void drain(int worker);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t, int)>* job_ = nullptr;
  std::size_t count_ = 0, chunk_ = 1;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
  std::uint64_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
};

}  // namespace nashgrid
