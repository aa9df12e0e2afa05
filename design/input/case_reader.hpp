// A case file to a CurveEntryCase: every key converted to SI and checked against its
// dimension and domain (case_schema.hpp), the speed and the curve's superelevation and
// cant deficiency made consistent (model/track.hpp), the contact table built
// (contact_source.hpp). Bad input throws ConfigError with the file, line, key and what was
// expected; the CLI turns it into exit code 2.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "input/case.hpp"
#include "input/config_error.hpp"
#include "input/contact_source.hpp"
#include "input/yaml_document.hpp"

namespace truckopt {

// Reads a case document. `source` names it in messages; its relative paths start in
// case_directory(source) (case_source.hpp), or in `directory`. A command that reads many
// cases passes one `cache` to all of them (contact_source.hpp); without one, the contact
// table is built afresh.
CurveEntryCase read_case(const YAML::Node& root, const std::string& source, ContactTableCache* cache = nullptr);
CurveEntryCase read_case_in(const YAML::Node& root, const std::string& source, const std::string& directory,
                            ContactTableCache* cache = nullptr);

// A case from the command line: FILE, a catalog name or empty (the embedded baseline), with
// --set overrides, whose paths are relative to the working directory.
CurveEntryCase read_case_from_cli(const std::string& file, const std::vector<std::string>& overrides);
// A case's name with what overrides changed said beside it ("radial truck ... (with
// track.degree_of_curve=3 deg)"): the name describes the case as written, so no title
// claims what was not run.
std::string name_with_overrides(const std::string& name, const std::vector<std::string>& overrides);

}  // namespace truckopt
