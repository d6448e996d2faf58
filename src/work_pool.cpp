#include "work_pool.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace gaitcycle::detail {

void run_work_items(long count, int threads, const std::function<bool()>& should_stop,
                    const std::function<void(long)>& work) {
  // A basin point costs 20 us (a first-step fall) to 1 ms (30 steps): chunks of 8 touch
  // the shared counter rarely, and the last chunk leaves a thread idle for well under 10 ms.
  constexpr long kChunk = 8;
  std::atomic<long> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto stopped = [&] {
    return failed.load(std::memory_order_relaxed) ||
           (should_stop && should_stop());
  };
  auto worker = [&] {
    try {
      while (!stopped()) {
        const long begin = next.fetch_add(kChunk, std::memory_order_relaxed);
        if (begin >= count) return;
        const long end = std::min(count, begin + kChunk);
        for (long i = begin; i < end && !stopped(); ++i) work(i);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  const int helpers = static_cast<int>(std::min<long>(std::max(threads, 1), std::max(count, 1L))) - 1;
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (int t = 0; t < helpers; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gaitcycle::detail
