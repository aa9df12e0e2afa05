// truckopt stability (design/cli/stability_command.cpp).
#include "cli/stability_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/files.hpp"

namespace truckopt {
namespace {

TEST(StabilityCommand, LinearRunWritesCriticalSpeedAndEigenvalues) {
  const testing::TempFolder dir;
  const auto out = dir / "stability";
  StabilityArgs a;
  a.out = out.string();
  a.speeds = "10:50:5";
  a.no_figures = true;
  ASSERT_EQ(run_stability(a), 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_TRUE(s["linear_critical_speed_mps"].is_number());
  EXPECT_GT(s["linear_critical_speed_mps"].get<double>(), 10.0);
  EXPECT_LT(s["linear_critical_speed_mps"].get<double>(), 50.0);
  EXPECT_GT(s["critical_mode"]["frequency_Hz"].get<double>(), 0.0);
  // eigen.csv: a header and the modes of the 5 speeds scanned.
  std::ifstream e(out / "eigen.csv");
  std::string line;
  int rows = 0;
  std::getline(e, line);
  EXPECT_EQ(line.rfind("speed_mps,mode,real_per_s,imag_per_s,frequency_Hz,damping_ratio", 0), 0u);
  while (std::getline(e, line)) ++rows;
  EXPECT_GE(rows, 5 * 10);
}

TEST(StabilityCommand, BadSpeedRangeExitsWithCodeTwo) {
  const testing::TempFolder dir;
  StabilityArgs a;
  a.speeds = "50:10:5";
  a.out = (dir / "stability").string();
  EXPECT_EQ(run_stability(a), 2);
  a.speeds = "10:50:5";
  a.method = "guess";
  EXPECT_EQ(run_stability(a), 2);
}

TEST(StabilityCommand, ASpeedCountPastTheLimitOrFractionalIsRefusedBeforeAnyFolder) {
  const testing::TempFolder dir;
  StabilityArgs a;
  a.out = (dir / "stability").string();
  a.no_figures = true;
  for (const char* speeds : {"1:2:1e9", "10:50:2.5", "10:50:-3", "10:50:x"}) {
    a.speeds = speeds;
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(run_stability(a), 2) << speeds;
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, std::string("truckopt: --speeds '") + speeds + "': n '" + std::string(speeds).substr(std::string(speeds).rfind(':') + 1) +
                       "': expected a whole number from 2 to 10000\n");
    EXPECT_FALSE(std::filesystem::exists(a.out));
  }
}

}  // namespace
}  // namespace truckopt
