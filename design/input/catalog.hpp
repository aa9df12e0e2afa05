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

}  // namespace truckopt
