// Tests of design/input/contact_source.cpp: tables built from contact specs, shared by
// spec through an explicit cache.
#include "input/contact_source.hpp"

#include <gtest/gtest.h>

#include "input/config_error.hpp"
#include "support/cases.hpp"

namespace truckopt {
namespace {

TEST(ContactTableCache, TheSameSpecTwiceIsTheSameTable) {
  const ContactSpec spec = testing::catalog_case("baseline").contact;
  ContactTableCache cache;
  const ContactTableData& a = cache.table(spec);
  const ContactTableData& b = cache.table(spec);
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(cache.size(), 1u);
  // And the same numbers as a table built without the cache.
  EXPECT_EQ(a.r_left, build_contact_table(spec).r_left);
}

TEST(ContactTableCache, DifferentSpecsAreDifferentTables) {
  const ContactSpec spec = testing::catalog_case("baseline").contact;
  ContactSpec finer = spec;
  finer.table_step = 0.5 * spec.table_step;
  ContactSpec steeper = spec;
  steeper.taper = 2.0 * spec.taper;
  ContactTableCache cache;
  const ContactTableData& a = cache.table(spec);
  const ContactTableData& b = cache.table(finer);
  const ContactTableData& c = cache.table(steeper);
  EXPECT_NE(&a, &b);
  EXPECT_NE(&a, &c);
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_GT(b.y.size(), a.y.size());  // half the step, about twice the rows
  // The flange contact angle is applied when the car is built: not a different table.
  ContactSpec angle = spec;
  angle.flange_contact_angle = 0.5;
  EXPECT_EQ(&cache.table(angle), &a);
}

TEST(ContactTableCache, WithoutACacheEveryReadBuildsAfresh) {
  const ContactSpec spec = testing::catalog_case("baseline").contact;
  const ContactTableData a = contact_table_for(spec, nullptr);
  EXPECT_EQ(a.y, build_contact_table(spec).y);
}

TEST(ContactSource, AMissingTableFileIsAConfigError) {
  ContactSpec spec;
  spec.type = "table";
  spec.file = "/nonexistent/table.csv";
  ContactTableCache cache;
  EXPECT_THROW(cache.table(spec), ConfigError);
  EXPECT_EQ(cache.size(), 0u);  // nothing kept of a failed build
}

}  // namespace
}  // namespace truckopt
