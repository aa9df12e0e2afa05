// Work on a second thread, placed on another core than the calling thread's.
//
// Left to itself the scheduler of the 2-core VM the benchmarks run on kept a new thread on
// its parent's core for milliseconds: two 5 ms tasks took 10 ms side by side, 5.3 ms with the
// second thread placed (bench/README.md, seventh pass). Placing costs nothing where the
// process may use one core only (it is then not placed) and is undone with the thread.
#pragma once

#include <exception>
#include <functional>
#include <thread>

namespace truckopt {

class SideThread {
 public:
  explicit SideThread(std::function<void()> work);
  SideThread(const SideThread&) = delete;
  SideThread& operator=(const SideThread&) = delete;
  ~SideThread();  // waits for the work (and drops its exception: call join to see it)

  // Waits for the work; rethrows what it threw.
  void join();

 private:
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace truckopt
