#include "input/yaml_document.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "input/case_schema.hpp"
#include "input/config_error.hpp"
#include "input/key_suggestion.hpp"
#include "input/input_limits.hpp"

namespace truckopt {

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  check_text(text, source);
  try {
    // One document: a second (after '---') would be ignored silently.
    std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1) {
      const YAML::Mark m = documents[1].Mark();
      throw ConfigError(source + (m.line < 0 ? "" : ":" + std::to_string(m.line + 1)) +
                        ": a second YAML document (after '---'); expected one document per file");
    }
    return documents.empty() ? YAML::Node() : documents.front();
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": malformed YAML: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  return parse_yaml(read_input_file(path, kMaxYamlFileBytes, "a YAML file"), path);
}

void apply_override(YAML::Node& root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  // Walk the tree: a key the case documents may be added (an optional key the case
  // omits); any other must already be there, so a typo is caught rather than added.
  const std::vector<std::string>& documented = documented_case_paths();
  const bool is_documented = std::find(documented.begin(), documented.end(), key) != documented.end();
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next && is_documented) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    if (!next || !next.IsMap())
      throw ConfigError(source + ": --set '" + key + "': no section '" + parts[i] + "'");
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  if (!parent[parts.back()] && !is_documented) {
    // Suggest among the keys documented for this section and those the document has.
    const std::string prefix = key.substr(0, key.size() - parts.back().size());
    std::vector<std::string> known;
    for (const std::string& d : documented)
      if (d.compare(0, prefix.size(), prefix) == 0 && d.find('.', prefix.size()) == std::string::npos)
        known.push_back(d.substr(prefix.size()));
    if (parent.IsMap())
      for (const auto& kv : parent)
        if (kv.first.IsScalar()) known.push_back(kv.first.Scalar());
    throw ConfigError(source + ": --set '" + key + "': unknown key" + did_you_mean(parts.back(), known));
  }
  // The key set explicitly wins over a present key it contradicts.
  for (const std::string& d : keys_displaced_by(key, root)) {
    const auto dot = d.find('.');
    root[d.substr(0, dot)].remove(d.substr(dot + 1));
  }
  parent[parts.back()] = value;
}

}  // namespace truckopt
