// The worker pool (problems/parallel.hpp): no more threads than the cores it may run on.
#include "parallel.hpp"

#include <gtest/gtest.h>

#include <sched.h>

#include <mutex>
#include <set>
#include <thread>

namespace truckopt {
namespace {

int allowed_cores() {
  cpu_set_t allowed;
  EXPECT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  return CPU_COUNT(&allowed);
}

// Places the calling thread on the first of its cores; returns the cores it had.
cpu_set_t pin_to_one_core() {
  cpu_set_t allowed, one;
  EXPECT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  CPU_ZERO(&one);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &allowed)) {
      CPU_SET(cpu, &one);
      break;
    }
  EXPECT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  return allowed;
}

TEST(UsableThreads, AreTheThreadsAskedUpToTheCoresAllowed) {
  const int cores = allowed_cores();
  EXPECT_EQ(usable_threads(1), 1);
  EXPECT_EQ(usable_threads(0), 1);
  EXPECT_EQ(usable_threads(cores), cores);
  EXPECT_EQ(usable_threads(cores + 7), cores);
}

// As under mpirun, which binds each of two ranks to a core: one thread, the caller's. The
// process's cores are its main thread's (this test's), pinned here and given back.
TEST(UsableThreads, OnOneCoreThePoolRunsOnTheCallersThreadAlone) {
  const cpu_set_t allowed = pin_to_one_core();
  const int usable = usable_threads(4);
  std::mutex m;
  std::set<std::thread::id> ran_on;
  int runs = 0;
  parallel_for(20, 4, [&](std::size_t) {
    const std::lock_guard<std::mutex> lock(m);
    ran_on.insert(std::this_thread::get_id());
    ++runs;
  });
  ASSERT_EQ(sched_setaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_EQ(usable, 1);
  EXPECT_EQ(runs, 20);
  EXPECT_EQ(ran_on, std::set<std::thread::id>{std::this_thread::get_id()});
}

// A thread placed on one core (a SideThread) still runs the process's threads.
TEST(UsableThreads, AreTheProcesssNotThoseOfAThreadPlacedOnOneCore) {
  const int process = usable_threads(1000);
  std::thread placed([&] {
    pin_to_one_core();  // this thread only
    EXPECT_EQ(usable_threads(1000), process);
  });
  placed.join();
}

}  // namespace
}  // namespace truckopt
