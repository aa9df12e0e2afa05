#include "input/yaml_document.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "input/case_schema.hpp"
#include "input/config_error.hpp"
#include "input/key_suggestion.hpp"
#include "input/input_limits.hpp"

namespace truckopt {

namespace {

// Counts documents and keeps the second's start: yaml-cpp 0.7's LoadAll never ends on some
// malformed text (a line starting ", " yields empty documents without end, 5 GB in 15 s,
// found by fuzz_case_yaml), so documents are counted by the parser, two at most.
struct DocumentCounter : YAML::EventHandler {
  int documents = 0;
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents == 2) second = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// yaml-cpp's complaint at its line and column of `source`.
ConfigError malformed(const std::string& source, const YAML::Exception& e) {
  return ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML: " + e.msg);
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  check_text(text, source);
  try {
    // One document: a second (after '---') would be ignored silently.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    while (counter.documents < 2 && parser.HandleNextDocument(counter)) {
    }
    if (counter.documents > 1) {
      const YAML::Mark& m = counter.second;
      const std::string at = source + (m.line < 0 ? "" : ":" + std::to_string(m.line + 1));
      // A real second document follows a '---' line; without one the parser is lost.
      if (text.rfind("---", 0) == 0 || text.find("\n---") != std::string::npos)
        throw ConfigError(at + ": a second YAML document starts here ('---'); expected one document per file");
      throw ConfigError(at + ": malformed YAML: the text does not read as one document (a stray line, such as "
                             "one starting with ','?)");
    }
    return counter.documents == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw malformed(source, e);
  }
}

YAML::Node parse_catalog_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw malformed(source, e);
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
  // A flow list or mapping ("[{fra_class: 4, seed: 2, length: 600 m}]") is YAML; anything
  // else a scalar, as written.
  const auto first = value.find_first_not_of(" \t");
  if (first != std::string::npos && (value[first] == '[' || value[first] == '{')) {
    try {
      parent[parts.back()] = YAML::Load(value);
      return;
    } catch (const YAML::Exception& e) {
      throw ConfigError(source + ": --set '" + key + "': malformed YAML: " + e.msg);
    }
  }
  parent[parts.back()] = value;
}

}  // namespace truckopt
