// An advisory lock on a run folder, so that two truckopt processes never write one folder
// (two resumes of the same optimisation would both append to its evaluations.db and
// overwrite each other's summary). flock(2) on DIR/.truckopt.lock, held while the object
// lives: the kernel releases it when the process dies, however it dies (kill -9 included),
// so a killed run never leaves its folder locked. The file records the holder's pid, for the
// message; it is removed when the lock is released normally.
#pragma once

#include <string>

namespace truckopt {

inline constexpr const char* kRunLockFile = ".truckopt.lock";

class RunFolderLock {
 public:
  // Takes the lock on `folder` (which exists) without waiting; throws std::runtime_error
  // "FOLDER is in use by another truckopt run (pid N)" when another process holds it.
  explicit RunFolderLock(const std::string& folder);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  std::string file_;
  int fd_ = -1;
};

}  // namespace truckopt
