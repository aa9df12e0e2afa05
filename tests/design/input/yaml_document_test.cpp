// Tests of design/input/yaml_document.cpp: --set on a case document sets any documented
// key, present or not, drops the key it contradicts, and refuses others with a suggestion.
#include "input/yaml_document.hpp"

#include <gtest/gtest.h>

#include "input/catalog.hpp"
#include "input/config_error.hpp"

namespace truckopt {
namespace {

YAML::Node baseline_document() { return parse_yaml(catalog_yaml("baseline"), "<embedded baseline>"); }

std::string refusal(const std::string& assignment) {
  YAML::Node doc = baseline_document();
  try {
    apply_override(doc, assignment, "<embedded baseline>");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// yaml-cpp's Load reads the first document and ignores the rest silently.
TEST(ParseYaml, ASecondDocumentIsRefusedWithItsLine) {
  try {
    parse_yaml("name: a\nrun: {speed: 1}\n---\nrun: {speed: 2}\n", "case.yaml");
    FAIL() << "a second document was ignored";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "case.yaml:3: a second YAML document starts here ('---'); expected one document per file");
  }
  EXPECT_NO_THROW(parse_yaml("---\nname: a\n", "case.yaml"));  // one document, marked
}

// parse_catalog_yaml trusts the catalog to hold one well-formed document an entry: checked
// here with parse_yaml's count, and the two read the same tree.
TEST(ParseYaml, EachCatalogEntryIsOneDocumentAndReadsTheSameEitherWay) {
  for (const CatalogEntry& e : catalog()) {
    YAML::Node strict, trusted;
    ASSERT_NO_THROW(strict = parse_yaml(e.yaml, e.name)) << e.name;
    trusted = parse_catalog_yaml(e.yaml, e.name);
    EXPECT_EQ(YAML::Dump(strict), YAML::Dump(trusted)) << e.name;
    EXPECT_TRUE(trusted.IsMap()) << e.name;
  }
}

// yaml-cpp 0.7 reads endless empty documents from a line starting ", " (fuzz_case_yaml:
// 5 GB in 15 s through LoadAll): refused at once, naming the file.
TEST(ParseYaml, TextThatNeverEndsAsDocumentsIsRefusedAtOnce) {
  for (const char* text : {", all bodies centred.", "name: a\n, b\n"}) {
    try {
      parse_yaml(text, "case.yaml");
      FAIL() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("case.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
    }
  }
}

// A NUL ends a value for every C string function: "0.3\0 m" would read as 0.3 in SI.
TEST(ParseYaml, ANulByteIsRefusedWithItsLineAndColumn) {
  try {
    parse_yaml(std::string("name: a\nlength: \"0.3\0 m\"\n", 25), "case.yaml");
    FAIL() << "a NUL byte was accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "case.yaml:2:13: a NUL byte (expected text: is this a binary or damaged file?)");
  }
}

TEST(ApplyOverride, AddsADocumentedKeyTheCaseOmits) {
  YAML::Node doc = baseline_document();
  ASSERT_FALSE(doc["track"]["superelevation"]);
  apply_override(doc, "track.superelevation=3 in", "<embedded baseline>");
  EXPECT_EQ(doc["track"]["superelevation"].Scalar(), "3 in");
  apply_override(doc, "initial.state=[0]", "<embedded baseline>");  // a section the case lacks
  ASSERT_TRUE(doc["initial"]["state"].IsSequence());  // a flow list is YAML, as in the file
  EXPECT_EQ(doc["initial"]["state"].size(), 1u);
  EXPECT_THROW(apply_override(doc, "track.irregularities=[{fra_class: 4", "s"), ConfigError);
}

TEST(ApplyOverride, TheKeySetWinsOverThePresentKeyItContradicts) {
  YAML::Node doc = baseline_document();
  apply_override(doc, "track.superelevation=2 deg", "s");  // with a speed: drops the cant deficiency
  EXPECT_FALSE(doc["run"]["cant_deficiency"]);
  apply_override(doc, "run.cant_deficiency=1 deg", "s");  // and the reverse
  EXPECT_FALSE(doc["track"]["superelevation"]);
  apply_override(doc, "track.radius=2000 ft", "s");
  EXPECT_FALSE(doc["track"]["degree_of_curve"]);
  apply_override(doc, "track.degree_of_curve=3 deg", "s");
  EXPECT_FALSE(doc["track"]["radius"]);
  // With run.speed: balance the superelevation and cant deficiency together give the speed.
  apply_override(doc, "run.speed=balance", "s");
  apply_override(doc, "track.superelevation=2 deg", "s");
  EXPECT_TRUE(doc["run"]["cant_deficiency"]);
}

TEST(ApplyOverride, RefusesAnUndocumentedKeyWithTheNearestDocumentedOne) {
  EXPECT_EQ(refusal("track.super_elevation=3 in"),
            "<embedded baseline>: --set 'track.super_elevation': unknown key (did you mean 'superelevation'?)");
  EXPECT_EQ(refusal("track.degre_of_curve=2 deg"),
            "<embedded baseline>: --set 'track.degre_of_curve': unknown key (did you mean 'degree_of_curve'?)");
  EXPECT_EQ(refusal("run.cant_deficency=1 deg"),
            "<embedded baseline>: --set 'run.cant_deficency': unknown key (did you mean 'cant_deficiency'?)");
  EXPECT_EQ(refusal("contact.table_stp=1 mm"),
            "<embedded baseline>: --set 'contact.table_stp': unknown key (did you mean 'table_step'?)");
  EXPECT_EQ(refusal("vehicle.carbody.mas=1 kg"),
            "<embedded baseline>: --set 'vehicle.carbody.mas': unknown key (did you mean 'mass'?)");
  EXPECT_EQ(refusal("track.colour=red"), "<embedded baseline>: --set 'track.colour': unknown key");
  EXPECT_EQ(refusal("tracks.radius=1 m"), "<embedded baseline>: --set 'tracks.radius': no section 'tracks'");
}

}  // namespace
}  // namespace truckopt
