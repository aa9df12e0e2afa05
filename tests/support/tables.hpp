// Test fixtures: simple contact tables for free-body tests of the model.
#pragma once

#include "contact/contact_table.hpp"

namespace truckopt::testing {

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
