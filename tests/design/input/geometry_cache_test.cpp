// Tests of design/input/geometry_cache.cpp: contact geometry kept on disk between
// processes, read back bit for bit, rebuilt when an entry is damaged or its profile files
// change, and never in the way when there is nowhere to keep it.
#include "input/geometry_cache.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "input/contact_source.hpp"
#include "support/cases.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

// TRUCKOPT_CACHE_DIR set for one test.
class CacheFolder {
 public:
  explicit CacheFolder(const std::string& value) { setenv("TRUCKOPT_CACHE_DIR", value.c_str(), 1); }
  ~CacheFolder() { unsetenv("TRUCKOPT_CACHE_DIR"); }
};

std::vector<std::filesystem::path> entries(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> out;
  if (std::filesystem::exists(folder))
    for (const auto& e : std::filesystem::directory_iterator(folder)) out.push_back(e.path());
  return out;
}

// The bytes cached_geometry gives, as text.
std::string cached_text(const std::string& key, const std::vector<std::string>& files,
                        const std::function<std::string()>& build) {
  return std::string(cached_geometry(key, files, build).view);
}

TEST(GeometryCache, ASecondBuildReadsTheEntryAndGetsTheSameBytes) {
  testing::TempFolder dir;
  const CacheFolder cache((dir / "cache").string());
  int builds = 0;
  auto build = [&] {
    ++builds;
    return std::string("geometry bytes \0 with a zero", 28);
  };
  const std::string first = cached_text("key", {}, build);
  const std::string second = cached_text("key", {}, build);
  EXPECT_EQ(builds, 1);
  EXPECT_EQ(first, second);
  EXPECT_EQ(entries(dir / "cache").size(), 1u);
  cached_text("another key", {}, build);
  EXPECT_EQ(builds, 2);
  EXPECT_EQ(entries(dir / "cache").size(), 2u);
}

// The geometry's arrays are used where they lie in the entry, which needs them aligned.
TEST(GeometryCache, ThePayloadLiesAlignedBuiltOrRead) {
  testing::TempFolder dir;
  const CacheFolder cache((dir / "cache").string());
  for (int pass = 0; pass < 2; ++pass) {  // built, then read from the entry
    const SharedBytes b = cached_geometry("key", {}, [] { return std::string(1001, 'g'); });
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.view.data()) % kByteAlignment, 0u) << pass;
    EXPECT_EQ(b.view, std::string(1001, 'g'));
  }
}

TEST(GeometryCache, ADamagedEntryIsRebuiltAndReplaced) {
  testing::TempFolder dir;
  const CacheFolder cache((dir / "cache").string());
  int builds = 0;
  auto build = [&] {
    ++builds;
    return std::string(1000, 'g');
  };
  cached_text("key", {}, build);
  const std::filesystem::path entry = entries(dir / "cache").at(0);
  for (const std::uintmax_t size : {std::uintmax_t{0}, std::uintmax_t{40}, std::filesystem::file_size(entry) - 1}) {
    std::filesystem::resize_file(entry, size);  // a write cut short, or a truncated copy
    EXPECT_EQ(cached_text("key", {}, build), std::string(1000, 'g'));
  }
  {  // one byte of the payload changed: the checksum catches it
    std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(entry) - 20));
    f.put('x');
  }
  EXPECT_EQ(cached_text("key", {}, build), std::string(1000, 'g'));
  EXPECT_EQ(builds, 5);
  EXPECT_EQ(cached_text("key", {}, build), std::string(1000, 'g'));
  EXPECT_EQ(builds, 5);  // the last rebuild was stored intact
}

TEST(GeometryCache, AChangedProfileFileIsANewEntry) {
  testing::TempFolder dir;
  const CacheFolder cache((dir / "cache").string());
  const std::filesystem::path profile = dir / "wheel.csv";
  std::ofstream(profile) << "0,0\n";
  int builds = 0;
  auto build = [&] { return std::to_string(++builds); };
  EXPECT_EQ(cached_text("key", {profile.string()}, build), "1");
  EXPECT_EQ(cached_text("key", {profile.string()}, build), "1");
  std::ofstream(profile) << "0,1\n";
  EXPECT_EQ(cached_text("key", {profile.string()}, build), "2");
}

TEST(GeometryCache, AKilledWritersTemporaryFileIsRemovedOnceStale) {
  testing::TempFolder dir;
  const CacheFolder cache((dir / "cache").string());
  std::filesystem::create_directories(dir / "cache");
  const std::filesystem::path stale = dir / "cache" / "0123456789abcdef.bin.77.0.tmp";
  const std::filesystem::path recent = dir / "cache" / "0123456789abcdef.bin.78.0.tmp";
  std::ofstream(stale) << "half an entry";
  std::ofstream(recent) << "being written";
  std::filesystem::last_write_time(stale, std::filesystem::file_time_type::clock::now() - std::chrono::hours(2));
  cached_geometry("key", {}, [] { return std::string("geometry"); });
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(recent));  // perhaps another process's, still writing
}

TEST(GeometryCache, TheFolderIsKeptBelowItsLimitOldestEntriesFirst) {
  testing::TempFolder dir;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (int age = 1; age <= 5; ++age) {  // five entries of 1000 bytes, 1 to 5 days old
    const std::filesystem::path p = dir / (std::to_string(age) + ".bin");
    std::ofstream(p) << std::string(1000, 'x');
    std::filesystem::last_write_time(p, now - std::chrono::hours(24 * age));
  }
  std::ofstream(dir / "notes.txt") << std::string(5000, 'y');  // not an entry: left alone
  tidy_geometry_cache(dir.path().string(), 5000);                  // at the limit: nothing goes
  EXPECT_TRUE(std::filesystem::exists(dir / "5.bin"));
  tidy_geometry_cache(dir.path().string(), 2500);
  for (int age = 1; age <= 5; ++age)
    EXPECT_EQ(std::filesystem::exists(dir / (std::to_string(age) + ".bin")), age <= 2) << age;
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));
}

TEST(GeometryCache, OffOrUnwritableBuildsEveryTime) {
  int builds = 0;
  auto build = [&] { return std::to_string(++builds); };
  {
    const CacheFolder off("off");
    EXPECT_EQ(geometry_cache_folder(), "");
    cached_geometry("key", {}, build);
    cached_geometry("key", {}, build);
  }
  {
    const CacheFolder nowhere("/proc/truckopt-no-such-place");
    cached_geometry("key", {}, build);
  }
  EXPECT_EQ(builds, 3);
}

// Through the contact source: the baseline's elastic contact and table read back from the
// cache equal those built afresh, bit for bit.
TEST(GeometryCache, TheBaselinesElasticContactAndTableComeBackUnchanged) {
  testing::TempFolder dir;
  const ContactSpec spec = testing::catalog_case("baseline").contact;
  std::string fresh_side, fresh_table;
  {
    const CacheFolder off("off");
    fresh_side = build_elastic_contact(spec)->to_bytes();
    fresh_table = to_bytes(build_contact_table(spec));
  }
  const CacheFolder cache((dir / "cache").string());
  build_elastic_contact(spec);
  build_contact_table(spec);
  ASSERT_EQ(entries(dir / "cache").size(), 2u);
  EXPECT_EQ(build_elastic_contact(spec)->to_bytes(), fresh_side);
  EXPECT_EQ(to_bytes(build_contact_table(spec)), fresh_table);
  EXPECT_EQ(WheelRailSide::from_bytes({std::string_view(fresh_side).substr(0, fresh_side.size() / 2), nullptr}), nullptr);
}

}  // namespace
}  // namespace truckopt
