#include "quantity.hpp"

#include <sstream>

namespace truckopt {

bool Domain::contains(double x) const {
  switch (kind) {
    case Kind::any: return true;
    case Kind::positive: return x > 0.0;
    case Kind::non_negative: return x >= 0.0;
    case Kind::range: return x >= lower && x <= upper;
  }
  return false;
}

std::string Domain::describe() const {
  switch (kind) {
    case Kind::any: return "any value";
    case Kind::positive: return "positive";
    case Kind::non_negative: return "non-negative";
    case Kind::range: {
      std::ostringstream s;
      s.precision(17);
      s << "from " << lower << " to " << upper;
      return s.str();
    }
  }
  return "?";
}

std::string Domain::requirement() const {
  switch (kind) {
    case Kind::non_negative: return "must not be negative";
    case Kind::any:
    case Kind::positive:
    case Kind::range: return "must be " + describe();
  }
  return "?";
}

}  // namespace truckopt
