// Tests of model/track.cpp: the quadratic fairing of SUBROUTINE CURVE (thesis Appendix C),
// the heading and lateral drift integrals, and relative_centreline().
//
// Reference layout used throughout (round numbers so the hand calculations stay exact):
//   tangent 50 m, spirals Ls = 60 m, body 100 m, rho = 1/300 1/m, phi_SE = 0.05 rad.
//   Sections: [0,50) tangent, [50,80) first half of the entry spiral, [80,110) second half,
//   [110,210) body, [210,240) first half of the exit spiral, [240,270) second half,
//   [270,...) final tangent.
// SUBROUTINE CURVE: f = A (x - DT)^2 with A = 1/(0.5 DS^2) = 2/Ls^2 over the first half,
// f = 1 - A (x - DT - DS)^2 over the second; the exit mirrors the entry.
#include "track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace truckopt {
namespace {

constexpr double kTangent = 50.0;
constexpr double kSpiral = 60.0;
constexpr double kBody = 100.0;
constexpr double kRho = 1.0 / 300.0;
constexpr double kPhi = 0.05;

TrackLayout reference_layout() {
  TrackLayout l;
  l.tangent_length = kTangent;
  l.spiral_length = kSpiral;
  l.curve_length = kBody;
  l.curvature = kRho;
  l.superelevation = kPhi;
  return l;
}

// The fairing f, f', f'' recovered from the superelevation channels (phi_SE = phi f).
struct Fairing {
  double f, df, d2f;
};
Fairing fairing_at(const Track& track, double s) {
  const TrackPoint p = track.at(s);
  return {p.superelevation / kPhi, p.superelevation_slope / kPhi,
          p.superelevation_curvature / kPhi};
}

struct Expected {
  const char* section;
  double s, f, df, d2f;
};

// Hand values at one interior point of every section (Ls = 60, Ls^2 = 3600):
//   s = 20  tangent:              f = 0, f' = 0, f'' = 0
//   s = 65  first half, u = 15:   f = 2 u^2/Ls^2 = 450/3600 = 0.125,
//                                 f' = 4 u/Ls^2 = 60/3600 = 1/60, f'' = 4/3600
//   s = 95  second half, u = 45:  f = 1 - 2 (Ls-u)^2/Ls^2 = 1 - 450/3600 = 0.875,
//                                 f' = 4 (Ls-u)/Ls^2 = 1/60, f'' = -4/3600
//   s = 150 body:                 f = 1, f' = 0, f'' = 0
//   s = 225 exit first half, w = 15 from its start: f = 1 - 2 w^2/Ls^2 = 0.875,
//                                 f' = -4 w/Ls^2 = -1/60, f'' = -4/3600
//   s = 255 exit second half, w = 45: f = 2 (Ls-w)^2/Ls^2 = 0.125, f' = -1/60, f'' = 4/3600
//   s = 300 final tangent:        f = 0, f' = 0, f'' = 0
std::vector<Expected> expected_points() {
  const double k = 4.0 / (kSpiral * kSpiral);
  return {{"tangent", 20.0, 0.0, 0.0, 0.0},
          {"entry first half", 65.0, 0.125, 1.0 / 60.0, k},
          {"entry second half", 95.0, 0.875, 1.0 / 60.0, -k},
          {"body", 150.0, 1.0, 0.0, 0.0},
          {"exit first half", 225.0, 0.875, -1.0 / 60.0, -k},
          {"exit second half", 255.0, 0.125, -1.0 / 60.0, k},
          {"final tangent", 300.0, 0.0, 0.0, 0.0}};
}

TEST(TrackFairing, MatchesTheQuadraticFairingInEverySection) {
  const Track track(reference_layout());
  for (const Expected& e : expected_points()) {
    SCOPED_TRACE(e.section);
    const TrackPoint p = track.at(e.s);
    EXPECT_NEAR(p.curvature, kRho * e.f, 1e-14);
    EXPECT_NEAR(p.curvature_slope, kRho * e.df, 1e-15);
    EXPECT_NEAR(p.superelevation, kPhi * e.f, 1e-14);
    EXPECT_NEAR(p.superelevation_slope, kPhi * e.df, 1e-15);
    EXPECT_NEAR(p.superelevation_curvature, kPhi * e.d2f, 1e-15);
  }
}

TEST(TrackFairing, ReachesOneHalfAtMidSpiralAndOneAtTheBody) {
  // f(mid spiral) = 2 (Ls/2)^2 / Ls^2 = 1/2 and f'(mid) = 4 (Ls/2)/Ls^2 = 2/Ls, the steepest.
  const Track track(reference_layout());
  EXPECT_NEAR(fairing_at(track, 80.0).f, 0.5, 1e-14);
  EXPECT_NEAR(fairing_at(track, 80.0).df, 2.0 / kSpiral, 1e-15);
  EXPECT_NEAR(fairing_at(track, 240.0).f, 0.5, 1e-14);
  EXPECT_NEAR(fairing_at(track, 240.0).df, -2.0 / kSpiral, 1e-15);
  EXPECT_NEAR(fairing_at(track, 110.0).f, 1.0, 1e-14);
  EXPECT_NEAR(fairing_at(track, 210.0).f, 1.0, 1e-14);
}

TEST(TrackSections, BoundariesAreTheSixFairingJoints) {
  const Track track(reference_layout());
  const std::vector<double> expected = {50.0, 80.0, 110.0, 210.0, 240.0, 270.0};
  const std::vector<double> b = track.section_boundaries();
  ASSERT_EQ(b.size(), expected.size());
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i], expected[i], 1e-12);
}

TEST(TrackSections, FairingAndSlopeAreContinuousAcrossEveryBoundary) {
  // |f(b+e) - f(b-e)| <= 2 e max|f'| = 2e-7 * 2/60 ~ 7e-9 and
  // |f'(b+e) - f'(b-e)| <= 2 e max|f''| = 2e-7 * 4/3600 ~ 2e-10 for a continuous fairing;
  // a missing piece or a wrong coefficient gives jumps of order 0.1 and 1/60.
  const Track track(reference_layout());
  const double e = 1e-7;
  for (double b : track.section_boundaries()) {
    SCOPED_TRACE("boundary s = " + std::to_string(b));
    const Fairing lo = fairing_at(track, b - e), hi = fairing_at(track, b + e),
                  at = fairing_at(track, b);
    EXPECT_NEAR(hi.f, lo.f, 1e-8);
    EXPECT_NEAR(at.f, lo.f, 1e-8);
    EXPECT_NEAR(hi.df, lo.df, 1e-9);
    EXPECT_NEAR(at.df, lo.df, 1e-9);
    // Curvature follows the same fairing.
    EXPECT_NEAR(track.at(b + e).curvature, track.at(b - e).curvature, kRho * 1e-8);
    EXPECT_NEAR(track.at(b + e).curvature_slope, track.at(b - e).curvature_slope, kRho * 1e-9);
  }
}

TEST(TrackSections, SecondDerivativeIsPiecewiseConstantPlusOrMinusFourOverLsSquared) {
  // f'' = +4/Ls^2, -4/Ls^2 on the entry halves, -4/Ls^2, +4/Ls^2 on the exit halves, 0 else.
  // Checked on the superelevation channel and, for the curvature (which has no f''
  // output), by a central difference of the curvature slope: rho f' is linear inside a
  // section, so (rho f'(s+h) - rho f'(s-h))/2h = rho f'' up to round-off.
  const Track track(reference_layout());
  const double k = 4.0 / (kSpiral * kSpiral);
  struct Band {
    double lo, hi, d2f;
  };
  const Band bands[] = {{0.0, 50.0, 0.0},    {50.0, 80.0, k},    {80.0, 110.0, -k},
                        {110.0, 210.0, 0.0}, {210.0, 240.0, -k}, {240.0, 270.0, k},
                        {270.0, 400.0, 0.0}};
  for (const Band& band : bands) {
    for (int i = 1; i < 10; ++i) {
      const double s = band.lo + (band.hi - band.lo) * i / 10.0;
      SCOPED_TRACE("s = " + std::to_string(s));
      EXPECT_NEAR(track.at(s).superelevation_curvature, kPhi * band.d2f, 1e-16);
      const double h = 0.5;
      const double d2rho =
          (track.at(s + h).curvature_slope - track.at(s - h).curvature_slope) / (2 * h);
      EXPECT_NEAR(d2rho, kRho * band.d2f, 1e-14);
    }
  }
}

TEST(TrackHeading, IsMinusTheIntegralOfCurvatureInClosedForm) {
  // H = -rho F1 with F1 = int f ds:
  //   first half, u from spiral start: F1 = 2 u^3/(3 Ls^2); u = 15 -> 6750/10800 = 0.625
  //   end of the entry spiral: F1 = Ls/2 = 30 (f(u) + f(Ls-u) = 1, so the mean of f is 1/2)
  //   body, 40 m in: F1 = 30 + 40 = 70
  //   final tangent: F1 = Ls + L_body = 160
  const Track track(reference_layout());
  EXPECT_EQ(track.at(20.0).heading, 0.0);
  EXPECT_NEAR(track.at(65.0).heading, -kRho * 0.625, 1e-14);
  EXPECT_NEAR(track.at(110.0).heading, -kRho * 30.0, 1e-13);
  EXPECT_NEAR(track.at(150.0).heading, -kRho * 70.0, 1e-13);
  EXPECT_NEAR(track.at(300.0).heading, -kRho * 160.0, 1e-13);
  EXPECT_NEAR(track.at(1000.0).heading, -kRho * 160.0, 1e-13);
}

TEST(TrackHeading, HeadingIntegralInClosedFormOnTheFirstSpiral) {
  // F2 = int F1 = u^4 / (6 Ls^2); u = 15: 50625 / 21600 = 2.34375; heading_integral = -rho F2.
  const Track track(reference_layout());
  EXPECT_EQ(track.at(10.0).heading_integral, 0.0);
  EXPECT_NEAR(track.at(65.0).heading_integral, -kRho * 2.34375, 1e-13);
}

// Composite Simpson's rule of g over [a, b] with n (even) panels.
double simpson(const std::function<double(double)>& g, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = g(a) + g(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * g(a + h * i);
  return sum * h / 3.0;
}

TEST(TrackHeading, AgreesWithSimpsonIntegrationOfCurvatureAndHeading) {
  // Simpson is exact on the quadratic curvature pieces and the cubic heading pieces; only
  // the panels that straddle a joint (where f'' or H''' jumps) contribute an error, of
  // order h^3 |jump f''| rho = (0.01)^3 * 8/3600 / 300 ~ 1e-11 each: 1e-9 is ample.
  const Track track(reference_layout());
  for (double s_end : {65.0, 80.0, 97.3, 110.0, 180.0, 225.0, 261.0, 270.0, 330.0}) {
    SCOPED_TRACE("s = " + std::to_string(s_end));
    const int n = 2 * static_cast<int>(std::ceil(s_end / 0.02));
    const double h_num =
        -simpson([&](double s) { return track.at(s).curvature; }, 0.0, s_end, n);
    EXPECT_NEAR(track.at(s_end).heading, h_num, 1e-9);
    const double y_num =
        simpson([&](double s) { return track.at(s).heading; }, 0.0, s_end, n);
    EXPECT_NEAR(track.at(s_end).heading_integral, y_num, 1e-8);
  }
}

TEST(TrackHeading, ALeftCurveMirrorsARightCurve) {
  TrackLayout left = reference_layout();
  left.curvature = -kRho;
  const Track right_track(reference_layout()), left_track(left);
  for (double s : {65.0, 95.0, 150.0, 255.0, 300.0}) {
    EXPECT_NEAR(left_track.at(s).curvature, -right_track.at(s).curvature, 1e-15);
    EXPECT_NEAR(left_track.at(s).heading, -right_track.at(s).heading, 1e-14);
    EXPECT_NEAR(left_track.at(s).heading_integral, -right_track.at(s).heading_integral, 1e-12);
  }
}

TEST(RelativeCentreline, OnAConstantRadiusCurveIsTheVersine) {
  // Inside the body, both points on the same circle: the point x ahead lies at
  // -rho x^2/2 in the trailing point's tangent frame and is turned by -rho x (small angles,
  // curving right = toward negative lateral). x = 20: -200/300 = -0.6667 m, -0.06667 rad.
  const Track track(reference_layout());
  for (double x : {2.0, 10.0, 20.0, 45.0}) {
    const double sb = 130.0;
    const RelativeCentreline r = relative_centreline(track.at(sb + x), track.at(sb), x, 20.0);
    EXPECT_NEAR(r.offset, -kRho * x * x / 2.0, 1e-12);
    EXPECT_NEAR(r.heading, -kRho * x, 1e-14);
    // Same curvature at both points: nothing changes as they move.
    EXPECT_NEAR(r.heading_rate, 0.0, 1e-15);
    EXPECT_NEAR(r.offset_rate, 0.0, 1e-12);
  }
}

TEST(RelativeCentreline, OnTangentTrackIsZero) {
  const Track track(reference_layout());
  const RelativeCentreline r = relative_centreline(track.at(40.0), track.at(30.0), 10.0, 20.0);
  EXPECT_EQ(r.offset, 0.0);
  EXPECT_EQ(r.heading, 0.0);
  EXPECT_EQ(r.offset_rate, 0.0);
  EXPECT_EQ(r.heading_rate, 0.0);
}

TEST(RelativeCentreline, RatesAreTimeDerivativesAtTheGivenSpeed) {
  // Both points move forward at V: r(t) = relative_centreline(at(sa + V t), at(sb + V t)).
  // Central differences over +-V dt (0.002 m) of piecewise cubic/quartic functions, away
  // from the joints, have a truncation error ~ (V dt)^2 |d^3/ds^3| ~ 4e-6 * 1e-6 * V:
  // a relative tolerance of 1e-6 leaves room for round-off in the quotient.
  const Track track(reference_layout());
  const double V = 20.0, dt = 1e-4;
  struct Pair {
    double sb, ahead;
  };
  for (const Pair& p : {Pair{55.0, 12.0}, Pair{60.0, 40.0}, Pair{85.0, 30.0},
                        Pair{100.0, 60.0}, Pair{200.0, 35.0}, Pair{215.0, 70.0}}) {
    SCOPED_TRACE("sb = " + std::to_string(p.sb) + ", ahead = " + std::to_string(p.ahead));
    auto rel = [&](double t) {
      return relative_centreline(track.at(p.sb + p.ahead + V * t), track.at(p.sb + V * t),
                                 p.ahead, V);
    };
    const RelativeCentreline r0 = rel(0.0), rp = rel(dt), rm = rel(-dt);
    const double dh = (rp.heading - rm.heading) / (2 * dt);
    const double dy = (rp.offset - rm.offset) / (2 * dt);
    EXPECT_NEAR(r0.heading_rate, dh, 1e-6 * std::abs(dh) + 1e-10);
    EXPECT_NEAR(r0.offset_rate, dy, 1e-6 * std::abs(dy) + 1e-10);
    EXPECT_GT(std::abs(r0.offset_rate) + std::abs(r0.heading_rate), 1e-6);  // non-trivial
  }
}

TEST(TrackStepChange, ZeroSpiralLengthGivesAStepInCurvature) {
  // Ls = 0: f jumps from 0 to 1 at s = 50 and back at s = 150; no spiral pieces, f' = 0.
  TrackLayout l = reference_layout();
  l.spiral_length = 0.0;
  const Track track(l);
  const std::vector<double> b = track.section_boundaries();
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b[0], 50.0);
  EXPECT_DOUBLE_EQ(b[1], 150.0);
  EXPECT_EQ(track.at(49.999).curvature, 0.0);
  EXPECT_DOUBLE_EQ(track.at(50.001).curvature, kRho);
  EXPECT_DOUBLE_EQ(track.at(149.999).superelevation, kPhi);
  EXPECT_EQ(track.at(150.001).curvature, 0.0);
  for (double s : {10.0, 60.0, 140.0, 200.0}) {
    EXPECT_EQ(track.at(s).curvature_slope, 0.0);
    EXPECT_EQ(track.at(s).superelevation_curvature, 0.0);
  }
  // Heading: -rho (s - 50) in the body (s = 90: -40/300), -rho 100 after it.
  EXPECT_NEAR(track.at(90.0).heading, -kRho * 40.0, 1e-14);
  EXPECT_NEAR(track.at(200.0).heading, -kRho * 100.0, 1e-13);
  // Drift: -rho (s-50)^2/2 in the body (s = 90: -800/300).
  EXPECT_NEAR(track.at(90.0).heading_integral, -kRho * 800.0, 1e-12);
}

TEST(TrackStepChange, ZeroTangentAndZeroBodyStillJoinTheSpirals) {
  // No tangent, no body: entry spiral [0,60), exit spiral [60,120). f peaks at 1 at s = 60.
  TrackLayout l = reference_layout();
  l.tangent_length = 0.0;
  l.curve_length = 0.0;
  const Track track(l);
  EXPECT_NEAR(fairing_at(track, 60.0).f, 1.0, 1e-14);
  EXPECT_NEAR(fairing_at(track, 15.0).f, 0.125, 1e-14);
  EXPECT_NEAR(fairing_at(track, 75.0).f, 0.875, 1e-14);
  EXPECT_NEAR(fairing_at(track, 105.0).f, 0.125, 1e-14);
  EXPECT_EQ(fairing_at(track, 130.0).f, 0.0);
  EXPECT_NEAR(track.at(130.0).heading, -kRho * 60.0, 1e-13);  // F1 = Ls
}

TEST(TrackLayoutValidation, InvalidLayoutsThrow) {
  auto bad = [](auto mutate) {
    TrackLayout l = reference_layout();
    mutate(l);
    return l;
  };
  const TrackLayout layouts[] = {
      bad([](TrackLayout& l) { l.tangent_length = -1.0; }),
      bad([](TrackLayout& l) { l.spiral_length = -1.0; }),
      bad([](TrackLayout& l) { l.curve_length = -1.0; }),
      bad([](TrackLayout& l) { l.curvature = std::numeric_limits<double>::quiet_NaN(); }),
      bad([](TrackLayout& l) { l.curvature = std::numeric_limits<double>::infinity(); }),
      bad([](TrackLayout& l) { l.superelevation = 0.25; }),
      bad([](TrackLayout& l) { l.spiral_length = std::numeric_limits<double>::quiet_NaN(); }),
  };
  for (const TrackLayout& l : layouts) {
    std::string why;
    EXPECT_FALSE(l.IsValid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(Track{l}, std::invalid_argument);
  }
  std::string why;
  EXPECT_TRUE(reference_layout().IsValid(&why));
  EXPECT_NO_THROW(Track{reference_layout()});
}

// Balance on R = 300 m with phi = 0.05 rad, by hand: v = sqrt(g R phi) =
// sqrt(9.80665 * 300 * 0.05) = sqrt(147.09975) = 12.1284686 m/s. The exact balance
// v = sqrt(g R tan(phi)) = 12.1335 m/s; the thesis's small-angle form (eq. 2.12) is 0.04 %
// below it at this cant.
TEST(TrackBalance, BalancingSpeedIsTheSmallAngleRootOfGRPhi) {
  EXPECT_NEAR(balancing_speed(1.0 / 300.0, 0.05), 12.1284686, 1e-7);
  const double exact = std::sqrt(kGravity * 300.0 * std::tan(0.05));
  EXPECT_NEAR(balancing_speed(1.0 / 300.0, 0.05), exact, 5e-4 * exact);
  EXPECT_EQ(balancing_speed(0.0, 0.05), 0.0);         // tangent track: no balance
  EXPECT_EQ(balancing_speed(1.0 / 300.0, -0.01), 0.0);  // nor for a negative cant
}

TEST(TrackBalance, CantDeficiencyVanishesAtTheBalancingSpeed) {
  const double v = balancing_speed(1.0 / 300.0, 0.05);
  EXPECT_NEAR(cant_deficiency(v, 1.0 / 300.0, 0.05), 0.0, 1e-15);
  // 20 m/s on 300 m: V^2 rho / g = 400 / (300 g) = 0.135962 rad of equilibrium cant.
  EXPECT_NEAR(equilibrium_cant(20.0, 1.0 / 300.0), 400.0 / (300.0 * 9.80665), 1e-15);
  EXPECT_NEAR(cant_deficiency(20.0, 1.0 / 300.0, 0.05), 400.0 / (300.0 * 9.80665) - 0.05, 1e-15);
}

TEST(TrackBalance, DegreeOfCurveIsTheHundredFootChordAngle) {
  // 2.5 degrees: R = 50 ft / sin(1.25 deg) = 15.24 m / 0.0218149 = 698.6056 m.
  const double degree = 2.5 * M_PI / 180.0;
  EXPECT_NEAR(1.0 / curvature_from_degree_of_curve(degree), 698.6055611, 1e-6);
  EXPECT_NEAR(degree_of_curve_from_curvature(curvature_from_degree_of_curve(degree)), degree, 1e-15);
  EXPECT_NEAR(degree_of_curve_from_curvature(1.0), M_PI, 1e-15);  // tighter than the chord: capped
}

TEST(TrackBalance, LeadTruckStartsAtTheOrigin) {
  // The carbody centre is L behind the lead truck centre (SUBROUTINE CURVE).
  EXPECT_EQ(carbody_start_position(5.0), -5.0);
}

}  // namespace
}  // namespace truckopt
