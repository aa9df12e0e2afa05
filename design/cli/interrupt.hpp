// SIGINT and SIGTERM during a long run: end at once, with the evaluation database as of its
// last committed evaluation (each is its own SQLite transaction, and files are written
// whole or not at all), and say how to resume.
#pragma once

#include <string>

#include "cli/study_args.hpp"

namespace truckopt {

// "Resume with: truckopt COMMAND STUDY [--set ...] --out FOLDER --resume".
std::string resume_command(const std::string& command, const StudyArgs& a, const std::string& folder);

// From now on SIGINT and SIGTERM print "interrupted: <resume>" and end the process with
// 128 + the signal's number.
void resume_on_interrupt(const std::string& resume);

}  // namespace truckopt
