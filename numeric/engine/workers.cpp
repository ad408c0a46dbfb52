#include "numeric/engine/workers.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace ppfxt::numeric {

unsigned worker_count(unsigned requested, std::uint64_t tasks) {
  unsigned threads = requested ? requested : std::thread::hardware_concurrency();
  threads = std::max(1u, threads);
  if (tasks < threads) threads = static_cast<unsigned>(std::max<std::uint64_t>(1, tasks));
  return threads;
}

void run_tasks(unsigned threads, std::uint64_t tasks,
               const std::function<void(std::uint64_t)>& task) {
  if (threads == 0) throw std::logic_error("run_tasks: threads must be >= 1");
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::uint64_t error_task = std::numeric_limits<std::uint64_t>::max();
  auto worker = [&] {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::uint64_t k = next.fetch_add(1);
      if (k >= tasks) return;
      try {
        task(k);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (k < error_task) {
          error_task = k;
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  const std::uint64_t used = std::min<std::uint64_t>(threads, tasks);
  for (std::uint64_t t = 1; t < used; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ppfxt::numeric
