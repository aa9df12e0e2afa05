// Where a case comes from, and what its paths are relative to. A case is a catalog entry
// (by name: baseline, worn, ...) or a YAML file; every path in it (a contact table `file`,
// `profiles_dir`, an irregularity's `file`) is relative to the file that holds it, and a
// catalog entry's to design/catalog, where it was written. A path given on the command
// line (--set contact.profiles_dir=...) is relative to the working directory, and one a
// study's `set:` gives to the study file, since that is where each was typed.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace truckopt {

// A bare name (no '/', no extension) of a catalog entry: "./worn" reads a file named worn.
bool is_catalog_name(const std::string& name);
// The case document `name` names: a catalog entry or a YAML file. A relative file name is
// taken in `relative_to` (a study's folder), or the working directory when that is empty;
// the source it returns (in messages, and for case_directory) is the joined path.
struct CaseDocument {
  YAML::Node root;
  std::string source;
};
CaseDocument load_case_document(const std::string& name, const std::string& relative_to = "");
// The folder a case's relative paths start from: design/catalog for a catalog entry (and
// the embedded baseline), the folder of a file's path, "" (the working directory) for a
// bare file name.
std::string case_directory(const std::string& source);
// `path` in `dir`: unchanged when absolute or empty, or when `dir` is empty.
std::string resolve_path(const std::string& dir, const std::string& path);
// `path` as a relative path from `dir` (both as the working directory sees them), so a
// written case runs from wherever its folder is moved with its data beside it.
std::string path_from(const std::string& dir, const std::string& path);
// After an override of `key` took a value given relative to `dir`: its paths (the key's own,
// or the `file`s of a whole track.irregularities list) made absolute, so that they no
// longer depend on the case file's folder.
void anchor_override_paths(YAML::Node& root, const std::string& key, const std::string& dir);
// A case document written into `to_dir` (best.yaml, calibrated.yaml) from one read in
// `from_dir`: its paths rewritten to lead to the same files from the new folder.
void move_case_paths(YAML::Node& root, const std::string& from_dir, const std::string& to_dir);
// A catalog entry's text as `truckopt catalog NAME` prints it: its relative paths made
// absolute (comments and layout kept), so the copy runs from any folder.
std::string catalog_text_to_copy(const std::string& name);

}  // namespace truckopt
