// Reading a case (design/input/case_reader.cpp): the catalog cases, derived speed and curve values,
// and clear errors for bad input, from the library and from the command line.
#include "input/case_reader.hpp"
#include "input/case_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "input/catalog.hpp"
#include "support/cases.hpp"
#include "support/cli.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

TEST(CatalogCases, AllReadAndDescribeAValidCar) {
  for (const CatalogEntry& e : catalog()) {
    // Cases on measured profiles read them from ../shared (absent from a bare clone).
    if (std::string(catalog_yaml(e.name)).find("../shared/data/profiles") != std::string::npos &&
        !std::filesystem::exists("../shared/data/profiles"))
      continue;
    const CurveEntryCase c = testing::catalog_case(e.name);
    std::string why;
    EXPECT_TRUE(c.vehicle.IsValid(&why)) << e.name << ": " << why;
    EXPECT_GT(c.contact_table.y.size(), 100u) << e.name;
  }
}

TEST(CatalogCases, BaselineHasTheThesisCurveAndBalancingSpeed) {
  const CurveEntryCase c = testing::catalog_case("baseline");
  // 2.5 degree curve, chord definition: R = 50 ft / sin(1.25 deg) = 2291.8 ft = 698.55 m.
  EXPECT_NEAR(c.curve.radius, 50 * 0.3048 / std::sin(1.25 * M_PI / 180), 1e-9);
  EXPECT_NEAR(c.run.speed, 15.24, 1e-12);  // 50 ft/s
  // Balance: phi_SE = V^2 / (g R).
  EXPECT_NEAR(c.curve.superelevation, 15.24 * 15.24 / (9.80665 * c.curve.radius), 1e-12);
  EXPECT_NEAR(c.curve.cant_deficiency, 0.0, 1e-15);
  EXPECT_NEAR(c.curve.balancing_speed, 15.24, 1e-9);
  // Table 1 in SI: m_W = 76.6 slug = 1117.9 kg.
  EXPECT_NEAR(c.vehicle.wheelset_mass, 76.6 * 14.5939029, 1e-4);  // 1 slug = 14.5939029 kg
}

TEST(CaseSpeed, BalanceSpeedFollowsFromTheSuperelevation) {
  YAML::Node root = parse_yaml(catalog_yaml("baseline"), "b");
  root["run"].remove("cant_deficiency");
  root["run"]["speed"] = "balance";
  root["track"]["superelevation"] = "2 deg";
  const CurveEntryCase c = read_case(root, "b");
  EXPECT_NEAR(c.run.speed, std::sqrt(9.80665 * (2 * M_PI / 180) * c.curve.radius), 1e-9);
}

TEST(CaseSpeed, CantDeficiencyLowersTheSuperelevation) {
  const CurveEntryCase c =
      testing::catalog_case("baseline", {"run.cant_deficiency=1 deg"});
  EXPECT_NEAR(c.curve.cant_deficiency, M_PI / 180, 1e-12);
  EXPECT_NEAR(c.curve.superelevation,
              15.24 * 15.24 / (9.80665 * c.curve.radius) - M_PI / 180, 1e-12);
}

TEST(CaseResolved, ResolvedYamlReadsBackToTheSameCase) {
  const CurveEntryCase a = testing::catalog_case("coulomb");
  const CurveEntryCase b = read_case(parse_yaml(resolved_yaml(a), "resolved"), "resolved");
  // Written with 10 significant digits.
  EXPECT_NEAR(a.vehicle.secondary_lateral.breakout, b.vehicle.secondary_lateral.breakout, 1e-9 * a.vehicle.secondary_lateral.breakout);
  EXPECT_NEAR(a.vehicle.warp.band, b.vehicle.warp.band, 1e-9 * a.vehicle.warp.band);
  EXPECT_NEAR(a.run.speed, b.run.speed, 1e-8);
  EXPECT_NEAR(a.track.superelevation, b.track.superelevation, 1e-10);
  EXPECT_EQ(a.contact_table.y.size(), b.contact_table.y.size());
}

// The message of the ConfigError that reading `yaml` raises.
std::string error_of(const std::string& yaml) {
  try {
    read_case(parse_yaml(yaml, "case.yaml"), "case.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string baseline_with(const std::string& from, const std::string& to) {
  std::string y = catalog_yaml("baseline");
  const auto at = y.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return y.replace(at, from.size(), to);
}

int line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST(CaseErrors, UnknownKeyNamesFileLineAndKey) {
  const std::string y = baseline_with("    spin_inertia:", "    colour: red\n    spin_inertia:");
  const std::string m = error_of(y);
  EXPECT_NE(m.find("case.yaml:" + std::to_string(line_of(y, "colour"))), std::string::npos) << m;
  EXPECT_NE(m.find("vehicle.wheelset.colour': unknown key"), std::string::npos) << m;
}

TEST(CaseErrors, UnitOfTheWrongKindIsRejected) {
  const std::string y = baseline_with("mass: \"76.6 slug\"", "mass: \"76.6 ft\"");
  const std::string m = error_of(y);
  EXPECT_NE(m.find("case.yaml:" + std::to_string(line_of(y, "76.6 ft"))), std::string::npos) << m;
  EXPECT_NE(m.find("vehicle.wheelset.mass"), std::string::npos) << m;
  EXPECT_NE(m.find("mass"), std::string::npos) << m;
}

TEST(CaseErrors, NegativeMassIsRejected) {
  const std::string m = error_of(baseline_with("mass: \"1102.0 slug\"", "mass: \"-1102.0 slug\""));
  EXPECT_NE(m.find("vehicle.carbody.mass"), std::string::npos) << m;
  EXPECT_NE(m.find("positive"), std::string::npos) << m;
}

TEST(CaseErrors, MissingKeyIsNamed) {
  const std::string m = error_of(baseline_with("    half_wheelbase: \"2.8 ft\"", ""));
  EXPECT_NE(m.find("vehicle.truck.half_wheelbase': missing"), std::string::npos) << m;
}

TEST(CaseErrors, MalformedYamlGivesTheLine) {
  try {
    parse_yaml("vehicle:\n  wheelset: [1, 2\n", "bad.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
  }
}

TEST(CaseErrors, OverrideOfAnUnknownKeyIsRejected) {
  YAML::Node root = parse_yaml(catalog_yaml("baseline"), "b");
  EXPECT_THROW(apply_override(root, "vehicle.wheelset.weight=3", "b"), ConfigError);
  EXPECT_THROW(apply_override(root, "vehicle.wheelset", "b"), ConfigError);
  EXPECT_NO_THROW(apply_override(root, "vehicle.wheelset.mass=80 slug", "b"));
  EXPECT_NEAR(read_case(root, "b").vehicle.wheelset_mass, 80 * 4.4482216152605 / 0.3048, 1e-9);
}


// A cant height E reads as asin(E / 60 in), 60 in (1.524 m) the FRA's bearing-point base.
TEST(CaseSuperelevation, ACantHeightReadsAsTheAngleOverTheBearingPointBase) {
  const CurveEntryCase c = read_case_from_cli("", {"track.superelevation=3 in"});
  // 3 in parses as 3 * 0.0254 m, one ulp from the literal 0.0762.
  EXPECT_EQ(c.curve.superelevation, std::asin(3 * 0.0254 / 1.524));
  EXPECT_NEAR(c.curve.superelevation, std::asin(0.0762 / 1.524), 1e-16);
  EXPECT_NEAR(read_case_from_cli("", {"track.superelevation=76.2 mm"}).curve.superelevation,
              std::asin(0.0762 / 1.524), 1e-16);
  EXPECT_EQ(read_case_from_cli("", {"track.superelevation=2 deg"}).curve.superelevation, 2 * M_PI / 180);
  // The resolved case writes the angle in SI.
  EXPECT_NE(resolved_yaml(c).find("superelevation: 0.0500208568"), std::string::npos) << resolved_yaml(c);
}

TEST(CaseSuperelevation, AnotherDimensionOrATooTallCantIsRefused) {
  EXPECT_EQ(error_of(baseline_with("  degree_of_curve: \"2.5 deg\"", "  degree_of_curve: \"2.5 deg\"\n  superelevation: 3 kg")),
            "case.yaml:118:19: key 'track.superelevation': expected an angle (rad, deg) or a cant height "
            "(a length, e.g. '3 in'), got '3 kg'");
  EXPECT_NE(error_of(baseline_with("  degree_of_curve: \"2.5 deg\"", "  degree_of_curve: \"2.5 deg\"\n  superelevation: 61 in"))
                .find("a cant height must be below the 60 in bearing-point base"),
            std::string::npos);
}

// Setting a key the case omits: the set key wins over the cant deficiency it contradicts.
TEST(CaseOverride, AnOmittedDocumentedKeyIsSettable) {
  const CurveEntryCase c = read_case_from_cli("", {"track.radius=2000 ft", "track.superelevation=2 deg"});
  EXPECT_DOUBLE_EQ(c.curve.radius, 2000 * 0.3048);
  EXPECT_EQ(c.curve.superelevation, 2 * M_PI / 180);
  EXPECT_EQ(c.run.speed, 15.24);
}

// Every section suggests the key meant among the keys it reads, present or not.
TEST(CaseUnknownKey, EverySectionSuggestsTheKeyMeant) {
  const auto suggestion = [](const std::string& from, const std::string& to) {
    const std::string m = error_of(baseline_with(from, to));
    const auto at = m.find("(did you mean");
    return at == std::string::npos ? m : m.substr(at);
  };
  EXPECT_EQ(suggestion("  degree_of_curve:", "  degre_of_curve:"), "(did you mean 'degree_of_curve'?)");
  EXPECT_EQ(suggestion("  degree_of_curve: \"2.5 deg\"", "  degree_of_curve: \"2.5 deg\"\n  super_elevation: 2 deg"),
            "(did you mean 'superelevation'?)");
  EXPECT_EQ(suggestion("  cant_deficiency:", "  cant_deficency:"), "(did you mean 'cant_deficiency'?)");
  EXPECT_EQ(suggestion("  table_step:", "  table_stp:"), "(did you mean 'table_step'?)");
  EXPECT_EQ(suggestion("  output_interval:", "  output_intervl:"), "(did you mean 'output_interval'?)");
  EXPECT_EQ(suggestion("    spin_inertia:", "    spin_inertai:"), "(did you mean 'spin_inertia'?)");
}

// A spiral and a curve with no curvature key once read as tangent track: a silently
// different run. The key is now missing; explicit tangent track (no curve) still reads.
TEST(CaseTrack, ACurveWithoutItsCurvatureIsMissingNotTangentTrack) {
  const std::string m = error_of(baseline_with("  degree_of_curve: \"2.5 deg\"", ""));
  EXPECT_NE(m.find("key 'track.degree_of_curve': missing (a track with a spiral or a curve needs degree_of_curve "
                   "or radius)"),
            std::string::npos)
      << m;
  std::string tangent = baseline_with("  degree_of_curve: \"2.5 deg\"", "");
  for (const std::string& length : {std::string("spiral_length: \"150 ft\""), std::string("curve_length: \"500 ft\"")})
    tangent.replace(tangent.find(length), length.size(), length.substr(0, length.find(':')) + ": 0");
  EXPECT_EQ(error_of(tangent), "");
}

// Values the domain allows but no freight car has are refused with key, value and range.
TEST(CasePlausibility, AnImplausibleValueNamesKeyValueAndRangeWithItsUnit) {
  EXPECT_NE(error_of(baseline_with("friction_coefficient: 0.5", "friction_coefficient: 1e308"))
                .find("key 'vehicle.wheel_rail.friction_coefficient': must be from 0.02 to 1, got '1e308'"),
            std::string::npos);
  EXPECT_NE(error_of(baseline_with("friction_coefficient: 0.5", "friction_coefficient: 0"))
                .find("must be from 0.02 to 1, got '0'"),
            std::string::npos);
  EXPECT_NE(error_of(baseline_with("mass: \"76.6 slug\"", "mass: \"76600 slug\""))
                .find("key 'vehicle.wheelset.mass': must be from 500 to 5000 kg, got '76600 slug'"),
            std::string::npos);
}

// The superelevation that follows from a speed is refused under the key given: the speed,
// not a superelevation the file never wrote.
TEST(CasePlausibility, ASpeedThatNeedsAnImpossibleSuperelevationNamesTheSpeed) {
  const std::string m = error_of(baseline_with("speed: \"50 ft/s\"", "speed: \"150 ft/s\""));
  EXPECT_NE(m.find("key 'run.speed': at 45.72 m/s with run.cant_deficiency 0 rad"), std::string::npos) << m;
  EXPECT_EQ(m.find("superelevation must be below 0.2 rad"), std::string::npos) << m;
  EXPECT_NE(error_of(baseline_with("cant_deficiency: \"0 deg\"", "cant_deficiency: \"89 deg\""))
                .find("key 'run.cant_deficiency': must be from -0.3 to 0.3 rad, got '89 deg'"),
            std::string::npos);
}

// A switch reads as on/off or as a YAML boolean (PyYAML writes a loaded case's on back as
// true), and anything else is refused with its key.
TEST(CaseSwitches, OnOffAndYamlBooleansAreRead) {
  for (const auto& [word, on] : {std::pair{"on", true}, {"true", true}, {"True", true}, {"off", false},
                                 {"false", false}, {"FALSE", false}}) {
    const std::string y = std::string(catalog_yaml("baseline")) + "model: {track_twist: " + word + "}\n";
    EXPECT_EQ(read_case(parse_yaml(y, "case.yaml"), "case.yaml").track_twist, on) << word;
  }
  const std::string bad = error_of(std::string(catalog_yaml("baseline")) + "model: {track_twist: yes}\n");
  EXPECT_NE(bad.find("key 'model.track_twist': expected on or off (or true or false), got 'yes'"), std::string::npos)
      << bad;
}

// The first unknown key is the error, before a bad value read earlier in the file.
TEST(CaseUnknownKey, TheFirstUnknownKeyIsRefusedBeforeAnyValueIsRead) {
  const std::string m = error_of(baseline_with("friction_coefficient: 0.5", "friction_coefficient: -0.5") +
                                 "colour: red\n");
  EXPECT_NE(m.find("key 'colour': unknown key"), std::string::npos) << m;
}

// Issue 18's sections: the model's options, the stability settings and the creep convention
// are read with their units, refused with file, line and key, and written back.
TEST(CaseSections, ModelStabilityAndCreepConventionAreReadAndWrittenBack) {
  const std::string y = std::string(catalog_yaml("baseline")) +
                        "model: {track_twist: \"on\", load_transfer: dynamic}\n"
                        "stability: {window_distance: \"100 ft\", disturbance: \"3 mm\", "
                        "linearisation_profile: equivalent_conicity}\n";
  const CurveEntryCase c = read_case(parse_yaml(y, "case.yaml"), "case.yaml");
  EXPECT_TRUE(c.track_twist);
  EXPECT_TRUE(c.dynamic_load_transfer);
  EXPECT_NEAR(c.stability.hunting.window_distance, 30.48, 1e-9);
  EXPECT_NEAR(c.stability.hunting.disturbance, 0.003, 1e-12);
  EXPECT_EQ(c.stability.linearisation.profile, LinearisationOptions::Profile::equivalent_conicity);
  EXPECT_EQ(c.vehicle.creep_convention, CreepConvention::thesis);  // the catalog's
  const CurveEntryCase back = read_case(parse_yaml(resolved_yaml(c), "back.yaml"), "back.yaml");
  EXPECT_TRUE(back.track_twist);
  EXPECT_TRUE(back.dynamic_load_transfer);
  EXPECT_NEAR(back.stability.hunting.window_distance, 30.48, 1e-9);
  EXPECT_EQ(back.vehicle.creep_convention, CreepConvention::thesis);

  const std::string bad = error_of(std::string(catalog_yaml("baseline")) + "model: {load_transfer: instant}\n");
  EXPECT_NE(bad.find("key 'model.load_transfer'"), std::string::npos) << bad;
  EXPECT_NE(bad.find("quasi_static or dynamic"), std::string::npos) << bad;
  std::string patch = baseline_with("creep_convention: thesis", "creep_convention: patch");
  EXPECT_EQ(error_of(patch), "");  // the catalog's contact is elastic: patch is fine there
  patch.replace(patch.find("model: elastic"), 14, "model: rigid-table");
  const std::string rigid = error_of(patch);
  EXPECT_NE(rigid.find("patch needs contact.model elastic"), std::string::npos) << rigid;
}

#ifdef TRUCKOPT_EXE
// The command line: bad input ends with exit code 2 and one line naming file, line, key.
using testing::CliResult;
using testing::run_cli;

TEST(SimulateCommand, BadCaseFileExitsWithCodeTwoAndOneLine) {
  const testing::TempFolder dir;
  const std::string path = (dir / "bad.yaml").string();
  {
    std::ofstream out(path);
    out << baseline_with("half_truck_spacing: \"18.6 ft\"", "half_truck_spacing: \"18.6 kg\"");
  }
  const CliResult r = run_cli("simulate " + path + " --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(path + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vehicle.carbody.half_truck_spacing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

TEST(SimulateCommand, BadOverrideExitsWithCodeTwo) {
  const testing::TempFolder dir;
  const CliResult r = run_cli("simulate --set run.speed=fast --out " + (dir / "o2").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("run.speed"), std::string::npos) << r.err;
}

TEST(SimulateCommand, SetsASuperelevationTheCaseOmitsAsACantHeight) {
  const testing::TempFolder dir;
  const CliResult r =
      run_cli("simulate --set \"track.superelevation=3 in\" --no-figures --out " + (dir / "o3").string(), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(testing::read_text(dir / "o3" / "config.resolved.yaml").find("superelevation: 0.0500208568"),
            std::string::npos);
}
#endif

}  // namespace
}  // namespace truckopt

namespace truckopt {
namespace {

// A run's title named the catalog's 2.5 degree curve after --set made it 3 degrees.
TEST(CaseFromCli, TheNameSaysWhatTheCommandLineChanged) {
  const CurveEntryCase c = read_case_from_cli("radial", {"track.degree_of_curve=3 deg", "run.speed=40 mph"});
  EXPECT_EQ(c.name, "radial truck 2.5 degree curve entry, viscous secondary (with track.degree_of_curve=3 deg, "
                    "run.speed=40 mph)");
  EXPECT_EQ(read_case_from_cli("radial", {}).name, "radial truck 2.5 degree curve entry, viscous secondary");
}

// "3" for a 3 degree curve was read as 3 rad and refused as "from 0 to 1", at the catalog's
// line: now at the command line's value, saying how to write it.
TEST(CaseFromCli, ABareDegreeOfCurveIsRefusedAtTheSetWithHowToWriteIt) {
  try {
    read_case_from_cli("radial", {"track.degree_of_curve=3"});
    FAIL() << "3 rad read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "radial: --set track.degree_of_curve=3: a bare number is read in rad: write '3 deg', got '3'");
  }
}

}  // namespace
}  // namespace truckopt
