#include "output/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace truckopt {
namespace {

// The holder's pid is kept in an extended attribute of the lock file where the file
// system has user attributes (ext4, xfs, btrfs; tmpfs from Linux 6.6), else as the file's
// content. Content makes the
// release dearer: the last close of an unlinked file that holds data evicts its inode with
// journal work, 0.15-0.55 ms of every run on ext4 (an attribute: 6 us; bench/README.md,
// eighth pass).
constexpr const char* kPidAttribute = "user.truckopt.pid";

void record_holder(int fd) {
  const std::string pid = std::to_string(::getpid());
  if (::fsetxattr(fd, kPidAttribute, pid.data(), pid.size(), 0) == 0) return;
  ::fremovexattr(fd, kPidAttribute);  // a killed holder's, which would be read first
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    // The pid is only for the message; the lock holds without it.
  }
}

// The pid the holder recorded, or "unknown" when it has not recorded it yet.
std::string holder(int fd) {
  char buf[32] = {};
  ssize_t n = ::fgetxattr(fd, kPidAttribute, buf, sizeof buf - 1);
  if (n <= 0) n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos ? "unknown" : pid;
}

}  // namespace

RunFolderLock::RunFolderLock(const std::string& folder) : file_(folder + "/" + kRunLockFile) {
  // A holder removes the file as it releases the lock, so a lock won on a file no longer
  // at the path (a process that opened it just before) guards nothing: retry on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);  // not inherited by gnuplot
    if (fd < 0) throw std::runtime_error(file_ + ": cannot create the run folder's lock: " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = holder(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) throw std::runtime_error(folder + " is in use by another truckopt run (pid " + pid + ")");
      throw std::runtime_error(file_ + ": cannot lock the run folder: " + std::strerror(err));
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      record_holder(fd);
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error(file_ + ": cannot lock the run folder (its lock file keeps changing)");
}

RunFolderLock::~RunFolderLock() {
  ::unlink(file_.c_str());  // before the release: see the constructor
  ::close(fd_);
}

}  // namespace truckopt
