// The run folder's lock (design/output/run_lock.cpp): one process per folder, released
// when its holder ends, however it ends.
#include "output/run_lock.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/xattr.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "output/run_directory.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

std::string refusal(const std::string& folder) {
  try {
    RunFolderLock second(folder);
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

TEST(RunFolderLock, ASecondLockOfAHeldFolderIsRefusedNamingTheHolder) {
  const testing::TempFolder dir;
  const std::string folder = dir.path().string();
  {
    const RunFolderLock first(folder);
    EXPECT_EQ(refusal(folder),
              folder + " is in use by another truckopt run (pid " + std::to_string(::getpid()) + ")");
    // Where the file system keeps user attributes the pid is one, and the file holds no data
    // (whose eviction would cost the release a journal transaction).
    char pid[32];
    if (::getxattr((dir / kRunLockFile).c_str(), "user.truckopt.pid", pid, sizeof pid) > 0) {
      EXPECT_EQ(std::filesystem::file_size(dir / kRunLockFile), 0u);
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / kRunLockFile));  // released and removed
  EXPECT_EQ(refusal(folder), "");
}

TEST(RunFolderLock, AHolderWhosePidIsTheFilesContentIsNamed) {
  // Where the file system has no extended attributes, the holder writes its pid as content.
  const testing::TempFolder dir;
  const std::string folder = dir.path().string();
  const std::string file = (dir / kRunLockFile).string();
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::pwrite(fd, "4242\n", 5, 0), 5);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  EXPECT_EQ(refusal(folder), folder + " is in use by another truckopt run (pid 4242)");
  ::close(fd);
  EXPECT_EQ(refusal(folder), "");
}

TEST(RunFolderLock, ARunDirectoryHoldsItsFolderWhileItLives) {
  const testing::TempFolder dir;
  const std::string folder = (dir / "run").string();
  auto first = std::make_unique<RunDirectory>(folder, "test");
  try {
    RunDirectory second(folder, "test");
    FAIL() << "a second RunDirectory of a held folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(" is in use by another truckopt run (pid "), std::string::npos) << e.what();
  }
  first.reset();
  EXPECT_NO_THROW(RunDirectory(folder, "test"));
}

TEST(RunFolderLock, AKilledHoldersLockIsReleasedByTheKernel) {
  const testing::TempFolder dir;
  const std::string folder = dir.path().string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const RunFolderLock held(folder);
    ::kill(::getpid(), SIGKILL);  // dies holding it, its file left behind
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(std::filesystem::exists(dir / kRunLockFile));
  EXPECT_EQ(refusal(folder), "");
}

}  // namespace
}  // namespace truckopt
