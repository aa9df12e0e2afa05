// The one worker pool of the evaluation engine: body(i) for i in [0, count) on up to
// `threads` threads (the caller's among them), each index taken once, in no fixed order.
// The first exception stops the remaining work and is rethrown once every worker is done.
#pragma once

#include <cstddef>
#include <functional>

namespace truckopt {

void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace truckopt
