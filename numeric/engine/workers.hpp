// The worker threads of every parallel job of ppfxt (sampled claims, the Section IV runner): one
// policy for how many threads run, and one pool that hands out tasks.
//
// worker_count(requested, tasks): `requested` threads (0 = the hardware concurrency), at least 1
// and never more than there are tasks.
// run_tasks(threads, tasks, task): calls task(k) once for every k < tasks on up to `threads`
// threads (the caller's thread is one of them); a free thread takes the next task in index order.
// If tasks throw, no new task starts and the exception of the lowest-numbered failing task is
// rethrown on the calling thread once every thread has stopped. What a task computes must not
// depend on which thread runs it (the callers give each task its own output slot).
#pragma once

#include <cstdint>
#include <functional>

namespace ppfxt::numeric {

/// Threads a job of `tasks` independent tasks runs on, for a request of `requested` threads
/// (RunContext::threads, --threads; 0 = std::thread::hardware_concurrency()). Always >= 1.
unsigned worker_count(unsigned requested, std::uint64_t tasks);

/// Runs task(0) .. task(tasks - 1) on `threads` threads (see the file comment). threads >= 1.
void run_tasks(unsigned threads, std::uint64_t tasks,
               const std::function<void(std::uint64_t)>& task);

}  // namespace ppfxt::numeric
