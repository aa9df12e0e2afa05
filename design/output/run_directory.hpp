// A run's output folder. Files are written whole or not at all: each goes to a temporary
// name in the same folder and is renamed into place. The folder is locked while the
// RunDirectory (or a copy) lives (run_lock.hpp): a second process is refused.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace truckopt {

class RunFolderLock;

class RunDirectory {
 public:
  // Creates `path` (and parents); an empty path makes a new folder runs/<time>-<label>.
  // Throws std::runtime_error "PATH is in use by another truckopt run (pid N)" when
  // another process holds the folder.
  RunDirectory(const std::string& path, const std::string& label);
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `content` to path()/name atomically.
  void write(const std::string& name, const std::string& content) const;
  // Runs a gnuplot `script` (saved as plots.gp) that writes each of `figures` as
  // "<figure>.part", then renames them into place. Figures are a convenience: returns
  // false, saying why on stderr, if gnuplot is missing or fails.
  bool draw(const std::string& script, const std::vector<std::string>& figures) const;

 private:
  std::string path_;
  std::shared_ptr<const RunFolderLock> lock_;
};

// The version and git revision this binary was built from.
std::string tool_version();

}  // namespace truckopt
