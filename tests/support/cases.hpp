// Test fixtures for design tests: catalog cases read through the case reader. Tests of the
// model, objectives and problems use the plain C++ builders of support/thesis_cars.hpp.
#pragma once

#include <string>
#include <vector>

#include "input/catalog.hpp"
#include "input/case_reader.hpp"

namespace truckopt::testing {

// A catalog case with `key=value` overrides applied.
inline CurveEntryCase catalog_case(const std::string& name,
                                   const std::vector<std::string>& overrides = {}) {
  YAML::Node root = parse_yaml(catalog_yaml(name), name);
  for (const std::string& o : overrides) apply_override(root, o, name);
  // The catalog's tables are built once for the whole test program (the worn case's
  // profiles take a while to solve).
  static ContactTableCache contacts;
  return read_case(root, name, &contacts);
}

}  // namespace truckopt::testing
