#pragma once
// Internal: a loop over independent work items on a few std::threads. Items are handed
// out in increasing order, in chunks, from one atomic counter, so that cheap and costly
// items balance and the finished items form a prefix up to the last few chunks.

#include <atomic>
#include <functional>

namespace gaitcycle::detail {

/// Calls work(i) for i in [0, count) on `threads` threads (the caller's among them). Once
/// `should_stop` (if set) returns true no further item is started (items already started
/// finish); the caller
/// records which items it finished. The first exception thrown by `work` stops the others
/// and is rethrown once every thread has ended.
void run_work_items(long count, int threads, const std::function<bool()>& should_stop,
                    const std::function<void(long)>& work);

}  // namespace gaitcycle::detail
