// One parallel loop for the library (the search's evaluations, the report's workspace
// maps), with progress and cancellation injected by the caller: the library never prints.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace springopt {

/// Progress of a task: called with the task's name (e.g. "designs"), the items done so far
/// and the items in all. Calls are serialised (never two at once), `done` grows by one from
/// call to call and ends at `total`; the callee may be slow but must not throw. Drawing it
/// (a bar, a line per 10 %) is the caller's business: the CLI draws it (src/cli/progress.cpp).
using ProgressFn = std::function<void(const std::string& task, std::size_t done, std::size_t total)>;

/// Thrown by parallel_for (and so by run_search and evaluate_designs) when the cancel hook
/// returned true.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

/// The number of threads for `work` items: `requested` (0 or less: all cores), at least 1
/// and at most max(work, 1).
int thread_count(int requested, std::size_t work);

/// Runs body(i) for every i in [0, n) on thread_count(threads, n) threads, the calling
/// thread one of them. Each i is run exactly once unless the loop stops early; the order in
/// which items run is unspecified, so body(i) must write only what belongs to item i for the
/// result to be the same for any thread count. `cancel` (empty: never) is polled before each
/// item, on every thread; when it returns true the loop throws Cancelled. The first exception
/// thrown by body (or Cancelled) stops the items not yet started and is rethrown, as it was,
/// after every thread has finished. `progress(done, total)` (empty: none) is called after
/// each finished item, serialised.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body,
                  const std::function<void(std::size_t done, std::size_t total)>& progress = {},
                  const std::function<bool()>& cancel = {});

}  // namespace springopt
