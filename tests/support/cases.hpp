// Test fixtures: catalog cases and simple contact tables.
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

// Cylindrical wheels on flat rails: radius r0, zero contact angles and roll everywhere,
// so the rails exert no lateral force but creep.
inline ContactTableData cylindrical_table(double r0) {
  ContactTableData d;
  for (int i = -100; i <= 100; ++i) {
    d.y.push_back(0.01 * i);  // +-1 m: free bodies may drift far
    d.r_left.push_back(r0);
    d.r_right.push_back(r0);
    d.delta_left.push_back(0.0);
    d.delta_right.push_back(0.0);
    d.roll.push_back(0.0);
  }
  d.source = "cylindrical";
  return d;
}

}  // namespace truckopt::testing
