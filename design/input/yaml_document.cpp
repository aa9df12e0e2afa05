#include "input/yaml_document.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "input/config_error.hpp"
#include "input/input_limits.hpp"

namespace truckopt {

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": malformed YAML: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  return parse_yaml(read_input_file(path), path);
}

void apply_override(YAML::Node& root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  // Walk the existing tree: the key must already be there (every parameter of a case is
  // spelled out), so a typo is caught here rather than silently added.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next || !next.IsMap())
      throw ConfigError(source + ": --set '" + key + "': no section '" + parts[i] + "'");
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  if (!parent[parts.back()])
    throw ConfigError(source + ": --set '" + key + "': unknown key");
  parent[parts.back()] = value;
}

}  // namespace truckopt
