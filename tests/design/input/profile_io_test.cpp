// Profile file readers (design/input/profile_io.cpp): the shared SIMPACK files, SIMPACK's
// processing keys on small synthetic files, and broken files naming the right line.
#include "input/profile_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include "support/files.hpp"

namespace truckopt {
namespace {

namespace fs = std::filesystem;
using Kind = ProfileFile::Kind;

// Tests run with the repository root as working directory (tests/CMakeLists.txt).
const fs::path kShared = "../shared/data/profiles";
constexpr double kPi = 3.14159265358979323846;

#define SKIP_WITHOUT_SHARED_PROFILES()                                                     \
  if (!fs::is_directory(kShared))                                                          \
  GTEST_SKIP() << kShared.string() << " is absent (tests run from the repository root); " \
               << "the shared SIMPACK profiles are not checked"

std::string shared(const char* name) { return (kShared / name).string(); }

SimpackReadOptions dropping() {
  SimpackReadOptions o;
  o.drop_receding_points = true;
  return o;
}

// Lowest or highest point of the data.
std::size_t lowest(const Profile& p) {
  return std::min_element(p.z().begin(), p.z().end()) - p.z().begin();
}
std::size_t highest(const Profile& p) {
  return std::max_element(p.z().begin(), p.z().end()) - p.z().begin();
}

// y where the profile, walking out from y_start in steps of 1 um towards `direction`,
// first drops below `z`.
double y_at_height(const Profile& p, double y_start, double direction, double z) {
  for (double y = y_start; y >= p.y_min() && y <= p.y_max(); y += direction * 1e-6)
    if (p.height(y) < z) return y;
  return std::nan("");
}

// A temporary file in a folder of its own, removed when the test ends.
class TempFile {
 public:
  TempFile(const std::string& extension, const std::string& text)
      : path_((folder_ / ("profile" + extension)).string()) {
    std::ofstream(path_) << text;
  }
  const std::string& path() const { return path_; }

 private:
  testing::TempFolder folder_;
  std::string path_;
};

// Expects reading to throw ProfileFormatError "PATH:LINE: ..." containing `text`.
template <class Read>
void expect_format_error(const std::string& path, Read read, int line, const std::string& text) {
  try {
    read(path);
    ADD_FAILURE() << "no ProfileFormatError for " << path;
  } catch (const ProfileFormatError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(text), std::string::npos) << what;
  }
}
const auto simpack = [](const std::string& p) { return read_simpack_profile(p); };
const auto csv = [](const std::string& p) { return read_csv_profile(p); };

// ---- the shared files ------------------------------------------------------------------

TEST(ProfileIoShared, S1002WheelHasItsFlange28mmBelowTheTapeCircleOnTheNegativeSide) {
  SKIP_WITHOUT_SHARED_PROFILES();
  const ProfileFile f = read_simpack_profile(shared("MBench_S1002_v3.prw"));
  const Profile& p = f.profile;
  EXPECT_EQ(f.kind, Kind::wheel);
  EXPECT_NE(f.comment.find("S1002"), std::string::npos) << f.comment;
  // File line 44, "6.9612628E+01 1.3485642E+01" (mm, z down), mirrored in y: the flange back.
  EXPECT_NEAR(p.y_min(), -0.069612628, 1e-12);
  EXPECT_NEAR(p.z().front(), -0.013485642, 1e-12);
  EXPECT_NEAR(p.y_max(), 0.060, 1e-12);
  EXPECT_NEAR(p.height(0.0), 0.0, 1e-6);  // tape circle at y = 0
  const std::size_t tip = lowest(p);
  EXPECT_NEAR(p.height(0.0) - p.z()[tip], 0.028, 0.1e-3);  // S1002 flange height 28 mm
  EXPECT_NEAR(p.y()[tip], -0.0549, 0.5e-3);                 // flange on -y
  EXPECT_GT(p.height(0.05), p.height(0.0));  // the tread rises outwards (wheel gets smaller)
}

TEST(ProfileIoShared, MBenchUic60RailIsCantedWithItsGaugeFaceOnTheNegativeSide) {
  SKIP_WITHOUT_SHARED_PROFILES();
  const ProfileFile f = read_simpack_profile(shared("MBench_UIC60_v3.prr"));
  const Profile& p = f.profile;
  EXPECT_EQ(f.kind, Kind::rail);
  EXPECT_NEAR(p.z()[highest(p)], 0.0, 1e-7);  // top of rail at z = 0, head below
  EXPECT_NEAR(p.z()[lowest(p)], -0.038511, 1e-6);
  EXPECT_NEAR(p.y_min(), -0.043704898, 1e-12);
  EXPECT_NEAR(p.y_max(), 0.030595912, 1e-9);
  EXPECT_GT(p.y_max() - p.y_min(), 0.060);
  EXPECT_LT(p.y_max() - p.y_min(), 0.080);
  // Head width at the gauge measuring height, 14 mm below the top: 72 mm for UIC60.
  const double top = p.y()[highest(p)];
  const double inner = y_at_height(p, top, -1.0, -0.014), outer = y_at_height(p, top, 1.0, -0.014);
  EXPECT_NEAR(outer - inner, 0.072, 0.5e-3);
  // A 1:40 cant towards the track moves the highest point of the 300 mm crown about
  // 300/40 = 7.5 mm towards the field side: the head centre lies ~7 mm on the gauge side.
  EXPECT_NEAR((inner + outer) / 2 - top, -0.007, 1e-3);
}

TEST(ProfileIoShared, Uic60TrueHasVerticalSidesThatOnlyTheDroppingReaderAccepts) {
  SKIP_WITHOUT_SHARED_PROFILES();
  const std::string path = shared("uic60_true.prr");
  // Lines 11 and 12 both have y = -40.435889 mm: a vertical wall is no height function.
  expect_format_error(path, simpack, 12, "y must increase");
  const ProfileFile f = read_simpack_profile(path, dropping());
  const Profile& p = f.profile;
  EXPECT_EQ(f.kind, Kind::rail);
  EXPECT_EQ(f.dropped_points, 200u);  // the walls below 15.53 mm, 100 points each side
  EXPECT_NEAR(p.y_min(), -0.040435889, 1e-12);
  EXPECT_NEAR(p.y_max(), 0.040435889, 1e-12);
  EXPECT_NEAR(p.z().front(), -0.015529605, 1e-12);  // the wall's top end is kept
  EXPECT_NEAR(p.z()[highest(p)], 0.0, 1e-9);
  EXPECT_NEAR(p.y()[highest(p)], 0.0, 1e-9);
  // Symmetric to within 1 um on the crown and the flanks (the points of the two halves
  // are not mirror images to the last digit).
  for (double y = 0.0; y < 0.035; y += 0.5e-3) EXPECT_NEAR(p.height(y), p.height(-y), 1e-6) << y;
}

TEST(ProfileIoShared, SiteBHighRailIsUndercutAndWornOnTheNegativeSide) {
  SKIP_WITHOUT_SHARED_PROFILES();
  const std::string path = shared("site_b_hr.prr");
  // The first points run outwards and down under the head (line 12 steps back in y).
  expect_format_error(path, simpack, 12, "y must increase");
  const ProfileFile f = read_simpack_profile(path, dropping());
  const Profile& p = f.profile;
  EXPECT_EQ(f.kind, Kind::rail);
  EXPECT_EQ(f.dropped_points, 31u);
  EXPECT_NEAR(p.y_min(), -0.036898592, 1e-12);  // the widest point of the undercut
  EXPECT_NEAR(p.y_max(), 0.036767956, 1e-12);
  EXPECT_NEAR(p.z()[highest(p)], 0.0, 1e-9);
  EXPECT_LT(p.z()[lowest(p)], -0.030);
  EXPECT_GT(p.y_max() - p.y_min(), 0.060);
  EXPECT_LT(p.y_max() - p.y_min(), 0.080);
  // Gauge-face wear of a high rail: on -y the face 20 mm down leans at about the flange
  // angle (~75 deg), on +y (field side) it is nearly vertical, and the crown has moved
  // towards the field side.
  const double top = p.y()[highest(p)];
  EXPECT_GT(top, 0.010);
  const double gauge = y_at_height(p, top, -1.0, -0.020), field = y_at_height(p, top, 1.0, -0.020);
  EXPECT_NEAR(std::atan(p.slope(gauge)) * 180 / kPi, 76.0, 3.0);
  EXPECT_GT(std::abs(std::atan(p.slope(field))) * 180 / kPi, 85.0);
}

TEST(ProfileIoShared, WornWheelHasItsTapeCircle70mmFromTheBackAndTheFlangeOnTheNegativeSide) {
  SKIP_WITHOUT_SHARED_PROFILES();
  const ProfileFile f = read_simpack_profile(shared("worn_high_mileage.prw"));
  const Profile& p = f.profile;
  EXPECT_EQ(f.kind, Kind::wheel);
  EXPECT_NEAR(p.y_min(), 0.003934136, 1e-12);  // file order reversed: it runs from 143 to 4 mm
  EXPECT_NEAR(p.y_max(), 0.143440840, 1e-12);
  EXPECT_NEAR(p.height(0.070), 0.0, 0.01e-3);  // its datum: 70 mm from the back face
  const std::size_t tip = lowest(p);
  EXPECT_NEAR(p.y()[tip], 0.0206, 0.5e-3);  // flange towards -y from the tape circle
  EXPECT_NEAR(p.z()[tip], -0.03536, 0.05e-3);
  EXPECT_LT(p.height(0.125), p.height(0.080) - 0.5e-3);  // hollow-worn tread
}

// ---- SIMPACK processing on small files ---------------------------------------------------

// A rail crown z_down = y^2/90 mm at y = -30 .. 30 mm; the points are lines 8-12.
std::string crown_file(const std::string& extra_keys = "", const std::string& header_type = "0") {
  return "header.begin\n"               // 1
         "  version = 1\n"              // 2
         "  type = " + header_type + "  ! 0 = rail\n"  // 3
         "header.end\n"                 // 4
         "spline.begin\n"               // 5
         "  units.len.f = 1000.  ! mm\n"  // 6
         + extra_keys +
         "  point.begin\n"              // 7 (+ extra)
         "  -30.0  10.0\n"
         "  -15.0   2.5\n"
         "    0.0   0.0\n"
         "   15.0   2.5\n"
         "   30.0  10.0\n"
         "  point.end\n"
         "spline.end\n";
}

TEST(ProfileIoSimpack, ConvertsMillimetresAndZDownToMetresAndZUp) {
  const TempFile t(".prr", crown_file("  comment = 'crown ! not a comment'\n"));
  const ProfileFile f = read_simpack_profile(t.path());
  EXPECT_EQ(f.kind, Kind::rail);
  EXPECT_EQ(f.comment, "crown ! not a comment");
  EXPECT_EQ(f.profile.y(), (std::vector<double>{-0.030, -0.015, 0.0, 0.015, 0.030}));
  EXPECT_EQ(f.profile.z(), (std::vector<double>{-0.010, -0.0025, 0.0, -0.0025, -0.010}));
  EXPECT_EQ(f.profile.name(), fs::path(t.path()).filename().string());
}

TEST(ProfileIoSimpack, ShiftsBeforeMirroringAndMirrorsBeforeScaling) {
  // shift.y = 5 mm then mirror.y: y_m = -(y + 5)/1000; shift.z then mirror.z: z_up = z + 1.
  const TempFile t(".prr", crown_file("  shift.y = 5\n  shift.z = 1\n  mirror.y = 1\n  mirror.z = 1\n"));
  const Profile p = read_simpack_profile(t.path()).profile;
  EXPECT_EQ(p.y(), (std::vector<double>{-0.035, -0.020, -0.005, 0.010, 0.025}));
  EXPECT_NEAR(p.height(-0.005), 0.001, 1e-15);
  EXPECT_NEAR(p.height(0.025), 0.011, 1e-15);
}

TEST(ProfileIoSimpack, RotatesInTheFileFrameAfterShifting) {
  // rotate = 100 mrad with units.ang.f = 1000 mrad/rad: (y, z) -> (c y - s z, s y + c z)
  // in the z-down frame, after shift.z = -2.
  const TempFile t(".prr", crown_file("  shift.z = -2\n  rotate = 100\n  units.ang.f = 1000\n"));
  const Profile p = read_simpack_profile(t.path()).profile;
  const double c = std::cos(0.1), s = std::sin(0.1);
  for (std::size_t i = 0; i < 5; ++i) {
    const double y0 = -30.0 + 15.0 * i, z0 = y0 * y0 / 90.0 - 2.0;
    EXPECT_NEAR(p.y()[i], (c * y0 - s * z0) / 1000, 1e-15) << i;
    EXPECT_NEAR(p.z()[i], -(s * y0 + c * z0) / 1000, 1e-15) << i;
  }
}

TEST(ProfileIoSimpack, BoundsDeleteInYClipInZAndApplyOnlyWhenMinBelowMax) {
  const TempFile t(".prr", crown_file("  bound.y.min = -20\n  bound.y.max = 40\n"
                                      "  bound.z.min = 1\n  bound.z.max = 5\n"));
  const Profile p = read_simpack_profile(t.path()).profile;
  EXPECT_EQ(p.y(), (std::vector<double>{-0.015, 0.0, 0.015, 0.030}));  // y = -30 deleted
  EXPECT_EQ(p.z(), (std::vector<double>{-0.0025, -0.001, -0.0025, -0.005}));  // clipped to [1, 5]
  const TempFile off(".prr", crown_file("  bound.y.min = 1\n  bound.y.max = 0\n"));
  EXPECT_EQ(read_simpack_profile(off.path()).profile.y().size(), 5u);
}

TEST(ProfileIoSimpack, PointDistMinDropsPointsCloseToTheLastKept) {
  const TempFile t(".prr", "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000\n"
                           " point.dist.min = 0.5\n point.begin\n-30 10\n-29.8 9.9\n-15 2.5\n"
                           "0 0\n15 2.5\n30 10\n point.end\nspline.end\n");
  const Profile p = read_simpack_profile(t.path()).profile;
  EXPECT_EQ(p.y(), (std::vector<double>{-0.030, -0.015, 0.0, 0.015, 0.030}));
}

TEST(ProfileIoSimpack, InversionOrDecreasingYGivesTheSameCurve) {
  const TempFile plain(".prr", crown_file());
  const TempFile inverted(".prr", crown_file("  inversion = 1\n"));
  const Profile a = read_simpack_profile(plain.path()).profile;
  const Profile b = read_simpack_profile(inverted.path()).profile;
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}

TEST(ProfileIoSimpack, KindFromTheExtensionWhenTheHeaderHasNoType) {
  const std::string text = "spline.begin\n units.len.f = 1\n point.begin\n"
                           "0 0\n0.01 0\n0.02 0\n0.03 0\n point.end\nspline.end\n";
  const TempFile wheel(".prw", text), other(".txt", text);
  EXPECT_EQ(read_simpack_profile(wheel.path()).kind, Kind::wheel);
  EXPECT_EQ(read_simpack_profile(other.path()).kind, Kind::unknown);
  EXPECT_THROW(read_simpack_profile(other.path(), dropping()), ProfileFormatError);
}

TEST(ProfileIoSimpack, DroppingKeepsTheVisiblePartOfAnUndercutRail) {
  // z down, mm: an undercut at the start (lines 8-9 run outwards under the head), a wall at
  // the end (lines 15-16 repeat y = 30). Points are lines 8-16.
  const TempFile t(".prr", "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1000\n"
                           " point.begin\n"  // 6
                           "!\n"             // 7
                           "-30 30\n-33 25\n-31 20\n-20 5\n0 0\n20 5\n30 15\n30 20\n30 25\n"
                           " point.end\nspline.end\n");
  expect_format_error(t.path(), simpack, 9, "y must increase");
  const ProfileFile f = read_simpack_profile(t.path(), dropping());
  EXPECT_EQ(f.dropped_points, 3u);  // line 8 (hidden under the head), lines 15-16 (the wall)
  EXPECT_EQ(f.profile.y(), (std::vector<double>{-0.033, -0.031, -0.020, 0.0, 0.020, 0.030}));
  EXPECT_EQ(f.profile.z(), (std::vector<double>{-0.025, -0.020, -0.005, 0.0, -0.005, -0.015}));
}

// ---- broken SIMPACK files ------------------------------------------------------------------

TEST(ProfileIoSimpackErrors, ANonNumberNamesItsLine) {
  std::string text = crown_file();
  text.replace(text.find("    0.0   0.0"), 13, "    0.0   zero");
  const TempFile t(".prr", text);
  expect_format_error(t.path(), simpack, 10, "expected a number for z, found 'zero'");
}

TEST(ProfileIoSimpackErrors, AMissingPointEndIsReportedWhereTheSplineEnds) {
  std::string text = crown_file();
  text.erase(text.find("  point.end\n"), 12);
  const TempFile t(".prr", text);
  expect_format_error(t.path(), simpack, 13, "expected 'point.end' before 'spline.end'");
  const TempFile cut(".prr", text.substr(0, text.find("spline.end")));
  expect_format_error(cut.path(), simpack, 12, "expected 'point.end' before the end of the file");
}

TEST(ProfileIoSimpackErrors, AMissingPointBlock) {
  const TempFile t(".prr", "header.begin\n type = 0\nheader.end\nspline.begin\n units.len.f = 1\n"
                           "spline.end\n");
  expect_format_error(t.path(), simpack, 6, "expected a 'point.begin' ... 'point.end' block");
  const TempFile none(".prr", "! nothing but a comment\n");
  expect_format_error(none.path(), simpack, 1, "expected a SIMPACK profile");
}

TEST(ProfileIoSimpackErrors, ThreePointsAreReportedAtPointEnd) {
  std::string text = crown_file();
  text.erase(text.find("   15.0   2.5\n"), 14);
  text.erase(text.find("   30.0  10.0\n"), 14);
  const TempFile t(".prr", text);
  expect_format_error(t.path(), simpack, 11, "at least 4");
}

TEST(ProfileIoSimpackErrors, ANanNamesItsLine) {
  std::string text = crown_file();
  text.replace(text.find("   15.0   2.5"), 13, "   15.0   nan");
  const TempFile t(".prr", text);
  expect_format_error(t.path(), simpack, 11, "finite");
}

TEST(ProfileIoSimpackErrors, AZigZagInYNamesTheFirstPointThatGoesBack) {
  std::string text = crown_file();
  text.replace(text.find("   15.0   2.5"), 13, "   -5.0   0.3");
  const TempFile t(".prr", text);
  expect_format_error(t.path(), simpack, 11, "y must increase (the profile must be a height function");
  // Also when the file runs the other way round (inversion reverses the list first).
  const TempFile inverted(".prr", text.replace(text.find("  point.begin"), 0, "  inversion = 1\n"));
  expect_format_error(inverted.path(), simpack, 12, "y must increase");
}

TEST(ProfileIoSimpackErrors, UnknownKeysAndMalformedLines) {
  const TempFile key(".prr", crown_file("  colour = 'red'\n"));
  expect_format_error(key.path(), simpack, 7, "unknown key 'colour' in the spline section");
  std::string text = crown_file();
  text.replace(text.find("   15.0   2.5"), 13, "   15.0   2.5  1.0  7");
  const TempFile columns(".prr", text);
  expect_format_error(columns.path(), simpack, 11, "expected a profile point 'y z' or 'y z weight'");
  const TempFile stray(".prr", "stray words\n" + crown_file());
  expect_format_error(stray.path(), simpack, 1, "expected 'key = value'");
  const TempFile flag(".prr", crown_file("  mirror.y = 2\n"));
  expect_format_error(flag.path(), simpack, 7, "expected 0 or 1");
  const TempFile twice(".prr", crown_file("  units.len.f = 1\n"));
  expect_format_error(twice.path(), simpack, 7, "given twice (first at line 6)");
  const TempFile after(".prr", crown_file() + "  0 0\n");
  expect_format_error(after.path(), simpack, 15, "expected nothing after 'spline.end'");
}

TEST(ProfileIoSimpackErrors, SettingsThisReaderCannotHonour) {
  std::string text = crown_file();
  text.erase(text.find("  units.len.f = 1000.  ! mm\n"), 28);
  const TempFile units(".prr", text);
  expect_format_error(units.path(), simpack, 13, "expected the key units.len.f");
  const TempFile smooth(".prr", crown_file("  approx.smooth = 0.5\n"));
  expect_format_error(smooth.path(), simpack, 7, "approx.smooth = 0");
  const TempFile kind(".prw", crown_file());  // header type 0 = rail in a wheel file
  expect_format_error(kind.path(), simpack, 3, "contradicts the file extension '.prw'");
  EXPECT_THROW(read_simpack_profile("/nonexistent/profile.prr"), ProfileFormatError);
}

// ---- CSV -------------------------------------------------------------------------------

TEST(ProfileIoCsv, ReadsMillimetresOrMetresWithZUp) {
  const TempFile mm(".csv", "# a 1:20 cone\n\ny_mm,z_mm\n-10,0.5\n0,0\n10,-0.5\n20,-1\n");
  const ProfileFile f = read_csv_profile(mm.path());
  EXPECT_EQ(f.kind, Kind::unknown);
  EXPECT_EQ(f.comment, "a 1:20 cone");
  EXPECT_NEAR(f.profile.height(0.005), -0.00025, 1e-15);
  EXPECT_NEAR(f.profile.slope(0.005), -0.05, 1e-12);
  // Metres, listed with decreasing y: reversed.
  const TempFile m(".csv", "y_m, z_m\r\n0.02,-0.001\r\n0.01,-0.0005\r\n0,0\r\n-0.01,0.0005\r\n");
  EXPECT_EQ(read_csv_profile(m.path()).profile.y(), (std::vector<double>{-0.01, 0.0, 0.01, 0.02}));
}

TEST(ProfileIoCsvErrors, EachNamesItsLine) {
  const TempFile header(".csv", "# comment\ny,z\n0,0\n1,0\n2,0\n3,0\n");
  expect_format_error(header.path(), csv, 2, "expected the header 'y_m,z_m' or 'y_mm,z_mm'");
  const TempFile word(".csv", "y_mm,z_mm\n0,0\n1,zero\n2,0\n3,0\n");
  expect_format_error(word.path(), csv, 3, "expected a number for z, found 'zero'");
  const TempFile three(".csv", "y_mm,z_mm\n0,0\n1,0\n2,0\n");
  expect_format_error(three.path(), csv, 4, "at least 4");
  const TempFile nan(".csv", "y_mm,z_mm\n0,0\n1,0\nnan,0\n3,0\n");
  expect_format_error(nan.path(), csv, 4, "finite");
  const TempFile zig(".csv", "y_mm,z_mm\n0,0\n1,0\n0.5,0\n3,0\n4,0\n");
  expect_format_error(zig.path(), csv, 4, "y must increase");
  const TempFile columns(".csv", "y_mm,z_mm\n0,0,0\n1,0\n2,0\n3,0\n");
  expect_format_error(columns.path(), csv, 2, "expected two numbers 'y,z'");
  const TempFile empty(".csv", "");
  expect_format_error(empty.path(), csv, 1, "expected the header");
}

}  // namespace
}  // namespace truckopt
