// The critical-speed objective and the hunting criterion (objectives/critical_speed.cpp).
#include "critical_speed.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/thesis_cars.hpp"

namespace truckopt {
namespace {

std::vector<Observation> truck_acceleration(double amplitude, double frequency, double duration) {
  std::vector<Observation> s;
  for (int i = 0; i * 0.005 <= duration; ++i) {
    Observation o;
    o.time = 0.005 * i;
    o.truck[0].lateral_accel = amplitude * std::sin(2 * M_PI * frequency * o.time) + 0.3;  // + a mean
    s.push_back(o);
  }
  return s;
}

TEST(TruckHuntingRms, PassesTheHuntingBandAndRemovesTheMean) {
  // A 2 Hz sinusoid of amplitude A has RMS A / sqrt(2); the 0.5-10 Hz Butterworth pair
  // passes it at |H| = 1/sqrt(1 + (0.5/2)^4) * 1/sqrt(1 + (2/10)^4) = 0.997.
  const double A = 6.0;  // RMS 4.2 m/s^2, above the 0.4 g limit
  const double rms = truck_hunting_rms(truck_acceleration(A, 2.0, 10.0), 0);
  EXPECT_NEAR(rms, A / std::sqrt(2.0) * 0.997, 0.02 * A);
  EXPECT_GT(rms, kHuntingRmsLimit);
  // 0.1 Hz is well below the band: |H| = 0.04.
  EXPECT_LT(truck_hunting_rms(truck_acceleration(A, 0.1, 30.0), 0), 0.1 * A);
}

TEST(CriticalSpeedObjective, ReportsAStatusWhenNoCrossingIsInTheRange) {
  const testing::ThesisCase c = testing::baseline_case();
  const ContactTable table(c.contact_table);
  CriticalSpeedOptions o;
  o.v_low = 5.0;
  o.v_high = 20.0;  // the baseline is stable well beyond
  const CriticalSpeed slow = critical_speed(c.vehicle, table, o);
  EXPECT_EQ(slow.status, CriticalSpeed::Status::stable_in_range);
  EXPECT_DOUBLE_EQ(slow.speed, 20.0);
  o.v_low = 5.0;
  o.v_high = 60.0;
  const CriticalSpeed found = critical_speed(c.vehicle, table, o);
  ASSERT_EQ(found.status, CriticalSpeed::Status::found);
  EXPECT_GT(found.speed, 20.0);
  EXPECT_LT(found.speed, 60.0);
  EXPECT_GT(found.frequency, 0.5);
  EXPECT_FALSE(found.mode.empty());
}

// The hunting onset on random track: the rougher class hunts (or derails) at a lower speed,
// and the speed found brackets the criterion.
TEST(CriticalSpeedOnTrack, TheOnsetOnRandomTrackFallsWithTheTracksClass) {
  const testing::ThesisCase c = testing::baseline_case();
  const ContactTable table(c.contact_table);
  CriticalSpeedOptions o;
  o.method = CriticalSpeedOptions::Method::track;
  o.v_low = 5.0;
  o.v_high = 40.0;
  o.hunting.tolerance = 1.0;
  o.track_class = 5;
  const CriticalSpeed rough = critical_speed(c.vehicle, table, o);
  o.track_class = 6;
  const CriticalSpeed smooth = critical_speed(c.vehicle, table, o);
  ASSERT_NE(rough.status, CriticalSpeed::Status::unstable_at_lowest_speed);
  EXPECT_GT(smooth.speed, rough.speed);
  if (rough.status == CriticalSpeed::Status::found) {
    EXPECT_NE(rough.mode.find("class 5"), std::string::npos);
  }
}

}  // namespace
}  // namespace truckopt
