// What a problem throws inside a solver's callback, for solvers that catch it and keep
// only their own status (NLopt's C++ interface "nlopt failure", Ipopt a return code): the
// first exception is kept, thrown again at every call after it (some methods ask on before
// they stop: NLopt's CRS2 its whole first population), and rethrown by the caller once the
// solver has returned, so that the run ends with the problem's own error (its evaluation
// store on a full disk, say) and not a result.
#pragma once

#include <exception>
#include <utility>

namespace truckopt {

class FirstFailure {
 public:
  // evaluate(), unless an earlier call failed.
  template <class Evaluate>
  decltype(auto) guard(Evaluate&& evaluate) {
    if (failure_) std::rethrow_exception(failure_);
    try {
      return std::forward<Evaluate>(evaluate)();
    } catch (...) {
      failure_ = std::current_exception();
      throw;
    }
  }
  void rethrow() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  std::exception_ptr failure_;
};

}  // namespace truckopt
