// numeric/engine/workers.hpp: the thread policy and the task pool of every parallel job.
#include "numeric/engine/workers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace ppfxt::numeric {
namespace {

TEST(Workers, ThreadCountPolicy) {
  EXPECT_EQ(worker_count(0, 1'000'000), std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(worker_count(4, 1'000), 4u);
  EXPECT_EQ(worker_count(4, 2), 2u);  // never more threads than tasks
  EXPECT_EQ(worker_count(3, 0), 1u);
}

TEST(Workers, EveryTaskRunsExactlyOnce) {
  for (unsigned threads : {1u, 2u, 5u}) {
    std::vector<std::atomic<int>> runs(1000);
    run_tasks(threads, runs.size(), [&](std::uint64_t k) { ++runs[k]; });
    for (const auto& r : runs) ASSERT_EQ(r.load(), 1) << threads << " threads";
  }
  run_tasks(3, 0, [](std::uint64_t) { FAIL() << "no task to run"; });
}

TEST(Workers, TheLowestFailingTaskIsRethrown) {
  for (unsigned threads : {1u, 2u, 4u}) {
    try {
      run_tasks(threads, 100, [](std::uint64_t k) {
        if (k == 3 || k == 7) throw std::runtime_error("task " + std::to_string(k));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 3") << threads << " threads";
    }
  }
  EXPECT_THROW(run_tasks(0, 1, [](std::uint64_t) {}), std::logic_error);
}

}  // namespace
}  // namespace ppfxt::numeric
