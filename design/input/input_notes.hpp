// What a reader assumed and the user should hear once ("--set run.speed=40 has no unit:
// read as 40 m/s (SI)"): kept until the run's folder is made, and printed then, so that a
// refusal stays one line and an accepted run says what it read. Each note once.
#pragma once

#include <string>
#include <vector>

namespace truckopt {

void add_input_note(const std::string& note);
// The notes since the last call, in order, and forgets them.
std::vector<std::string> take_input_notes();

}  // namespace truckopt
