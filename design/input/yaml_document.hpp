// YAML documents of user input (cases, studies, sweeps, calibrations): parsed with errors
// naming source, line and column (ConfigError), and `--set dotted.key=value` overrides that
// may only replace keys the document already has.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace truckopt {

// `source` names the text in messages (a file path, or "<embedded baseline>").
YAML::Node parse_yaml(const std::string& text, const std::string& source);
YAML::Node load_yaml_file(const std::string& path);
// Only for the embedded catalog's text (design/catalog, one document each, which its test
// checks with parse_yaml), never a user's: parsed once, without parse_yaml's checks of the
// text and its count of documents (half of its 1.2 ms for the baseline).
YAML::Node parse_catalog_yaml(const std::string& text, const std::string& source);
// Applies "dotted.key=value" to `root`; the key must exist (a typo is not silently added).
void apply_override(YAML::Node& root, const std::string& assignment, const std::string& source);

}  // namespace truckopt
