// The typed outcome of an evaluation (problems/outcome.cpp): its bytes (what MPI carries)
// read back to the same outcome, and a damaged message refused.
#include "outcome.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace truckopt {
namespace {

Outcome sample() {
  Outcome o;
  o.scenarios.push_back({RunStatus::ok, "", 123.456789012345678, 4.5e4, 0.25});
  o.scenarios.push_back({RunStatus::wheel_lift, "wheel lift at t = 0.5 s", 1.0 / 3.0, 2e5, 0.875});
  o.critical_speed = CriticalSpeedOutcome{CriticalSpeed::Status::stable_in_range, 60.0, 0.0, ""};
  o.sustained_l_over_v = 0.875;
  o.l_over_v_margin = 0.875 / 0.5 - 1.0;
  return o;
}

TEST(Outcome, ItsBytesReadBackToTheSameOutcome) {
  std::string bytes = "head";
  append_outcome(bytes, sample());
  std::size_t at = 4;
  EXPECT_EQ(read_outcome(bytes, at), sample());
  EXPECT_EQ(at, bytes.size());
  std::string empty;
  append_outcome(empty, Outcome{});
  at = 0;
  EXPECT_TRUE(read_outcome(empty, at).empty());
}

TEST(Outcome, AShortMessageIsRefused) {
  std::string bytes;
  append_outcome(bytes, sample());
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, bytes.size() / 2, bytes.size() - 1}) {
    std::size_t at = 0;
    EXPECT_THROW(read_outcome(bytes.substr(0, cut), at), std::runtime_error) << cut;
  }
}

TEST(Outcome, StatusNamesReadBack) {
  for (RunStatus s : {RunStatus::ok, RunStatus::wheel_lift, RunStatus::left_contact_table, RunStatus::not_finite,
                      RunStatus::integrator_failure}) {
    RunStatus back = RunStatus::ok;
    ASSERT_TRUE(parse_run_status(to_string(s), back)) << to_string(s);
    EXPECT_EQ(back, s);
  }
  CriticalSpeed::Status c = CriticalSpeed::Status::found;
  ASSERT_TRUE(parse_critical_speed_status("unstable at lowest speed", c));
  EXPECT_EQ(c, CriticalSpeed::Status::unstable_at_lowest_speed);
  EXPECT_FALSE(parse_critical_speed_status("nlopt code 4", c));
}

}  // namespace
}  // namespace truckopt
