// Ipopt's side in the program: its options and the door to its module (ipopt_solver.cpp).
#include <stdexcept>

#include "ipopt_solver.hpp"

namespace truckopt {

bool IpoptOptions::IsValid(std::string* why) const {
  if (max_iterations >= 1 && tolerance > 0 && difference_step > 0) return true;
  if (why)
    *why = "ipopt options: max_iterations must be at least 1, the tolerance and the difference step positive";
  return false;
}

OptimizeResult minimize_ipopt(const Problem& problem, const std::vector<double>& x0, const IpoptOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument(why);
  return ipopt_module().minimize(problem, x0, o);
}

}  // namespace truckopt
