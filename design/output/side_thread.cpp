#include "output/side_thread.hpp"

#include <pthread.h>
#include <sched.h>

#include <utility>

namespace truckopt {

namespace {

// A core this process may use other than the calling thread's, or -1.
int another_core() {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return -1;
  const int here = sched_getcpu();
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (cpu != here && CPU_ISSET(cpu, &allowed)) return cpu;
  return -1;
}

}  // namespace

SideThread::SideThread(std::function<void()> work)
    : thread_([this, work = std::move(work)] {
        try {
          work();
        } catch (...) {
          failure_ = std::current_exception();
        }
      }) {
  if (const int cpu = another_core(); cpu >= 0) {
    cpu_set_t there;
    CPU_ZERO(&there);
    CPU_SET(cpu, &there);
    pthread_setaffinity_np(thread_.native_handle(), sizeof there, &there);  // a hint: failure is harmless
  }
}

SideThread::~SideThread() {
  if (thread_.joinable()) thread_.join();
}

void SideThread::join() {
  if (thread_.joinable()) thread_.join();
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

}  // namespace truckopt
