// A run's output folder. Files are written whole or not at all: each goes to a temporary
// name in the same folder and is renamed into place. The folder is locked while the
// RunDirectory (or a copy) lives (run_lock.hpp): a second process is refused.
//
// One rule for reusing a folder, for every command: a folder truckopt made is marked
// (kRunMarkerFile, naming the command) and belongs to truckopt. A new run into it first
// removes every file an earlier run left (figures, CSVs, databases), so that nothing of
// that run is mistaken for this one's, nor embedded in its report; `--resume` keeps them,
// for the same command only. A folder with files truckopt did not make is refused rather
// than cleared.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace truckopt {

class RunFolderLock;

inline constexpr const char* kRunMarkerFile = ".truckopt-run";

enum class FolderUse { fresh, resume };

class RunDirectory {
 public:
  // Creates `path` (and parents); an empty path makes a new folder runs/<time>-<label>
  // (`label` is the command). Throws std::runtime_error "PATH is in use by another truckopt
  // run (pid N)" when another process holds the folder, and ConfigError when the folder
  // has files truckopt did not make, or `resume` meets another command's folder.
  RunDirectory(const std::string& path, const std::string& label, FolderUse use = FolderUse::fresh);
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

// A file of a run written in pieces, put in place under its name by commit(): until then
// it has no name in the folder (O_TMPFILE, where the file system allows it; elsewhere it is
// NAME.part), so that no file of a run is ever under its name half-written, and a process
// killed while writing leaves nothing. One never committed is discarded. Throws
// std::runtime_error naming the file and the reason when it cannot be written.
class PendingFile {
 public:
  explicit PendingFile(std::string path);
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;
  ~PendingFile();

  void append(std::string_view bytes);
  void commit();

 private:
  std::string final_name_, part_name_;
  int fd_ = -1;
  bool unnamed_ = false;  // O_TMPFILE: linked in at commit
};

// The version and git revision this binary was built from.
std::string tool_version();

}  // namespace truckopt
