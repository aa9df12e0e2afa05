// Reference traces (design/input/trace_io.cpp): units to SI, the sigma row, and every unusable
// file refused with its file, line and column.
#include "input/trace_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "input/case_reader.hpp"

namespace truckopt {
namespace {

const char* kGood =
    "# a comment\n"
    "time [ms],ws1_aoa [mrad],ws1_flange_force_left [kN]\n"
    "sigma,0.02,0.5\n"
    "0,0.1,1\n10,0.2,2\n20,0.3,3\n30,0.4,4\n40,0.5,5\n50,0.6,6\n60,0.7,7\n70,0.8,8\n80,0.9,9\n90,1.0,10\n";

TEST(TraceIo, ReadsUnitsAndSigmaIntoSi) {
  const ReferenceTrace t = parse_trace(kGood, "good.csv");
  ASSERT_EQ(t.channels, (std::vector<std::string>{"ws1_aoa", "ws1_flange_force_left"}));
  ASSERT_EQ(t.abscissa.size(), 10u);
  EXPECT_DOUBLE_EQ(t.abscissa[1], 0.01);        // ms -> s
  EXPECT_DOUBLE_EQ(t.values[0][2], 0.3e-3);     // mrad -> rad
  EXPECT_DOUBLE_EQ(t.values[1][3], 4000.0);     // kN -> N
  EXPECT_DOUBLE_EQ(*t.sigma[0], 0.02e-3);
  EXPECT_DOUBLE_EQ(*t.sigma[1], 500.0);
  // Written and read again, it is the same trace.
  const ReferenceTrace again = parse_trace(trace_csv(t, "again"), "again.csv");
  for (std::size_t c = 0; c < t.values.size(); ++c)
    for (std::size_t i = 0; i < t.values[c].size(); ++i)
      EXPECT_NEAR(again.values[c][i], t.values[c][i], 1e-9 * std::abs(t.values[c][i]));
  EXPECT_DOUBLE_EQ(*again.sigma[1], 500.0);
}

// Each edit of the good file and the FILE:LINE:COLUMN its error must name.
struct BadTrace {
  std::string from, to, where, what;
};

TEST(TraceIo, RefusesUnusableFilesNamingLineAndColumn) {
  const std::vector<BadTrace> cases = {
      {"ws1_aoa [mrad]", "ws1_angle [mrad]", "bad.csv:2:2:", "unknown channel 'ws1_angle'"},
      {"ws1_flange_force_left [kN]", "ws1_flange_force_left [mrad]", "bad.csv:2:3:", "unit"},
      {"time [ms]", "speed [m/s]", "bad.csv:2:1:", "first column"},
      {"ws1_aoa [mrad]", "ws1_aoa", "bad.csv:2:2:", "name [unit]"},
      {"30,0.4,4\n", "15,0.4,4\n", "bad.csv:7:1:", "increase strictly"},
      {"40,0.5,5\n", "40,nan,5\n", "bad.csv:8:2:", "number"},
      {"50,0.6,6\n", "50,0.6,six\n", "bad.csv:9:3:", "expected a number"},
      {"60,0.7,7\n", "60,0.7\n", "bad.csv:10:3:", "expected 3 columns"},
      {"sigma,0.02,0.5\n", "sigma,0.02,-1\n", "bad.csv:3:3:", "a finite number of at least 1e-09 (SI)"},
      // 1e308 kN is 1e311 N: a finite cell whose unit overflows it to an infinite sigma.
      {"sigma,0.02,0.5\n", "sigma,0.02,1e308\n", "bad.csv:3:3:", "a finite number of at least 1e-09"},
      // Below any instrument's resolution: its residuals overflowed the covariance.
      {"sigma,0.02,0.5\n", "sigma,0.02,1e-300\n", "bad.csv:3:3:", "at least 1e-09 (SI), got '1e-300'"},
      {"ws1_flange_force_left [kN]", "ws1_aoa [rad]", "bad.csv:2:3:", "twice"},
  };
  for (const BadTrace& c : cases) {
    std::string text = kGood;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    try {
      parse_trace(text, "bad.csv");
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(c.where, 0), 0u) << m;
      EXPECT_NE(m.find(c.what), std::string::npos) << m;
    }
  }
  // Too short: fewer than kMinimumTraceRows samples.
  EXPECT_THROW(parse_trace("time [s],ws1_aoa [rad]\n0,1\n1,2\n", "short.csv"), ConfigError);
  EXPECT_THROW(read_trace("/nonexistent/trace.csv"), ConfigError);
}

// A reference time before the run's start has no model output to compare with: refused,
// not compared with the first sample.
TEST(TraceReader, ANegativeTimeIsRefusedWithItsLine) {
  std::string text = "time [s],ws1_aoa [rad]\n";
  for (int i = -2; i < 10; ++i) text += std::to_string(0.01 * i) + ",0\n";
  try {
    parse_trace(text, "early.csv");
    FAIL() << "a negative time was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("early.csv:2:1: time -0.020000 is before the start of the run"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace truckopt
