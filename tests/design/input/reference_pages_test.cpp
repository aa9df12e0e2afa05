// The reference pages (design/input/reference_pages.cpp): the committed docs/reference/*.md
// are what the tables the readers walk print today, and every key a case documents is on
// the case page. (The readers refuse a key their table lacks: format_keys.hpp.)
#include "input/reference_pages.hpp"

#include <gtest/gtest.h>

#include "input/case_schema.hpp"
#include "input/format_keys.hpp"
#include "support/files.hpp"

namespace truckopt {
namespace {

TEST(ReferencePages, TheCommittedPagesAreWhatTheTablesPrint) {
  for (const std::string& name : reference_page_names()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(testing::read_text("docs/reference/" + name + ".md"), reference_page(name))
        << "run scripts/reference_pages.sh after changing a key";
  }
}

TEST(ReferencePages, EveryDocumentedCaseKeyIsOnTheCasePage) {
  const std::string page = reference_page("case");
  for (const std::string& path : documented_case_paths())
    EXPECT_NE(page.find("`" + path + "`"), std::string::npos) << path;
}

TEST(ReferencePages, AStudyKeyOutsideTheTableIsRefused) {
  const std::vector<std::string> solver = format_section_keys("study", "solver");
  EXPECT_EQ(solver, (std::vector<std::string>{"algorithm", "max_evaluations", "seed"}));
  const std::vector<std::string> optimize = format_section_keys("study", "", "optimize");
  EXPECT_EQ(std::count(optimize.begin(), optimize.end(), "pareto"), 0);
  EXPECT_EQ(std::count(optimize.begin(), optimize.end(), "solver"), 1);
}

}  // namespace
}  // namespace truckopt
