// The wheel and rail geometry given cannot make a contact table: no contact with the
// wheelset centred, a profile far wider than any wheel or rail (a length unit wrong by
// 1000), a tape circle off the wheel, options that would ask for unbounded work. This is
// bad input, not a broken invariant: the commands print the message as one line and exit
// with code 2.
#pragma once

#include <stdexcept>

namespace truckopt {

class ContactGeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace truckopt
