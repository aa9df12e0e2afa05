// Tests of design/input/case_writer.cpp: a case written as resolved YAML reads back to the
// same case (the reader and the writer walk one schema).
#include "input/case_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "input/catalog.hpp"
#include "input/case_reader.hpp"
#include "input/case_schema.hpp"
#include "support/cases.hpp"

namespace truckopt {
namespace {

// Equal to the 10 significant digits the writer keeps.
void expect_close(double a, double b, const std::string& what) {
  EXPECT_NEAR(a, b, 1e-9 * std::abs(a)) << what;
}

TEST(CaseWriter, EveryCatalogCaseReadsBackToItself) {
  for (const CatalogEntry& entry : catalog()) {
    const CurveEntryCase a = testing::catalog_case(entry.name);
    const std::string written = resolved_yaml(a);
    ContactTableCache contacts;
    const CurveEntryCase b = read_case(parse_yaml(written, "resolved"), "resolved", &contacts);
    // Written again, the file is the same: nothing is lost or changed on the way.
    EXPECT_EQ(resolved_yaml(b), written) << entry.name;
    for (const VehicleParameter& p : vehicle_parameters())
      expect_close(p.get(a.vehicle), p.get(b.vehicle), std::string(entry.name) + " " + p.path());
    for (const CaseKey& k : case_keys())
      if (k.kind != KeyKind::choice) expect_close(k.number(a), k.number(b), std::string(entry.name) + " " + k.key);
    EXPECT_EQ(a.simulation.integrator, b.simulation.integrator) << entry.name;
    EXPECT_EQ(a.simulation.stiff.events, b.simulation.stiff.events) << entry.name;
    expect_close(a.run.speed, b.run.speed, std::string(entry.name) + " speed");
    expect_close(a.track.curvature, b.track.curvature, std::string(entry.name) + " curvature");
    expect_close(a.track.superelevation, b.track.superelevation, std::string(entry.name) + " superelevation");
    EXPECT_EQ(a.contact.type, b.contact.type) << entry.name;
    EXPECT_EQ(a.contact_table.y.size(), b.contact_table.y.size()) << entry.name;
  }
}

TEST(CaseWriter, WritesTheSecondaryVariantsOwnKeysOnly) {
  const std::string viscous = resolved_yaml(testing::catalog_case("baseline"));
  const std::string coulomb = resolved_yaml(testing::catalog_case("coulomb"));
  EXPECT_NE(viscous.find("warp_damping"), std::string::npos);
  EXPECT_EQ(viscous.find("warp_breakout"), std::string::npos);
  EXPECT_NE(coulomb.find("warp_breakout"), std::string::npos);
  EXPECT_EQ(coulomb.find("warp_damping"), std::string::npos);
}

}  // namespace
}  // namespace truckopt
