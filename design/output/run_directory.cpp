#include "output/run_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "input/config_error.hpp"
#include "input/input_notes.hpp"
#include "output/run_lock.hpp"

#ifndef TRUCKOPT_VERSION
#define TRUCKOPT_VERSION "unknown"
#endif

namespace truckopt {

const char* git_revision();  // design/git_revision.cmake, generated at every build

std::string tool_version() {
  return std::string("truckopt ") + TRUCKOPT_VERSION + " (git " + git_revision() + ")";
}

namespace {

namespace fs = std::filesystem;

// The command an earlier run of `folder` was, from its marker; "" when there is none.
std::string marked_command(const fs::path& folder) {
  std::ifstream in(folder / kRunMarkerFile);
  std::string command;
  std::getline(in, command);
  return command;
}

// Applies the folder rule of run_directory.hpp to `folder`, which this process has locked.
void claim(const fs::path& folder, const std::string& command, FolderUse use) {
  const std::string earlier = marked_command(folder);
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename() != kRunLockFile && e.path().filename() != kRunMarkerFile) left.push_back(e.path());
  if (use == FolderUse::resume) {
    if (!earlier.empty() && earlier != command)
      throw ConfigError(folder.string() + ": holds a '" + earlier + "' run; --resume continues only a '" +
                        command + "' run (give its folder, or drop --resume to start afresh)");
    return;  // evaluation_db.cpp checks that the study is the same
  }
  if (earlier.empty() && !left.empty())
    throw ConfigError(folder.string() + ": the output folder has files truckopt did not write (" +
                      left.front().filename().string() +
                      "); give a new or empty folder, or one of an earlier truckopt run");
  for (const fs::path& f : left)
    if (!fs::is_directory(fs::symlink_status(f))) fs::remove(f);  // truckopt writes no folders
  std::ofstream(folder / kRunMarkerFile) << command << "\n";
}

}  // namespace

RunDirectory::RunDirectory(const std::string& path, const std::string& label, FolderUse use) {
  if (path.empty()) {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    std::string base = "runs/" + std::string(stamp) + "-" + label;
    path_ = base;
    for (int k = 2; fs::exists(path_); ++k) path_ = base + "-" + std::to_string(k);
  } else {
    path_ = path;
  }
  std::error_code ec;
  fs::create_directories(path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot create output folder: " + ec.message());
  lock_ = std::make_shared<const RunFolderLock>(path_);
  claim(path_, label, use);
  // The inputs are accepted and the run's work is to be kept: what their reading assumed.
  for (const std::string& note : take_input_notes()) std::cerr << "truckopt: note: " << note << "\n";
}

void RunDirectory::write(const std::string& name, const std::string& content) const {
  PendingFile out(file(name));
  out.append(content);
  out.commit();
}

namespace {

std::runtime_error file_error(const std::string& file, const std::string& what, int err) {
  return std::runtime_error(file + ": " + what + ": " + std::strerror(err));
}

}  // namespace

PendingFile::PendingFile(std::string path) : final_name_(std::move(path)), part_name_(final_name_ + ".part") {
  const std::string folder = fs::path(final_name_).parent_path().string();
  fd_ = ::open(folder.empty() ? "." : folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  unnamed_ = fd_ >= 0;
  if (!unnamed_) fd_ = ::open(part_name_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw file_error(part_name_, "cannot write", errno);
}

PendingFile::~PendingFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  if (!unnamed_) ::unlink(part_name_.c_str());
}

void PendingFile::append(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw file_error(final_name_, "write failed", errno);
    if (n == 0) throw file_error(final_name_, "write failed", ENOSPC);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void PendingFile::commit() {
  if (unnamed_) {
    // A name for it, NAME.part (linkat does not replace a file, rename does), through
    // /proc; else by the descriptor itself, which needs CAP_DAC_READ_SEARCH.
    const std::string self = "/proc/self/fd/" + std::to_string(fd_);
    const auto link = [&]() -> int {  // 0, or the reason
      if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, part_name_.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
      if (errno == EEXIST) return EEXIST;
      return ::linkat(fd_, "", AT_FDCWD, part_name_.c_str(), AT_EMPTY_PATH) == 0 ? 0 : errno;
    };
    int err = link();
    if (err == EEXIST && ::unlink(part_name_.c_str()) == 0) err = link();  // a killed writer's NAME.part
    if (err != 0) throw file_error(final_name_, "cannot put in place", err);
    unnamed_ = false;  // from here it is NAME.part: removed if what follows fails
  }
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(part_name_.c_str());
    throw file_error(final_name_, "write failed", err);
  }
  if (std::rename(part_name_.c_str(), final_name_.c_str()) != 0) {
    const int err = errno;
    ::unlink(part_name_.c_str());
    throw file_error(final_name_, "cannot put in place", err);
  }
}

bool RunDirectory::draw(const std::string& script, const std::vector<std::string>& figures) const {
  write("plots.gp", script);
  const std::string cmd = "cd '" + path_ + "' && gnuplot plots.gp 2>gnuplot.log";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "truckopt: figures not drawn (gnuplot failed or missing; see "
              << file("gnuplot.log") << ")\n";
    return false;
  }
  for (const std::string& f : figures) std::rename(file(f + ".part").c_str(), file(f).c_str());
  std::remove(file("gnuplot.log").c_str());
  return true;
}

}  // namespace truckopt
