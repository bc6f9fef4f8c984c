#pragma once
// A minimal parallel loop: runs body(i) for i in [0, n) on up to `threads` threads (0: one per
// hardware thread). Each index runs exactly once; callers write results into per-index slots and
// combine them in index order, so results do not depend on the thread count. The first
// exception thrown by a body stops the remaining work and is rethrown.
#include <cstddef>
#include <functional>

namespace navtune {

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace navtune
