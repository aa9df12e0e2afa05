// report.html of a run folder (design/output/html_report.cpp).
#include "output/html_report.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/files.hpp"

namespace truckopt {
namespace {

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }


TEST(HtmlReport, LinksTheRunsFilesButNotTheDatabasesTransientJournal) {
  const testing::TempFolder dir;
  write(dir / "summary.json", "{\"status\": \"ok\", \"study\": \"a test\"}\n");
  write(dir / "history.csv", "evaluation,objective\n1,2\n");
  write(dir / "evaluations.db", "not really a database");
  write(dir / "evaluations.db-wal", "journal");
  write(dir / "evaluations.db-shm", "index");
  ASSERT_TRUE(write_html_report(dir.path().string()));
  const std::string page = testing::read_text(dir / "report.html");
  EXPECT_NE(page.find("href=\"history.csv\""), std::string::npos);
  EXPECT_NE(page.find("href=\"evaluations.db\""), std::string::npos);
  EXPECT_EQ(page.find("evaluations.db-wal"), std::string::npos);
  EXPECT_EQ(page.find("evaluations.db-shm"), std::string::npos);
}

TEST(HtmlReport, RefusesAFolderWithoutASummary) {
  const testing::TempFolder dir;
  EXPECT_FALSE(write_html_report(dir.path().string()));
  EXPECT_FALSE(std::filesystem::exists(dir / "report.html"));
}

}  // namespace
}  // namespace truckopt
