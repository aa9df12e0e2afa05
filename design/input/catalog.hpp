// The vehicle cases compiled into the binary from design/catalog/*.yaml.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

struct CatalogEntry {
  const char* name;  // file stem, e.g. "baseline"
  const char* yaml;  // the file's text
};

const std::vector<CatalogEntry>& catalog();
// The entry's text; throws std::out_of_range for an unknown name.
const char* catalog_yaml(const std::string& name);
// The entry's one-line description: its `name:` ("radial truck, 2.5 degree curve entry").
std::string catalog_description(const std::string& name);
// design/catalog in the source tree the binary was built from: a catalog entry's relative
// paths (the worn pair's profiles_dir) start there, as they would for the file itself.
const char* catalog_directory();

}  // namespace truckopt
