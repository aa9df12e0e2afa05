// Test fixtures: a fresh temporary folder for each test, and reading a run folder's files.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace truckopt::testing {

// An empty folder of the running test's own, removed when it goes out of scope:
// <::testing::TempDir()>/truckopt-<Suite>.<Test>-<pid>-<n>. The test's name keeps tests that
// run in parallel (ctest -j) apart; the process id keeps two people's runs of the same test
// apart; n (counting in the process) keeps two folders of one test apart. Parameterised
// names' '/' become '_'.
class TempFolder {
 public:
  TempFolder() : path_(unique_path()) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;  // a folder still open elsewhere must not fail the test
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static std::filesystem::path unique_path() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
    for (char& ch : name)
      if (ch == '/') ch = '_';
    static std::atomic<int> count{0};
    return std::filesystem::path(::testing::TempDir()) /
           ("truckopt-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(count++));
  }

  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(read_text(p)); }

}  // namespace truckopt::testing
