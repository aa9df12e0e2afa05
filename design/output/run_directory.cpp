#include "output/run_directory.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "output/run_lock.hpp"

#ifndef TRUCKOPT_VERSION
#define TRUCKOPT_VERSION "unknown"
#endif

namespace truckopt {

const char* git_revision();  // design/git_revision.cmake, generated at every build

std::string tool_version() {
  return std::string("truckopt ") + TRUCKOPT_VERSION + " (git " + git_revision() + ")";
}

RunDirectory::RunDirectory(const std::string& path, const std::string& label) {
  namespace fs = std::filesystem;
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
