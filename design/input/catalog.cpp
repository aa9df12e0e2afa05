#include "input/catalog.hpp"

#include "input/yaml_document.hpp"

namespace truckopt {

std::string catalog_description(const std::string& name) {
  const YAML::Node doc = parse_catalog_yaml(catalog_yaml(name), name);
  return doc["name"] && doc["name"].IsScalar() ? doc["name"].Scalar() : "";
}

}  // namespace truckopt
