// One line for any exception that ends a command (design/cli/failure.cpp).
#include "cli/failure.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "input/config_error.hpp"

namespace truckopt {
namespace {

TEST(Failure, AnInputErrorKeepsItsMessageAndExitsTwo) {
  const ConfigError e("case.yaml:3:4: key 'run.speed': missing");
  EXPECT_EQ(user_message(e), "case.yaml:3:4: key 'run.speed': missing");
  EXPECT_EQ(exit_code(e), 2);
}

TEST(Failure, OutOfMemoryIsASentenceAndARunFailure) {
  const std::bad_alloc e;
  EXPECT_EQ(user_message(e).rfind("out of memory", 0), 0u);
  EXPECT_EQ(user_message(e).find("std::"), std::string::npos);
  EXPECT_EQ(exit_code(e), 1);
  EXPECT_EQ(report_command_failure(e), 1);
}

TEST(Failure, NoRawLibraryTextReachesTheUser) {
  try {
    (void)std::stod("abc");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(user_message(e), "a value is not a number or is out of range (expected a number)");
    EXPECT_EQ(exit_code(e), 2);
  }
  try {
    (void)nlohmann::json::parse("\"text\"").get<double>();
    FAIL();
  } catch (const nlohmann::json::exception& e) {
    EXPECT_EQ(user_message(e).find("[json.exception"), std::string::npos) << user_message(e);
  }
  try {
    (void)YAML::Load("{a: 1}").as<std::string>();
    FAIL();
  } catch (const YAML::Exception& e) {
    EXPECT_EQ(exit_code(e), 2);
  }
  EXPECT_EQ(user_message(std::runtime_error("two\nlines")), "two lines");
}

}  // namespace
}  // namespace truckopt
