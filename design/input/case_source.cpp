#include "input/case_source.hpp"

#include <filesystem>
#include <regex>
#include <sstream>

#include "input/catalog.hpp"
#include "input/config_error.hpp"
#include "input/key_suggestion.hpp"
#include "input/yaml_document.hpp"

namespace truckopt {

namespace fs = std::filesystem;

namespace {

const char* const kEmbeddedBaseline = "<embedded baseline>";  // case_reader.cpp's source

// The keys whose value is a path relative to the case file. contact.wheel and contact.rail
// are not among them: they are relative to profiles_dir (itself one of these), so that
// --set contact.wheel=other.prw picks another file of the same folder.
bool is_path_key(const std::string& key) { return key == "contact.file" || key == "contact.profiles_dir"; }

// Each path of `root` (the path keys, and the irregularities' files), rewritten by `f`.
template <class Rewrite>
void rewrite_paths(YAML::Node& root, Rewrite f) {
  if (!root.IsMap()) return;
  if (YAML::Node contact = root["contact"]; contact && contact.IsMap()) {
    for (const char* k : {"file", "profiles_dir"})
      if (contact[k] && contact[k].IsScalar()) contact[k] = f(contact[k].Scalar());
    // Profiles without a profiles_dir are in the case file's folder: say so, so that the
    // wheel and rail still are found from another folder.
    const YAML::Node type = contact["type"];
    if (type && type.IsScalar() && type.Scalar() == "profiles" && !contact["profiles_dir"])
      contact["profiles_dir"] = f("");
  }
  if (YAML::Node track = root["track"]; track && track.IsMap())
    if (YAML::Node list = track["irregularities"]; list && list.IsSequence())
      for (YAML::Node item : list)
        if (item.IsMap() && item["file"] && item["file"].IsScalar()) item["file"] = f(item["file"].Scalar());
}

std::string absolute_in(const std::string& dir, const std::string& path) {
  return fs::absolute(fs::path(resolve_path(dir, path.empty() ? "." : path))).lexically_normal().string();
}

}  // namespace

bool is_catalog_name(const std::string& name) {
  if (name.find('/') != std::string::npos || name.find('.') != std::string::npos) return false;
  for (const CatalogEntry& e : catalog())
    if (name == e.name) return true;
  return false;
}

CaseDocument load_case_document(const std::string& name, const std::string& relative_to) {
  if (is_catalog_name(name)) return {parse_catalog_yaml(catalog_yaml(name), name), name};
  const std::string path = resolve_path(relative_to, name);
  if (!fs::exists(path)) {
    // A mistyped catalog name is the likelier slip than a missing file.
    std::vector<std::string> names;
    for (const CatalogEntry& e : catalog()) names.push_back(e.name);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError("no case file '" + path + "' and no catalog case '" + name + "' (the catalog: " + list + ")" +
                      did_you_mean(name, names));
  }
  return {load_yaml_file(path), path};
}

std::string case_directory(const std::string& source) {
  if (source == kEmbeddedBaseline || is_catalog_name(source)) return catalog_directory();
  return fs::path(source).parent_path().string();
}

std::string resolve_path(const std::string& dir, const std::string& path) {
  if (path.empty() || dir.empty() || fs::path(path).is_absolute()) return path;
  fs::path joined = (fs::path(dir) / path).lexically_normal();
  if (joined.has_parent_path() && joined.filename().empty()) joined = joined.parent_path();  // "dir/." is "dir/"
  return joined.string();
}

std::string path_from(const std::string& dir, const std::string& path) {
  if (path.empty()) return path;
  const fs::path from = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir)).lexically_normal();
  const fs::path to = fs::absolute(path).lexically_normal();
  // Absolute when the two share no folder below the root (/tmp/run and /work/shared): a
  // path climbing to the root moves with nothing.
  const auto top = [](const fs::path& p) { return std::next(p.begin()) == p.end() ? fs::path() : *std::next(p.begin()); };
  if (top(from) != top(to)) return to.string();
  const fs::path rel = to.lexically_relative(from);
  return rel.empty() ? to.string() : rel.string();
}

void anchor_override_paths(YAML::Node& root, const std::string& key, const std::string& dir) {
  const auto dot = key.find('.');
  if (is_path_key(key)) {
    YAML::Node n = root[key.substr(0, dot)][key.substr(dot + 1)];
    if (n.IsScalar() && !n.Scalar().empty()) n = absolute_in(dir, n.Scalar());
  } else if (key == "track.irregularities") {
    YAML::Node list = root["track"]["irregularities"];
    if (list.IsSequence())
      for (YAML::Node item : list)
        if (item.IsMap() && item["file"] && item["file"].IsScalar())
          item["file"] = absolute_in(dir, item["file"].Scalar());
  }
}

void move_case_paths(YAML::Node& root, const std::string& from_dir, const std::string& to_dir) {
  rewrite_paths(root, [&](const std::string& p) { return path_from(to_dir, absolute_in(from_dir, p)); });
}

std::string catalog_text_to_copy(const std::string& name) {
  // Line by line, so that the entry's comments (its sources and decisions) stay.
  static const std::regex path_line(R"(^(\s*(?:profiles_dir|file):\s*)(["']?)([^"'#\s]+)\2(.*)$)");
  std::istringstream in(catalog_yaml(name));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, path_line) && !fs::path(m[3].str()).is_absolute())
      line = m[1].str() + "\"" + absolute_in(catalog_directory(), m[3].str()) + "\"" + m[4].str();
    out += line + "\n";
  }
  return out;
}

}  // namespace truckopt
