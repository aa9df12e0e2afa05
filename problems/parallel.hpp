// The one worker pool of the evaluation engine: body(i) for i in [0, count) on up to
// usable_threads(threads) threads (the caller's among them), each index taken once, in no
// fixed order.
// The first exception stops the remaining work and is rethrown once every worker is done.
#pragma once

#include <cstddef>
#include <functional>

namespace truckopt {

void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

// The threads worth starting of `threads` asked: no more than the cores this process may
// run on (its CPU affinity; a cgroup's CPU quota, docker's --cpus, is not counted), at
// least 1. More would only take turns on those cores and hold more designs in flight at a
// batch's end: Open MPI's mpirun binds each of two ranks to a core, and two threads a rank
// made the committed front 3 % slower on two ranks than one thread a rank, with the same
// front (bench/README.md, tenth pass).
int usable_threads(int threads);

}  // namespace truckopt
