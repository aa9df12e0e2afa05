#include "output/run_directory.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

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
  const std::string final_name = file(name);
  const std::string tmp = final_name + ".part";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(tmp + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), final_name.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(final_name + ": cannot rename into place");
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
