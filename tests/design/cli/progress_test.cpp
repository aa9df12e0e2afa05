// Tests of design/cli/progress.cpp: what a long run says while it runs.
#include "cli/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "outcome.hpp"

namespace truckopt {
namespace {

TEST(Progress, DurationsReadAsAPersonSaysThem) {
  EXPECT_EQ(format_duration(44.6), "45 s");
  EXPECT_EQ(format_duration(200), "3 min 20 s");
  EXPECT_EQ(format_duration(7500), "2 h 05 min");
  EXPECT_EQ(time_left(10, 40, 5.0), " (about 15 s left)");
  EXPECT_EQ(time_left(10, 0, 5.0), "");   // no known total
  EXPECT_EQ(time_left(40, 40, 5.0), "");  // done
}

// The log said "evaluation 11: 100 (best 2.83497)": the reason was only in evaluations.db.
TEST(Progress, AFailedEvaluationSaysWhichScenarioAndWhyAndStaysOutOfTheBest) {
  Outcome o;
  o.scenarios.resize(2);
  o.scenarios[1].status = RunStatus::left_contact_table;
  o.scenarios[1].message = "left the contact table at t = 2.47 s (wheelset 1)";
  const std::string why = failure_reason(o, {"2.5 deg", "8 deg at 25 mph"});
  EXPECT_EQ(why, "scenario '8 deg at 25 mph': left the contact table at t = 2.47 s (wheelset 1)");
  EXPECT_EQ(failure_reason(Outcome{}, {}), "");

  std::ostringstream log;
  EvaluationProgress p(3, log, /*terminal=*/false);
  p.evaluation(2.0, "");
  p.evaluation(100.0, why);
  p.evaluation(1.5, "");
  const std::string text = log.str();
  EXPECT_NE(text.find("truckopt: evaluation 2/3: failed (" + why + "), scored 100 (best 2)"), std::string::npos) << text;
  EXPECT_NE(text.find("truckopt: evaluation 3/3: 1.5 (best 1.5)"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);  // plain lines into a file
  EXPECT_DOUBLE_EQ(p.best(), 1.5);
  const std::string csv = p.history_csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "evaluation,objective,best,elapsed_s,status");
  EXPECT_NE(csv.find("\n2,100,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",failed\n"), std::string::npos) << csv;
}

TEST(Progress, OnATerminalOneLineIsRewrittenAndAFailureKeepsALineOfItsOwn) {
  std::ostringstream log;
  EvaluationProgress p(0, log, /*terminal=*/true);
  p.evaluation(2.0, "");
  p.evaluation(100.0, "scenario 'a': stopped");
  p.finish();
  const std::string text = log.str();
  EXPECT_NE(text.find("\r\033[K"), std::string::npos);
  EXPECT_NE(text.find("truckopt: evaluation 2 failed (scenario 'a': stopped), scored 100\n"), std::string::npos) << text;
  EXPECT_NE(text.find("2 evaluations, "), std::string::npos) << text;
  EXPECT_NE(text.find("1 failed"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace truckopt
