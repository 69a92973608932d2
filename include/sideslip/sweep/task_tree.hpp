#pragma once
// A work-conserving thread pool for a two-level task tree: root tasks (a sweep's truths: file reads and
// simulations) and, under each root, dependent tasks that need its result (the scenario summaries and
// runs on that truth). Roots are started first, in the given order (longest first keeps one long root
// from running alone at the end); a root's dependents become ready the moment it finishes, so no thread
// waits for a slow root while other work is ready. Results must be stored by index by the callers: the
// schedule changes the order of execution, never a result.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace sideslip {

struct TaskTree {
  std::vector<std::size_t> root_order;               // root ids in the order to start them
  std::vector<std::vector<std::size_t>> dependents;  // dependents[root id]: dependent ids, in order
  std::size_t dependent_count = 0;                   // dependent ids are 0 .. dependent_count − 1
};

// Calls run_root(root) for every root and run_dependent(d) for every dependent of a root that succeeded,
// on `jobs` threads (≥ 1). When tasks throw, the exception of the lowest key is rethrown after all work
// has ended (key of root i = i, of dependent d = roots + d), whatever the thread timing; the dependents
// of a root that threw are skipped.
template <typename RootFn, typename DependentFn>
void run_task_tree(const TaskTree& tree, std::size_t jobs, RootFn&& run_root, DependentFn&& run_dependent) {
  const std::size_t roots = tree.dependents.size();
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next_root = 0;  // position in root_order of the next root to start
  std::size_t roots_running = 0;
  std::deque<std::size_t> ready;  // dependents whose root has finished
  std::size_t error_key = static_cast<std::size_t>(-1);
  std::exception_ptr error;
  const auto fail = [&](std::size_t key) {  // called with the lock held
    if (key < error_key) {
      error_key = key;
      error = std::current_exception();
    }
  };

  auto worker = [&] {
    std::unique_lock lock(mutex);
    for (;;) {
      if (next_root < tree.root_order.size()) {
        const std::size_t root = tree.root_order[next_root++];
        ++roots_running;
        lock.unlock();
        bool ok = true;
        try {
          run_root(root);
        } catch (...) {
          ok = false;
          lock.lock();
          fail(root);
          lock.unlock();
        }
        lock.lock();
        --roots_running;
        if (ok) ready.insert(ready.end(), tree.dependents[root].begin(), tree.dependents[root].end());
        changed.notify_all();
      } else if (!ready.empty()) {
        const std::size_t d = ready.front();
        ready.pop_front();
        lock.unlock();
        try {
          run_dependent(d);
        } catch (...) {
          lock.lock();
          fail(roots + d);
          lock.unlock();
        }
        lock.lock();
      } else if (roots_running > 0) {
        changed.wait(lock);  // a root that is still running will make dependents ready
      } else {
        return;
      }
    }
  };

  const std::size_t threads =
      std::max<std::size_t>(1, std::min(jobs, tree.root_order.size() + tree.dependent_count));
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    try {
      for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    } catch (const std::system_error&) {
      // A thread the system cannot start (the process limit, ulimit -u): the ones started do the work
      // (results are stored by index, so they are the same), or this thread alone when none started.
      if (pool.empty()) worker();
    }
  }  // jthreads join here
  if (error) std::rethrow_exception(error);
}

}  // namespace sideslip
